// HDF5 save/restore of a periodic DEM unit cell (issue #7, item 7). HDF5 C API; one dataset per
// field with its units. Every member that the binary UnitCell::save() writes is written here
// too, so that a restored cell continues bit-identically; doubles are stored as IEEE binary64
// and read back unchanged.
#include <fracas/dem/hdf5_io.h>

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace fracas::dem
{
  namespace
  {
    constexpr int format_version = 1;
    const char   *format_name    = "fracas dem unit cell";

    class Handle
    {
    public:
      Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
      Handle(const Handle &) = delete;
      Handle &operator=(const Handle &) = delete;
      ~Handle()
      {
        if (id_ >= 0)
          close_(id_);
      }
      operator hid_t() const { return id_; }
      bool valid() const { return id_ >= 0; }

    private:
      hid_t id_;
      herr_t (*close_)(hid_t);
    };

    /** Silences HDF5's error-stack printing while alive: our exceptions say what failed. */
    class QuietErrors
    {
    public:
      QuietErrors() { H5Eget_auto2(H5E_DEFAULT, &func_, &data_), H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
      ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

    private:
      H5E_auto2_t func_ = nullptr;
      void       *data_ = nullptr;
    };

    template <class T> hid_t native();
    template <> hid_t native<double>() { return H5T_NATIVE_DOUBLE; }
    template <> hid_t native<std::uint8_t>() { return H5T_NATIVE_UINT8; }
    template <> hid_t native<std::uint32_t>() { return H5T_NATIVE_UINT32; }
    template <> hid_t native<std::uint64_t>() { return H5T_NATIVE_UINT64; }
    template <> hid_t native<int>() { return H5T_NATIVE_INT; }

    /** Writer/reader bound to one file; names in messages are "file: /group/name". */
    class File
    {
    public:
      File(const std::string &name, const bool write)
        : name_(name)
        , id_(write ? H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)
                    : H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
              H5Fclose)
      {
        if (!id_.valid())
          throw std::runtime_error("dem HDF5: cannot " + std::string(write ? "create " : "open ") + name);
      }

      void fail(const std::string &what) const { throw std::runtime_error("dem HDF5: " + name_ + ": " + what); }

      void group(const std::string &g)
      {
        Handle h(H5Gcreate2(id_, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        if (!h.valid())
          fail("cannot create group " + g);
      }

      void string_attribute(hid_t obj, const std::string &key, const std::string &value, const std::string &where)
      {
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, value.size() + 1); // null-terminated, stored with its terminator
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle a(H5Acreate2(obj, key.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        if (!a.valid() || H5Awrite(a, type, value.c_str()) < 0)
          fail("cannot write attribute " + key + " of " + where);
      }

      std::string string_attribute(hid_t obj, const std::string &key, const std::string &where) const
      {
        Handle a(H5Aopen(obj, key.c_str(), H5P_DEFAULT), H5Aclose);
        if (!a.valid())
          fail("attribute " + key + " of " + where + " is missing");
        Handle type(H5Aget_type(a), H5Tclose);
        if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0)
          fail("attribute " + key + " of " + where + " is not a fixed-length string");
        std::vector<char> buf(H5Tget_size(type) + 1, '\0');
        if (H5Aread(a, type, buf.data()) < 0)
          fail("cannot read attribute " + key + " of " + where);
        return buf.data();
      }

      void int_attribute(const std::string &key, const std::uint64_t value)
      {
        Handle space(H5Screate(H5S_SCALAR), H5Sclose);
        Handle a(H5Acreate2(id_, key.c_str(), H5T_NATIVE_UINT64, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        if (!a.valid() || H5Awrite(a, H5T_NATIVE_UINT64, &value) < 0)
          fail("cannot write attribute " + key);
      }

      std::uint64_t int_attribute(const std::string &key) const
      {
        Handle a(H5Aopen(id_, key.c_str(), H5P_DEFAULT), H5Aclose);
        std::uint64_t v = 0;
        if (!a.valid() || H5Aread(a, H5T_NATIVE_UINT64, &v) < 0)
          fail("attribute " + key + " of / is missing or unreadable");
        return v;
      }

      /** A dataset of rows x cols (cols 0: one-dimensional; rows 0 and cols 0: scalar). */
      template <class T>
      void put(const std::string &path, const T *data, const hsize_t rows, const hsize_t cols,
               const std::string &units, const std::string &description, const bool scalar = false)
      {
        hsize_t dims[2] = {rows, cols};
        Handle  space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr), H5Sclose);
        Handle  set(H5Dcreate2(id_, path.c_str(), native<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
        if (!set.valid())
          fail("cannot create " + path);
        if ((scalar || rows > 0) && H5Dwrite(set, native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
          fail("cannot write " + path);
        string_attribute(set, "units", units, path);
        string_attribute(set, "description", description, path);
      }
      template <class T>
      void put(const std::string &path, const std::vector<T> &v, const hsize_t cols, const std::string &units,
               const std::string &description)
      {
        put(path, v.data(), cols == 0 ? v.size() : v.size() / cols, cols, units, description);
      }
      template <class T>
      void put_scalar(const std::string &path, const T &v, const std::string &units, const std::string &description)
      {
        put(path, &v, 0, 0, units, description, true);
      }
      void put_matrix(const std::string &path, const Eigen::Matrix3d &M, const std::string &units,
                      const std::string &description)
      {
        double rm[9];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            rm[3 * i + j] = M(i, j);
        put(path, rm, 3, 3, units, description + " (row-major)");
      }

      /** Reads a dataset of total size n (any shape with n elements; checked). */
      template <class T>
      void get(const std::string &path, std::vector<T> &v, const std::size_t expected = std::size_t(-1)) const
      {
        Handle set(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
        if (!set.valid())
          fail(path + " is missing");
        Handle             space(H5Dget_space(set), H5Sclose);
        const hssize_t     n = H5Sget_simple_extent_npoints(space);
        if (n < 0 || (expected != std::size_t(-1) && std::size_t(n) != expected))
          fail(path + " has " + std::to_string(n) + " entries, expected " + std::to_string(expected));
        v.resize(std::size_t(n));
        if (n > 0 && H5Dread(set, native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
          fail("cannot read " + path);
      }
      template <class T>
      T get_scalar(const std::string &path) const
      {
        std::vector<T> v;
        get(path, v, 1);
        return v[0];
      }
      Eigen::Matrix3d get_matrix(const std::string &path) const
      {
        std::vector<double> v;
        get(path, v, 9);
        Eigen::Matrix3d M;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            M(i, j) = v[3 * i + j];
        return M;
      }

      hid_t id() const { return id_; }
      const std::string &name() const { return name_; }

    private:
      std::string name_;
      Handle      id_;
    };
  } // namespace

  /** The friend of UnitCell that reads and writes its members. */
  struct UnitCellHdf5
  {
    static void save(const UnitCell &c, const std::string &filename)
    {
      QuietErrors q;
      File        f(filename, true);
      const auto  N = c.n_grains();
      f.string_attribute(f.id(), "format", format_name, "/");
      f.int_attribute("format_version", format_version);
      f.int_attribute("n_grains", N);

      f.group("cell");
      f.put_matrix("/cell/H", c.cell.H, "m", "cell matrix: its columns span the periodic cell");
      f.put_matrix("/cell/velocity_gradient", c.L, "1/s", "prescribed velocity gradient L, H' = L H");
      f.put_matrix("/cell/H_at_last_rebuild", c.H_build, "m", "cell matrix when the Verlet list was built");

      f.group("grains");
      std::vector<double> pos(3 * N);
      for (unsigned i = 0; i < N; ++i)
        for (int k = 0; k < 3; ++k)
          pos[3 * i + k] = c.position(i)[k];
      f.put("/grains/fractional_position", c.s, 3, "1", "fractional coordinates s (x = H s), unwrapped between rebuilds");
      f.put("/grains/position", pos, 3, "m", "Cartesian centre H s (written for readers; not read back)");
      f.put("/grains/radius", c.r, 0, "m", "grain radius");
      f.put("/grains/mass", c.m, 0, "kg", "grain mass (with mass scaling)");
      f.put("/grains/inverse_mass", c.inv_m, 0, "1/kg", "1 / mass");
      f.put("/grains/inverse_inertia", c.inv_I, 0, "1/(kg m^2)", "1 / moment of inertia");
      f.put("/grains/velocity", c.v, 3, "m/s", "fluctuating velocity (relative to the affine field L x)");
      f.put("/grains/angular_velocity", c.w, 3, "rad/s", "spin");
      f.put("/grains/force", c.f, 3, "N", "force of the last evaluation (with body damping)");
      f.put("/grains/torque", c.tq, 3, "N m", "torque of the last evaluation");
      f.put("/grains/rotation", c.rot, 3, "rad", "accumulated rotation (integral of the spin)");
      f.put("/grains/fractional_position_at_last_rebuild", c.s_build, 3, "1", "s when the Verlet list was built");

      f.group("contacts");
      std::vector<std::uint32_t> ci(c.nl_j.size());
      for (unsigned i = 0; i < N; ++i)
        for (auto k = c.nl_start[i]; k < c.nl_start[i + 1]; ++k)
          ci[k] = i;
      f.put("/contacts/start", c.nl_start, 0, "1", "CSR row start of grain i in the half Verlet list (N + 1 entries)");
      f.put("/contacts/i", ci, 0, "1", "first grain of each Verlet pair (i < j; written for readers)");
      f.put("/contacts/j", c.nl_j, 0, "1", "second grain of each Verlet pair");
      f.put("/contacts/image", c.nl_image, 0, "1", "periodic image of j: index 9 (a+1) + 3 (b+1) + (c+1) of the shift H (a, b, c)");
      f.put("/contacts/tangential_spring", c.nl_ft, 3, "N", "incremental tangential spring force on j (eq. 2.54)");
      f.put("/contacts/contact_force", c.nl_fc, 3, "N", "total contact force on j at the last evaluation");
      f.put("/contacts/in_contact", c.nl_touch, 0, "1", "1 where the pair touched at the last evaluation");

      f.group("parameters");
      const auto &p = c.contact;
      f.put_scalar("/parameters/shear_modulus", p.shear_modulus, "Pa", "grain shear modulus G (eq. 2.53)");
      f.put_scalar("/parameters/poisson_ratio", p.poisson_ratio, "1", "grain Poisson ratio");
      f.put_scalar("/parameters/friction", p.friction, "1", "Coulomb friction coefficient");
      f.put_scalar("/parameters/normal_damping", p.normal_damping, "1", "normal contact damping, fraction of critical (eq. 2.56)");
      f.put_scalar("/parameters/tangent_damping", p.tangent_damping, "1", "tangential contact damping, fraction of critical");
      f.put_scalar("/parameters/body_damping_translational", c.damping.translational, "1", "local non-viscous body damping");
      f.put_scalar("/parameters/body_damping_rotational", c.damping.rotational, "1", "rotational body damping");
      f.put_scalar("/parameters/time_step", c.dt, "s", "time step");
      f.put_scalar("/parameters/time", c.t, "s", "pseudo time");
      f.put_scalar("/parameters/density", c.density, "kg/m^3", "grain density (with mass scaling)");
      f.put_scalar("/parameters/skin_fraction", c.skin_fraction, "1", "Verlet skin / largest radius");
      f.put_scalar<std::uint64_t>("/parameters/steps", c.steps, "1", "steps taken");
      f.put_scalar<std::uint64_t>("/parameters/rebuilds", c.rebuilds, "1", "Verlet list rebuilds");
      f.put_scalar<std::uint64_t>("/parameters/threads", c.n_threads, "1", "threads of the contact loop");
      f.put_scalar("/parameters/largest_radius", c.r_max, "m", "largest grain radius");
      f.put_scalar("/parameters/cutoff_with_skin", c.cutoff_skin, "m", "Verlet cut-off including the skin");

      f.group("last_evaluation");
      f.put_matrix("/last_evaluation/stress", c.contact_stress, "Pa", "Cauchy contact stress, tension positive (eq. 2.44b)");
      f.put_scalar("/last_evaluation/sum_contact_force_squared", c.sum_contact_force2, "N^2", "for I_uf (eq. 2.57)");
      f.put_scalar<std::uint64_t>("/last_evaluation/contacts_touching", c.n_touch, "1", "pairs in contact");
      f.put_scalar<std::uint8_t>("/last_evaluation/forces_valid", c.forces_valid ? 1 : 0, "1", "1 if forces match the positions");
      f.put("/last_evaluation/positions", c.x, 3, "m", "Cartesian positions of the last force evaluation");
      if (H5Fflush(f.id(), H5F_SCOPE_LOCAL) < 0)
        f.fail("flush failed");
    }

    static void load(UnitCell &c, const std::string &filename)
    {
      QuietErrors q;
      File        f(filename, false);
      if (f.string_attribute(f.id(), "format", "/") != format_name || f.int_attribute("format_version") != format_version)
        f.fail("not a fracas DEM unit-cell state (version 1)");
      const std::size_t N = f.int_attribute("n_grains");

      UnitCell u; // filled completely, then moved in: a failed load leaves c unchanged
      u.cell.H  = f.get_matrix("/cell/H");
      u.L       = f.get_matrix("/cell/velocity_gradient");
      u.H_build = f.get_matrix("/cell/H_at_last_rebuild");
      f.get("/grains/fractional_position", u.s, 3 * N);
      f.get("/grains/radius", u.r, N);
      f.get("/grains/mass", u.m, N);
      f.get("/grains/inverse_mass", u.inv_m, N);
      f.get("/grains/inverse_inertia", u.inv_I, N);
      f.get("/grains/velocity", u.v, 3 * N);
      f.get("/grains/angular_velocity", u.w, 3 * N);
      f.get("/grains/force", u.f, 3 * N);
      f.get("/grains/torque", u.tq, 3 * N);
      f.get("/grains/rotation", u.rot, 3 * N);
      f.get("/grains/fractional_position_at_last_rebuild", u.s_build);
      if (!u.s_build.empty() && u.s_build.size() != 3 * N)
        f.fail("/grains/fractional_position_at_last_rebuild has the wrong length");

      f.get("/contacts/start", u.nl_start);
      if (!(u.nl_start.empty() || u.nl_start.size() == N + 1))
        f.fail("/contacts/start must have n_grains + 1 entries");
      f.get("/contacts/j", u.nl_j);
      const std::size_t M = u.nl_j.size();
      if (!u.nl_start.empty() && u.nl_start.back() != M)
        f.fail("/contacts/start does not end at the number of pairs in /contacts/j");
      for (std::size_t i = 0; i + 1 < u.nl_start.size(); ++i)
        if (u.nl_start[i] > u.nl_start[i + 1])
          f.fail("/contacts/start is not non-decreasing");
      for (const auto j : u.nl_j)
        if (j >= N)
          f.fail("/contacts/j names a grain beyond n_grains");
      f.get("/contacts/image", u.nl_image, M);
      for (const auto im : u.nl_image)
        if (im > 26)
          f.fail("/contacts/image has an index above 26");
      f.get("/contacts/tangential_spring", u.nl_ft, 3 * M);
      f.get("/contacts/contact_force", u.nl_fc, 3 * M);
      f.get("/contacts/in_contact", u.nl_touch, M);

      auto &p           = u.contact;
      p.shear_modulus   = f.get_scalar<double>("/parameters/shear_modulus");
      p.poisson_ratio   = f.get_scalar<double>("/parameters/poisson_ratio");
      p.friction        = f.get_scalar<double>("/parameters/friction");
      p.normal_damping  = f.get_scalar<double>("/parameters/normal_damping");
      p.tangent_damping = f.get_scalar<double>("/parameters/tangent_damping");
      u.damping.translational = f.get_scalar<double>("/parameters/body_damping_translational");
      u.damping.rotational    = f.get_scalar<double>("/parameters/body_damping_rotational");
      u.dt            = f.get_scalar<double>("/parameters/time_step");
      u.t             = f.get_scalar<double>("/parameters/time");
      u.density       = f.get_scalar<double>("/parameters/density");
      u.skin_fraction = f.get_scalar<double>("/parameters/skin_fraction");
      u.steps         = f.get_scalar<std::uint64_t>("/parameters/steps");
      u.rebuilds      = f.get_scalar<std::uint64_t>("/parameters/rebuilds");
      u.n_threads     = static_cast<unsigned>(f.get_scalar<std::uint64_t>("/parameters/threads"));
      u.r_max         = f.get_scalar<double>("/parameters/largest_radius");
      u.cutoff_skin   = f.get_scalar<double>("/parameters/cutoff_with_skin");

      u.contact_stress     = f.get_matrix("/last_evaluation/stress");
      u.sum_contact_force2 = f.get_scalar<double>("/last_evaluation/sum_contact_force_squared");
      u.n_touch            = f.get_scalar<std::uint64_t>("/last_evaluation/contacts_touching");
      u.forces_valid       = f.get_scalar<std::uint8_t>("/last_evaluation/forces_valid") != 0;
      f.get("/last_evaluation/positions", u.x);
      if (!u.x.empty() && u.x.size() != 3 * N)
        f.fail("/last_evaluation/positions has the wrong length");
      u.update_shift_table();
      c = std::move(u);
    }
  };

  void save_hdf5(const UnitCell &cell, const std::string &filename) { UnitCellHdf5::save(cell, filename); }
  void load_hdf5(UnitCell &cell, const std::string &filename) { UnitCellHdf5::load(cell, filename); }
} // namespace fracas::dem
