// The HDF5 inclusion list (issue #9, item 6): written and read back bit for bit for every shape,
// one dataset per field with its units attribute, and a clear error on a foreign file.
#define BOOST_TEST_MODULE hrsa hdf5 output
#include <boost/test/unit_test.hpp>

#include <fracas/hrsa/generator.h>
#include <fracas/hrsa/hdf5_output.h>

#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace fracas::hrsa;

namespace
{
  std::string tmp(const std::string &name)
  {
    const auto dir = std::filesystem::temp_directory_path() / "fracas_hrsa_hdf5";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
  }

  std::string units_of(const std::string &file, const std::string &dataset)
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    BOOST_REQUIRE(f >= 0);
    const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    BOOST_REQUIRE(d >= 0);
    const hid_t a = H5Aopen(d, "units", H5P_DEFAULT);
    BOOST_REQUIRE(a >= 0);
    const hid_t       t = H5Aget_type(a);
    std::vector<char> buf(H5Tget_size(t) + 1, '\0');
    H5Aread(a, t, buf.data());
    H5Tclose(t), H5Aclose(a), H5Dclose(d), H5Fclose(f);
    return buf.data();
  }

  void require_same(const UnitCell &a, const UnitCell &b)
  {
    BOOST_TEST(a.L == b.L);
    BOOST_TEST(a.periodic == b.periodic);
    BOOST_REQUIRE_EQUAL(a.inclusions.size(), b.inclusions.size());
    for (std::size_t k = 0; k < a.inclusions.size(); ++k)
      {
        const auto &I = a.inclusions[k], &J = b.inclusions[k];
        BOOST_TEST(int(I.shape) == int(J.shape));
        BOOST_TEST(I.phase == J.phase);
        BOOST_TEST((I.center.array() == J.center.array()).all());       // bit for bit
        BOOST_TEST((I.semi_axes.array() == J.semi_axes.array()).all());
        BOOST_TEST((I.rotation.array() == J.rotation.array()).all());
        BOOST_TEST(I.volume() == J.volume());
        // Rebuilt from the stored fields: the same up to the rounding of the envelope's nodes
        // (the generator built it at the origin and translated it).
        BOOST_TEST(I.bounding_radius == J.bounding_radius, boost::test_tools::tolerance(1e-12));
      }
  }
} // namespace

BOOST_AUTO_TEST_CASE(every_shape_round_trips_bit_for_bit)
{
  UnitCell cell;
  cell.L        = 7.25;
  cell.periodic = false;
  Rng rng(42);
  std::uniform_real_distribution<double> U(0.3, 1.7);
  for (int k = 0; k < 40; ++k)
    {
      const Shape s = static_cast<Shape>(k % 4);
      Vec3        ax(U(rng), U(rng), U(rng));
      if (s == Shape::sphere)
        ax = Vec3::Constant(ax[0]);
      if (s == Shape::cylinder || s == Shape::spherocylinder)
        ax[2] = ax[1];
      Inclusion I = make_inclusion(s, Vec3(U(rng), U(rng), U(rng)) * 3., random_rotation(rng), ax);
      I.phase     = 1 + k % 2;
      cell.inclusions.push_back(I);
    }
  const std::string path = tmp("shapes.h5");
  write_inclusions_hdf5(cell, path, "mm");
  std::string     unit;
  const UnitCell  back = read_inclusions_hdf5(path, {}, &unit);
  require_same(cell, back);
  BOOST_TEST(unit == "mm");
  BOOST_TEST(units_of(path, "/inclusions/center") == "mm");
  BOOST_TEST(units_of(path, "/inclusions/semi_axes") == "mm");
  BOOST_TEST(units_of(path, "/inclusions/volume") == "mm^3");
  BOOST_TEST(units_of(path, "/inclusions/rotation") == "1");
  BOOST_TEST(units_of(path, "/inclusions/shape") == "1");
}

BOOST_AUTO_TEST_CASE(generated_periodic_cell_round_trips)
{
  GeneratorParameters p;
  p.seed                 = 3;
  p.L                    = 8;
  p.spec.shape           = Shape::ellipsoid;
  p.spec.semi_axes_min   = Vec3(1.2, 0.6, 0.4);
  p.spec.semi_axes_max   = Vec3(1.2, 0.6, 0.4);
  p.rsa.target_fraction  = 0.2;
  const GeneratorResult r = generate(p);
  BOOST_REQUIRE(r.cell.inclusions.size() > 10);
  const std::string path = tmp("ellipsoids.h5");
  write_inclusions_hdf5(r.cell, path);
  const UnitCell back = read_inclusions_hdf5(path);
  require_same(r.cell, back);
  BOOST_TEST(back.volume_fraction() == r.cell.volume_fraction());
}

BOOST_AUTO_TEST_CASE(empty_cell_and_foreign_files)
{
  UnitCell empty;
  empty.L = 2;
  const std::string path = tmp("empty.h5");
  write_inclusions_hdf5(empty, path);
  BOOST_TEST(read_inclusions_hdf5(path).inclusions.empty());
  BOOST_TEST(read_inclusions_hdf5(path).L == 2.);

  BOOST_CHECK_THROW(read_inclusions_hdf5(tmp("does_not_exist.h5")), std::runtime_error);
  const std::string text = tmp("not_hdf5.h5");
  std::ofstream(text) << "id,shape\n";
  BOOST_CHECK_THROW(read_inclusions_hdf5(text), std::runtime_error);
  // An HDF5 file without the hrsa layout.
  const std::string other = tmp("other.h5");
  const hid_t       f     = H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  try
    {
      read_inclusions_hdf5(other);
      BOOST_FAIL("a foreign HDF5 file was accepted");
    }
  catch (const std::runtime_error &e)
    {
      BOOST_TEST(std::string(e.what()).find(other) != std::string::npos);
    }
}
