// Packing generation and quasi-static (dynamic relaxation) increments with mixed control.
#include <fracas/dem/laboratory.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace fracas::dem
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;
    // uniform double in [0,1) from the raw 64-bit engine (identical on every platform)
    inline double uniform(std::mt19937_64 &g) { return (g() >> 11) * (1.0 / 9007199254740992.0); }
  } // namespace

  Cloud random_cloud(const unsigned int n, const double d_min, const double d_max, const double solid_fraction,
                     const std::uint64_t seed, const SizeDistribution distribution)
  {
    if (n == 0 || d_min <= 0 || d_max < d_min || solid_fraction <= 0 || solid_fraction > 0.4)
      throw std::invalid_argument("dem::random_cloud: need n > 0, 0 < d_min <= d_max, 0 < solid fraction <= 0.4");
    std::mt19937_64 g(seed);
    Cloud           c;
    c.radii.resize(n);
    double Vs = 0.0;
    for (auto &r : c.radii)
      {
        const double u = uniform(g);
        if (distribution == SizeDistribution::uniform_diameter)
          r = 0.5 * (d_min + (d_max - d_min) * u);
        else // inverse of the CDF of p(d) ∝ d⁻³
          r = 0.5 / std::sqrt(1.0 / (d_min * d_min) - u * (1.0 / (d_min * d_min) - 1.0 / (d_max * d_max)));
        Vs += 4.0 / 3.0 * pi * r * r * r;
      }
    // insert the big grains first (rejection sampling is easiest that way)
    std::sort(c.radii.begin(), c.radii.end(), std::greater<double>());
    const double side = std::cbrt(Vs / solid_fraction);
    c.H = Eigen::Matrix3d::Identity() * side;
    c.x.resize(3 * n);
    // bins of one largest diameter for the overlap check
    const int nb = std::max(1, static_cast<int>(side / d_max));
    std::vector<std::vector<unsigned>> bins(static_cast<std::size_t>(nb) * nb * nb);
    auto bin = [&](double q) { return std::min(nb - 1, static_cast<int>(q / side * nb)); };
    for (unsigned int i = 0; i < n; ++i)
      {
        for (unsigned long attempt = 0;; ++attempt)
          {
            if (attempt > 1000000)
              throw std::runtime_error("dem::random_cloud: cannot place grains; lower the solid fraction");
            const double p[3] = {side * uniform(g), side * uniform(g), side * uniform(g)};
            const int    b[3] = {bin(p[0]), bin(p[1]), bin(p[2])};
            bool         ok   = true;
            for (int o0 = -1; o0 <= 1 && ok; ++o0)
              for (int o1 = -1; o1 <= 1 && ok; ++o1)
                for (int o2 = -1; o2 <= 1 && ok; ++o2)
                  {
                    const int cb = ((b[0] + o0 + nb) % nb) * nb * nb + ((b[1] + o1 + nb) % nb) * nb + (b[2] + o2 + nb) % nb;
                    for (unsigned j : bins[cb])
                      {
                        double dd = 0.0;
                        for (int k = 0; k < 3; ++k)
                          {
                            double d = p[k] - c.x[3 * j + k];
                            d -= side * std::round(d / side);
                            dd += d * d;
                          }
                        const double rr = c.radii[i] + c.radii[j];
                        if (dd < rr * rr)
                          {
                            ok = false;
                            break;
                          }
                      }
                  }
            if (nb < 3) // bins do not resolve the images; fall back to all previous grains
              for (unsigned j = 0; j < i && ok; ++j)
                {
                  double dd = 0.0;
                  for (int k = 0; k < 3; ++k)
                    {
                      double d = p[k] - c.x[3 * j + k];
                      d -= side * std::round(d / side);
                      dd += d * d;
                    }
                  const double rr = c.radii[i] + c.radii[j];
                  ok = dd >= rr * rr;
                }
            if (ok)
              {
                for (int k = 0; k < 3; ++k)
                  c.x[3 * i + k] = p[k];
                bins[b[0] * nb * nb + b[1] * nb + b[2]].push_back(i);
                break;
              }
          }
      }
    return c;
  }

  IncrementReport quasi_static_increment(UnitCell &cell, const MixedControl &control, const unsigned long apply_steps,
                                         const RelaxationSettings &st)
  {
    IncrementReport rep;
    const double    dt = cell.time_step();
    const unsigned long napply = std::max<unsigned long>(apply_steps, 1);
    const Eigen::Matrix3d Lp = control.strain_increment / (napply * dt);
    const bool any_servo = control.stress_controlled[0] || control.stress_controlled[1] || control.stress_controlled[2];
    for (unsigned long k = 0;; ++k)
      {
        Eigen::Matrix3d L = k < napply ? Lp : Eigen::Matrix3d::Zero();
        if (any_servo)
          {
            const Eigen::Matrix3d &sig = cell.stress();
            for (int a = 0; a < 3; ++a)
              if (control.stress_controlled[a])
                {
                  // seed §2.2.3.2: the cell is strained until the stress matches (servo)
                  double rate = (control.target_stress[a] - sig(a, a)) / (st.servo_modulus * st.servo_steps * dt);
                  rate        = std::clamp(rate, -st.max_strain_rate, st.max_strain_rate);
                  L(a, a)     = rate;
                }
          }
        cell.set_velocity_gradient(L);
        cell.step();
        ++rep.steps;
        if (!std::isfinite(cell.stress()(0, 0)))
          throw std::runtime_error("dem: non-finite stress after " + std::to_string(cell.n_steps()) +
                                   " steps (time step too large?)");
        if (k + 1 >= napply + st.min_steps && (k + 1) % st.check_interval == 0)
          {
            rep.unbalanced_force_index = cell.unbalanced_force_index();
            bool ok = rep.unbalanced_force_index < st.unbalanced_force_tolerance;
            const Eigen::Matrix3d &sig = cell.stress();
            for (int a = 0; a < 3 && ok; ++a)
              if (control.stress_controlled[a])
                ok = std::abs(sig(a, a) - control.target_stress[a]) <= st.stress_tolerance * std::abs(control.target_stress[a]);
            if (ok)
              {
                rep.converged = true;
                break;
              }
          }
        if (k + 1 >= napply + st.max_steps)
          {
            rep.unbalanced_force_index = cell.unbalanced_force_index();
            break;
          }
      }
    cell.set_velocity_gradient(Eigen::Matrix3d::Zero());
    return rep;
  }

  double estimate_time_step(const ContactParameters &cp, const double r_min, const double r_max, const double density,
                            const double pressure, const double safety)
  {
    const double f     = 8.0 * pressure * r_max * r_max;
    const double Re    = r_min; // smallest R^e: two smallest grains
    // f = (2√2/3) G √Re δ^{3/2}/(1−ν)  ⇒  δ
    const double c     = 2.0 * std::sqrt(2.0) / 3.0 * cp.shear_modulus * std::sqrt(Re) / (1.0 - cp.poisson_ratio);
    const double delta = std::pow(f / c, 2.0 / 3.0);
    const double kn    = hertz_normal_stiffness(cp, Re, delta);
    const double kt    = mindlin_tangential_stiffness(cp, Re, delta);
    const double m     = density * 4.0 / 3.0 * pi * r_min * r_min * r_min;
    const double xi    = std::max(cp.normal_damping, cp.tangent_damping);
    return safety * critical_time_step(kn, kt, m, xi);
  }
} // namespace fracas::dem
