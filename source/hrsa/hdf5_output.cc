// HDF5 inclusion list of a unit cell (issue #9, item 6): one dataset per field, units as
// attributes. HDF5 C API only; every call is checked and a failure names the file and the object.
#include <fracas/hrsa/hdf5_output.h>

#include <hdf5.h>

#include <array>
#include <stdexcept>
#include <vector>

namespace fracas::hrsa
{
  namespace
  {
    constexpr int format_version = 1;

    /** Closes an HDF5 identifier with the matching H5?close when it leaves scope. */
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

    /** Silences HDF5's own error stack printing while alive (our exceptions say what failed). */
    class QuietErrors
    {
    public:
      QuietErrors() { H5Eget_auto2(H5E_DEFAULT, &func_, &data_), H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
      ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

    private:
      H5E_auto2_t func_ = nullptr;
      void       *data_ = nullptr;
    };

    void check(const herr_t status, const std::string &what)
    {
      if (status < 0)
        throw std::runtime_error("hrsa HDF5: " + what + " failed");
    }

    void write_string_attribute(hid_t obj, const std::string &name, const std::string &value, const std::string &where)
    {
      Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
      // Null-terminated, stored with its terminator.
      check(type.valid() ? H5Tset_size(type, value.size() + 1) : -1, "string type for " + where);
      Handle space(H5Screate(H5S_SCALAR), H5Sclose);
      Handle attr(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
      check(attr.valid() ? H5Awrite(attr, type, value.c_str()) : -1,
            "attribute " + name + " of " + where);
    }

    template <class T>
    void write_scalar_attribute(hid_t obj, const std::string &name, hid_t type, const T &value, const std::string &where)
    {
      Handle space(H5Screate(H5S_SCALAR), H5Sclose);
      Handle attr(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
      check(attr.valid() ? H5Awrite(attr, type, &value) : -1, "attribute " + name + " of " + where);
    }

    std::string read_string_attribute(hid_t obj, const std::string &name, const std::string &where)
    {
      Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
      check(attr.valid() ? 0 : -1, "opening attribute " + name + " of " + where);
      Handle ftype(H5Aget_type(attr), H5Tclose);
      if (H5Tget_class(ftype) != H5T_STRING || H5Tis_variable_str(ftype) > 0)
        throw std::runtime_error("hrsa HDF5: attribute " + name + " of " + where + " is not a fixed-length string");
      const auto        n = H5Tget_size(ftype);
      std::vector<char> buf(n + 1, '\0');
      check(H5Aread(attr, ftype, buf.data()), "reading attribute " + name + " of " + where);
      return std::string(buf.data()); // up to the first terminator
    }

    template <class T>
    T read_scalar_attribute(hid_t obj, const std::string &name, hid_t type, const std::string &where)
    {
      Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
      check(attr.valid() ? 0 : -1, "opening attribute " + name + " of " + where);
      T v{};
      check(H5Aread(attr, type, &v), "reading attribute " + name + " of " + where);
      return v;
    }

    /** A dataset of shape dims (row-major data), with units and description attributes. */
    template <class T>
    void write_dataset(hid_t group, const std::string &name, hid_t type, const std::vector<hsize_t> &dims,
                       const std::vector<T> &data, const std::string &units, const std::string &description)
    {
      const std::string where = "/inclusions/" + name;
      Handle            space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose);
      Handle            set(H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
      check(set.valid() ? 0 : -1, "creating " + where);
      if (!data.empty())
        check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "writing " + where);
      write_string_attribute(set, "units", units, where);
      write_string_attribute(set, "description", description, where);
    }

    /** Reads a dataset whose shape must be [n, trailing...] (n is returned through dims[0]). */
    template <class T>
    std::vector<T> read_dataset(hid_t group, const std::string &name, hid_t type, const std::vector<hsize_t> &trailing,
                                hsize_t &n, const std::string &file)
    {
      const std::string where = file + ": /inclusions/" + name;
      Handle            set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose);
      if (!set.valid())
        throw std::runtime_error("hrsa HDF5: " + where + " is missing");
      Handle space(H5Dget_space(set), H5Sclose);
      const int rank = H5Sget_simple_extent_ndims(space);
      if (rank != int(1 + trailing.size()))
        throw std::runtime_error("hrsa HDF5: " + where + " has rank " + std::to_string(rank) + ", expected " +
                                 std::to_string(1 + trailing.size()));
      std::vector<hsize_t> dims(rank);
      H5Sget_simple_extent_dims(space, dims.data(), nullptr);
      std::size_t count = dims[0];
      for (std::size_t k = 0; k < trailing.size(); ++k)
        {
          if (dims[k + 1] != trailing[k])
            throw std::runtime_error("hrsa HDF5: " + where + " has a wrong trailing dimension");
          count *= dims[k + 1];
        }
      n = dims[0];
      std::vector<T> data(count);
      if (count > 0)
        check(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "reading " + where);
      return data;
    }

    int shape_code(const Shape s) { return static_cast<int>(s); }
  } // namespace

  void write_inclusions_hdf5(const UnitCell &cell, const std::string &path, const std::string &length_unit)
  {
    QuietErrors quiet;
    Handle      file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.valid())
      throw std::runtime_error("hrsa HDF5: cannot create " + path);
    write_string_attribute(file, "format", "fracas hrsa inclusions", path);
    write_scalar_attribute(file, "format_version", H5T_NATIVE_INT, format_version, path);
    write_scalar_attribute(file, "cell_size", H5T_NATIVE_DOUBLE, cell.L, path);
    write_scalar_attribute(file, "periodic", H5T_NATIVE_INT, cell.periodic ? 1 : 0, path);
    write_string_attribute(file, "length_unit", length_unit, path);
    write_string_attribute(file, "cell_size_units", length_unit, path);

