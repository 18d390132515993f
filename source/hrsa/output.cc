// Outputs of a unit cell (issue #9, item 6).
#include <fracas/hrsa/output.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace fracas::hrsa
{
  namespace
  {
    std::ofstream open(const std::string &path)
    {
      std::ofstream f(path, std::ios::binary);
      if (!f)
        throw std::runtime_error("cannot write " + path);
      f << std::setprecision(12);
      return f;
    }

    // Axis-aligned bounds of the exact shape.
    void bounds(const Inclusion &I, Vec3 &lo, Vec3 &hi)
    {
      for (int i = 0; i < 3; ++i)
        {
          hi[i] = I.support(Vec3::Unit(i))[i];
          lo[i] = I.support(-Vec3::Unit(i))[i];
        }
    }
  } // namespace

  void write_inclusions_csv(const UnitCell &cell, const std::string &path)
  {
    auto f = open(path);
    f << "# cell_size " << cell.L << " periodic " << (cell.periodic ? 1 : 0) << "\n";
    f << "id,shape,phase,x,y,z,a,b,c,r00,r01,r02,r10,r11,r12,r20,r21,r22,volume\n";
    for (std::size_t k = 0; k < cell.inclusions.size(); ++k)
      {
        const auto &I = cell.inclusions[k];
        f << k << ',' << shape_name(I.shape) << ',' << I.phase;
        for (int i = 0; i < 3; ++i)
          f << ',' << I.center[i];
        for (int i = 0; i < 3; ++i)
          f << ',' << I.semi_axes[i];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            f << ',' << I.rotation(i, j);
        f << ',' << I.volume() << '\n';
      }
  }

  void write_dem_packing_csv(const UnitCell &cell, const std::string &path)
  {
    for (const auto &I : cell.inclusions)
      if (I.shape != Shape::sphere)
        throw std::invalid_argument("DEM packing output needs spheres only (found a " + shape_name(I.shape) + ")");
    auto f = open(path);
    f << "# cell_size " << cell.L << " periodic " << (cell.periodic ? 1 : 0) << "\n";
    f << "x,y,z,radius\n";
    for (const auto &I : cell.inclusions)
      f << I.center[0] << ',' << I.center[1] << ',' << I.center[2] << ',' << I.semi_axes[0] << '\n';
  }

  std::vector<unsigned char> voxelize(const UnitCell &cell, const int n)
  {
    if (n < 1 || n > 2000)
      throw std::invalid_argument("voxel resolution must be in [1, 2000]");
    std::vector<unsigned char> v(std::size_t(n) * n * n, 0);
    const double               h = cell.L / n;
    for (const auto &I : cell.inclusions)
      {
        Vec3 lo, hi;
        bounds(I, lo, hi);
        int i0[3], i1[3];
        for (int d = 0; d < 3; ++d)
          {
            i0[d] = int(std::floor(lo[d] / h - 0.5)) - 1;
            i1[d] = int(std::ceil(hi[d] / h - 0.5)) + 1;
            if (!cell.periodic)
              i0[d] = std::max(i0[d], 0), i1[d] = std::min(i1[d], n - 1);
          }
        const unsigned char ph = static_cast<unsigned char>(I.phase);
        for (int i = i0[0]; i <= i1[0]; ++i)
          for (int j = i0[1]; j <= i1[1]; ++j)
            for (int k = i0[2]; k <= i1[2]; ++k)
              {
                // An index outside [0, n) is the periodic image of the voxel it wraps to.
                if (!I.contains(Vec3((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h)))
                  continue;
                const int     a = ((i % n) + n) % n, b = ((j % n) + n) % n, c = ((k % n) + n) % n;
                unsigned char &cur = v[(std::size_t(a) * n + b) * n + c];
                if (cur == 0 || ph < cur) // fibre (1) wins over binder (2)
                  cur = ph;
              }
      }
    return v;
  }

  double voxel_fraction(const std::vector<unsigned char> &v, const int phase)
  {
    std::size_t c = 0;
    for (unsigned char x : v)
      c += (x == phase);
    return double(c) / double(v.size());
  }

  void write_voxels_vtk(const std::vector<unsigned char> &v, const int n, const double L, const std::string &path)
  {
    auto f = open(path);
    const double h = L / n;
    f << "# vtk DataFile Version 3.0\nfracas hrsa phase map (0 matrix, 1 inclusion, 2 binder)\nBINARY\n"
      << "DATASET STRUCTURED_POINTS\nDIMENSIONS " << n << ' ' << n << ' ' << n << "\nORIGIN " << 0.5 * h << ' '
      << 0.5 * h << ' ' << 0.5 * h << "\nSPACING " << h << ' ' << h << ' ' << h << "\nPOINT_DATA "
      << v.size() << "\nSCALARS phase unsigned_char 1\nLOOKUP_TABLE default\n";
    // VTK order: x fastest. Our index is (i*n + j)*n + k with i along x: transpose on the fly.
    std::vector<unsigned char> out(v.size());
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          out[(std::size_t(k) * n + j) * n + i] = v[(std::size_t(i) * n + j) * n + k];
    f.write(reinterpret_cast<const char *>(out.data()), std::streamsize(out.size()));
    f << "\n";
  }

  void write_surface_ply(const UnitCell &cell, const std::string &path, const int res)
  {
    std::vector<Vec3>              verts;
    std::vector<std::array<int, 4>> tris; // 3 nodes + phase
    auto                           emit = [&](const Inclusion &I) {
      const int base = int(verts.size());
      const int nu = res, nv = res / 2;
      // Parametric surface in the local frame, mapped by rotation and centre.
      auto P = [&](double u, double w) -> Vec3 {
        const double a = I.semi_axes[0], b = I.semi_axes[1], c = I.semi_axes[2];
        Vec3         l;
        if (I.shape == Shape::cylinder)
          {
            // w in [0,1]: 0 cap centre, (0,1/3) cap disc, [1/3,2/3] side, 1 other cap centre
            const double t = w;
            if (t < 1. / 3.)
              l = Vec3(-a, 3 * t * b * std::cos(u), 3 * t * c * std::sin(u));
            else if (t <= 2. / 3.)
              l = Vec3(-a + 2 * a * (3 * t - 1), b * std::cos(u), c * std::sin(u));
            else
              l = Vec3(a, 3 * (1 - t) * b * std::cos(u), 3 * (1 - t) * c * std::sin(u));
          }
        else if (I.shape == Shape::spherocylinder)
          {
            const double th = M_PI * w;
            const double x  = -std::cos(th);
            l = Vec3((x < 0 ? -a : a) + b * x, b * std::sin(th) * std::cos(u), b * std::sin(th) * std::sin(u));
          }
        else
          {
            const double th = M_PI * w;
            l = Vec3(-a * std::cos(th), b * std::sin(th) * std::cos(u), c * std::sin(th) * std::sin(u));
          }
        return I.center + I.rotation * l;
      };
      for (int jv = 0; jv <= nv; ++jv)
        for (int iu = 0; iu < nu; ++iu)
          verts.push_back(P(2 * M_PI * iu / nu, double(jv) / nv));
      for (int jv = 0; jv < nv; ++jv)
        for (int iu = 0; iu < nu; ++iu)
          {
            const int a = base + jv * nu + iu, b = base + jv * nu + (iu + 1) % nu;
            const int c = a + nu, d = b + nu;
            tris.push_back(std::array<int, 4>{{a, b, d, I.phase}});
            tris.push_back(std::array<int, 4>{{a, d, c, I.phase}});
          }
    };
    const double L = cell.L;
    for (const auto &I : cell.inclusions)
      {
        Vec3 lo, hi;
        bounds(I, lo, hi);
        for (int sx = -1; sx <= 1; ++sx)
          for (int sy = -1; sy <= 1; ++sy)
            for (int sz = -1; sz <= 1; ++sz)
              {
                if (!cell.periodic && (sx || sy || sz))
                  continue;
                const Vec3 s = L * Vec3(sx, sy, sz);
                if (((lo + s).array() >= L).any() || ((hi + s).array() <= 0).any())
                  continue; // this image misses the cell
                Inclusion J = I;
                J.center += s;
                emit(J);
              }
      }
    auto f = open(path);
    f << "ply\nformat ascii 1.0\ncomment fracas hrsa unit cell, cell_size " << L << "\nelement vertex "
      << verts.size() << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << tris.size()
      << "\nproperty list uchar int vertex_indices\nproperty uchar phase\nend_header\n";
    f << std::setprecision(7);
    for (const auto &v : verts)
      f << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
    for (const auto &t : tris)
      f << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << t[3] << '\n';
  }

  double voxel_volume_error(const UnitCell &cell, const int n, const int phase)
  {
    const double fv = voxel_fraction(voxelize(cell, n), phase);
    const double fe = cell.volume_fraction(phase);
    if (!(fv > 0))
      throw std::runtime_error("voxel_volume_error: no voxel of the phase at this resolution");
    return fe / fv - 1.;
  }
} // namespace fracas::hrsa
