// Material plugin "corotational": seed Box 2.1, eqs. 2.60-2.62; see
// include/fracas/material/corotational.h.
#include <fracas/core/input_error.h>
#include <fracas/material/corotational.h>
#include <fracas/material/decorator_base.h>

#include <algorithm>
#include <string>

namespace fracas
{
  using namespace dealii;

  namespace
  {
    constexpr unsigned int n_sym(const int dim) { return dim * (dim + 1) / 2; }

    /** Q S Q^T. */
    template <int dim>
    SymmetricTensor<2, dim> push(const Tensor<2, dim> &Q, const SymmetricTensor<2, dim> &S)
    {
      return symmetrize(Tensor<2, dim>(Q * Tensor<2, dim>(S) * transpose(Q)));
    }
  } // namespace

  template <int dim>
  void Corotational<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Base model", "linear elastic", Patterns::Anything(),
                      "The small-strain material run in the corotational frame: the name of any "
                      "registered material (not 'corotational'); its parameters are read from its "
                      "own subsection of 'Material model'.");
    prm.declare_entry("Minimum Jacobian", "1e-3", Patterns::Double(0., 1.),
                      "A point whose det F (at n+1/2 or n+1) is not above this value stops the "
                      "run as a numerical failure (inverted or nearly singular element).");
  }

  template <int dim>
  void Corotational<dim>::parse_parameters(ParameterHandler &prm)
  {
    const std::string p    = "Material model/Corotational/";
    const std::string name = prm.get("Base model");
    const double      jmin = prm.get_double("Minimum Jacobian");
    require(name != "corotational", p + "Base model", "cannot wrap itself");
    auto m = create_base_material<dim>(prm, "Corotational", name, p + "Base model");
    set_base(std::move(m), name, jmin);
  }

  template <int dim>
  void Corotational<dim>::set_base(std::unique_ptr<Material<dim>> b, const std::string &name,
                                   const double jmin)
  {
    base             = std::move(b);
    base_name        = name;
    minimum_jacobian = jmin;
  }

  template <int dim>
  void Corotational<dim>::initialize(const MaterialContext &context)
  {
    Material<dim>::initialize(context);
    base->initialize(context);
    n_base = base->n_state_variables();
  }

  template <int dim>
  unsigned int Corotational<dim>::n_state_variables() const
  {
    return base->n_state_variables() + n_sym(dim);
  }

  template <int dim>
  std::vector<std::string> Corotational<dim>::state_variable_names() const
  {
    auto        names = base->state_variable_names();
    const char *xyz   = "xyz";
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        names.push_back(std::string("corotational_strain_") + xyz[i] + xyz[j]);
    return names;
  }

  template <int dim>
  void Corotational<dim>::initialize_state(ArrayView<double> state) const
  {
    base->initialize_state(ArrayView<double>(state.data(), n_base));
    for (unsigned int k = n_base; k < state.size(); ++k)
      state[k] = 0.;
  }

  template <int dim>
  bool Corotational<dim>::point_failed(ArrayView<const double> state) const
  {
    return base->point_failed(ArrayView<const double>(state.data(), n_base));
  }

  template <int dim>
  SymmetricTensor<2, dim> Corotational<dim>::corotational_strain(ArrayView<const double> state) const
  {
    SymmetricTensor<2, dim> e;
    unsigned int            k = n_base;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        e[i][j] = state[k++];
    return e;
  }

  template <int dim>
  void Corotational<dim>::evaluate(const MaterialInputs<dim> &in, MaterialOutputs<dim> &out) const
  {
    const unsigned int                        n = in.n_points();
    static thread_local MaterialInputs<dim>  bin;
    static thread_local MaterialOutputs<dim> bout;
    static thread_local std::vector<Tensor<2, dim>> R1;
    bin.resize(n);
    bout.resize(n);
    R1.resize(n);
    bin.element_size = in.element_size;
    bin.time         = in.time;
    bin.time_step    = in.time_step;
    bin.need_tangent = in.need_tangent;
    for (unsigned int q = 0; q < n; ++q)
      {
        // Box 2.1 step 2 (throws NumericalFailure for det F <= minimum, never NaN).
        PolarDecomposition<dim> half;
        try
          {
            half  = polar_decomposition<dim>(in.F_mid[q], minimum_jacobian, "", in.time);
            R1[q] = polar_decomposition<dim>(in.F[q], minimum_jacobian, "", in.time).R;
          }
        catch (const NumericalFailure &e)
          {
            throw NumericalFailure(std::string(e.what()) + " [point " + std::to_string(q) +
                                     " of the cell, F_{n+1/2} or F_{n+1}; Material model/"
                                     "Corotational/Minimum Jacobian = " +
                                     std::to_string(minimum_jacobian) + "]",
                                   e.step(), e.time());
          }
        // eq. 2.60: the increment in the corotational frame, R^T (.) R.
        const SymmetricTensor<2, dim> de = push<dim>(transpose(half.R), in.strain_increment[q]);
        const SymmetricTensor<2, dim> e0 = corotational_strain(in.committed[q]);
        bin.strain[q]                    = e0 + de;
        bin.strain_increment[q]          = de;
        bin.position[q]                  = in.position[q];
        bin.committed[q] = ArrayView<const double>(in.committed[q].data(), n_base);
        bin.state[q]     = ArrayView<double>(in.state[q].data(), n_base);
        unsigned int k   = n_base;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            in.state[q][k++] = bin.strain[q][i][j];
      }
    base->evaluate(bin, bout);
    for (unsigned int q = 0; q < n; ++q)
      {
        out.stress[q]                    = push<dim>(R1[q], bout.stress[q]); // eq. 2.62
        out.stored_energy_density[q]     = bout.stored_energy_density[q];
        out.dissipated_energy_density[q] = bout.dissipated_energy_density[q];
        if (in.need_tangent)
          {
            const Tensor<2, dim>    &R = R1[q];
            SymmetricTensor<4, dim> &C = out.tangent[q];
            const auto              &B = bout.tangent[q];
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = i; j < dim; ++j)
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int l = k; l < dim; ++l)
                    {
                      double s = 0;
                      for (unsigned int a = 0; a < dim; ++a)
                        for (unsigned int b = 0; b < dim; ++b)
                          for (unsigned int c = 0; c < dim; ++c)
                            for (unsigned int d = 0; d < dim; ++d)
                              s += R[i][a] * R[j][b] * R[k][c] * R[l][d] * B[a][b][c][d];
                      C[i][j][k][l] = s;
                    }
          }
      }
  }

  template <int dim>
  SymmetricTensor<2, dim> midpoint_strain_increment(const Tensor<2, dim> &F_n,
                                                    const Tensor<2, dim> &F_n1)
  {
    const Tensor<2, dim> F_h = 0.5 * (F_n + F_n1);
    return symmetrize(Tensor<2, dim>((F_n1 - F_n) * invert(F_h)));
  }

  template <int dim>
  Tensor<4, dim> corotational_stress_derivative(const Tensor<2, dim>          &F1,
                                                const Tensor<2, dim>          &Fh,
                                                const SymmetricTensor<2, dim> &de,
                                                const SymmetricTensor<2, dim> &sigma,
                                                const SymmetricTensor<4, dim> &C)
  {
    const Tensor<2, dim> R1  = polar_decomposition<dim>(F1).R;
    const Tensor<2, dim> Rh  = polar_decomposition<dim>(Fh).R;
    const Tensor<2, dim> Fhi = invert(Fh);
    const Tensor<2, dim> dH  = 2. * (F1 - Fh);
    const Tensor<2, dim> sR  = transpose(R1) * Tensor<2, dim>(sigma) * R1;
    const Tensor<2, dim> de_ = de;
    // Central differences of the polar rotation, step relative to |F|.
    const auto dR = [](const Tensor<2, dim> &F, const Tensor<2, dim> &E) {
      const double h = 1e-6 * std::max(1., F.norm());
      return Tensor<2, dim>((polar_decomposition<dim>(F + h * E).R -
                             polar_decomposition<dim>(F - h * E).R) / (2. * h));
    };
    Tensor<4, dim> D;
    for (unsigned int c = 0; c < dim; ++c)
      for (unsigned int d = 0; d < dim; ++d)
        {
          Tensor<2, dim> E;
          E[c][d]                       = 1.;
          const Tensor<2, dim> dR1      = dR(F1, E);
          const Tensor<2, dim> dRh      = dR(Fh, 0.5 * E);
          const Tensor<2, dim> d_de     = E * Fhi - dH * Fhi * (0.5 * E) * Fhi;
          const Tensor<2, dim> d_de_sym = 0.5 * (d_de + transpose(d_de));
          const Tensor<2, dim> d_eR     = transpose(Rh) * d_de_sym * Rh +
                                      transpose(dRh) * de_ * Rh + transpose(Rh) * de_ * dRh;
          const SymmetricTensor<2, dim> d_eR_global =
            symmetrize(Tensor<2, dim>(R1 * d_eR * transpose(R1)));
          const Tensor<2, dim> ds = dR1 * sR * transpose(R1) + R1 * sR * transpose(dR1) +
                                    Tensor<2, dim>(C * d_eR_global);
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              D[a][b][c][d] = ds[a][b];
        }
    return D;
  }

  template class Corotational<2>;
  template class Corotational<3>;
  template SymmetricTensor<2, 2> midpoint_strain_increment<2>(const Tensor<2, 2> &, const Tensor<2, 2> &);
  template SymmetricTensor<2, 3> midpoint_strain_increment<3>(const Tensor<2, 3> &, const Tensor<2, 3> &);
  template Tensor<4, 2> corotational_stress_derivative<2>(const Tensor<2, 2> &, const Tensor<2, 2> &,
                                                          const SymmetricTensor<2, 2> &,
                                                          const SymmetricTensor<2, 2> &,
                                                          const SymmetricTensor<4, 2> &);
  template Tensor<4, 3> corotational_stress_derivative<3>(const Tensor<2, 3> &, const Tensor<2, 3> &,
                                                          const SymmetricTensor<2, 3> &,
                                                          const SymmetricTensor<2, 3> &,
                                                          const SymmetricTensor<4, 3> &);
} // namespace fracas

FRACAS_REGISTER_MATERIAL(fracas::Corotational, "corotational",
                         "Finite-strain corotational decorator (seed Box 2.1): runs its 'Base "
                         "model' in the frame of the polar rotation of F; hypoelastic with the "
                         "Green-Naghdi rate for an elastic base. Tangent: the base tangent rotated "
                         "(material part; geometric stiffness separate).")