    const std::size_t   N = cell.inclusions.size();
    std::vector<int>    shape(N), phase(N);
    std::vector<double> center(3 * N), semi(3 * N), rotation(9 * N), volume(N);
    for (std::size_t k = 0; k < N; ++k)
      {
        const auto &I = cell.inclusions[k];
        shape[k]      = shape_code(I.shape);
        phase[k]      = I.phase;
        for (int i = 0; i < 3; ++i)
          {
            center[3 * k + i] = I.center[i];
            semi[3 * k + i]   = I.semi_axes[i];
            for (int j = 0; j < 3; ++j)
              rotation[9 * k + 3 * i + j] = I.rotation(i, j);
          }
        volume[k] = I.volume();
      }
    Handle group(H5Gcreate2(file, "inclusions", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    check(group.valid() ? 0 : -1, "creating /inclusions in " + path);
    const hsize_t     n = N;
    const std::string L = length_unit, L3 = length_unit == "1" ? "1" : length_unit + "^3";
    write_dataset(group, "shape", H5T_NATIVE_INT, {n}, shape, "1",
                  "inclusion shape: 0 sphere, 1 ellipsoid, 2 cylinder, 3 spherocylinder");
    write_dataset(group, "phase", H5T_NATIVE_INT, {n}, phase, "1", "phase index: 1 inclusion/fibre, 2 binder");
    write_dataset(group, "center", H5T_NATIVE_DOUBLE, {n, 3}, center, L, "centre x, y, z in the cell [0, L)^3");
    write_dataset(group, "semi_axes", H5T_NATIVE_DOUBLE, {n, 3}, semi, L,
                  "semi-axes a, b, c (cylinder/spherocylinder: a = half length of the axis segment, b = c = radius)");
    write_dataset(group, "rotation", H5T_NATIVE_DOUBLE, {n, 3, 3}, rotation, "1",
                  "rotation matrix, row-major; its columns are the local axes in the cell frame");
    write_dataset(group, "volume", H5T_NATIVE_DOUBLE, {n}, volume, L3, "exact volume of the inclusion");
    check(H5Fflush(file, H5F_SCOPE_LOCAL), "flushing " + path);
  }

  UnitCell read_inclusions_hdf5(const std::string &path, const EnvelopeOptions &envelope, std::string *length_unit)
  {
    QuietErrors quiet;
    Handle      file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file.valid())
      throw std::runtime_error("hrsa HDF5: cannot open " + path);
    if (read_string_attribute(file, "format", path) != "fracas hrsa inclusions" ||
        read_scalar_attribute<int>(file, "format_version", H5T_NATIVE_INT, path) != format_version)
      throw std::runtime_error("hrsa HDF5: " + path + " is not a fracas hrsa inclusion list (version 1)");
    UnitCell cell;
    cell.L        = read_scalar_attribute<double>(file, "cell_size", H5T_NATIVE_DOUBLE, path);
    cell.periodic = read_scalar_attribute<int>(file, "periodic", H5T_NATIVE_INT, path) != 0;
    if (length_unit)
      *length_unit = read_string_attribute(file, "length_unit", path);
    Handle group(H5Gopen2(file, "inclusions", H5P_DEFAULT), H5Gclose);
    if (!group.valid())
      throw std::runtime_error("hrsa HDF5: " + path + " has no /inclusions group");
    hsize_t    n[5];
    const auto shape    = read_dataset<int>(group, "shape", H5T_NATIVE_INT, {}, n[0], path);
    const auto phase    = read_dataset<int>(group, "phase", H5T_NATIVE_INT, {}, n[1], path);
    const auto center   = read_dataset<double>(group, "center", H5T_NATIVE_DOUBLE, {3}, n[2], path);
    const auto semi     = read_dataset<double>(group, "semi_axes", H5T_NATIVE_DOUBLE, {3}, n[3], path);
    const auto rotation = read_dataset<double>(group, "rotation", H5T_NATIVE_DOUBLE, {3, 3}, n[4], path);
    for (int k = 1; k < 5; ++k)
      if (n[k] != n[0])
        throw std::runtime_error("hrsa HDF5: " + path + ": the /inclusions datasets differ in length");
    cell.inclusions.reserve(n[0]);
    for (hsize_t k = 0; k < n[0]; ++k)
      {
        if (shape[k] < 0 || shape[k] > 3)
          throw std::runtime_error("hrsa HDF5: " + path + ": /inclusions/shape[" + std::to_string(k) +
                                   "] = " + std::to_string(shape[k]) + " is not a shape code (0..3)");
        Mat3 R;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            R(i, j) = rotation[9 * k + 3 * i + j];
        Inclusion I = make_inclusion(static_cast<Shape>(shape[k]), Vec3(center[3 * k], center[3 * k + 1], center[3 * k + 2]),
                                     R, Vec3(semi[3 * k], semi[3 * k + 1], semi[3 * k + 2]), envelope);
        I.phase = phase[k];
        cell.inclusions.push_back(std::move(I));
      }
    return cell;
  }
} // namespace fracas::hrsa
