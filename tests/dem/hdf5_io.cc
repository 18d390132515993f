// HDF5 state of a DEM unit cell (issue #7, item 7): a restored cell continues bit-identically
// (1 and 2 threads, with shear, contact history, Verlet rebuilds and image changes), agrees with
// the binary restart, records units, and a foreign or damaged file is refused by name.
#define BOOST_TEST_MODULE dem_hdf5_io
#include <boost/test/unit_test.hpp>

#include <fracas/dem/hdf5_io.h>
#include <fracas/dem/laboratory.h>

#include <hdf5.h>

#include <cstdio>
#include <fstream>

using namespace fracas::dem;

namespace
{
  UnitCell sheared_packing(const unsigned threads)
  {
    const Cloud c = random_cloud(300, 0.43e-3, 1.18e-3, 0.35, 11);
    UnitCell    a;
    a.initialize(c.H, c.x, c.radii, 2650.0);
    a.set_contact_parameters(ContactParameters{});
    a.apply_deformation_increment(0.8 * Eigen::Matrix3d::Identity());
    a.set_threads(threads);
    a.set_body_damping({0.1, 0.1});
    a.set_time_step(0.2 * (a.evaluate_forces(), a.critical_time_step_from_contacts(0.12)));
    Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
    L(0, 1)           = 50.0; // shear while relaxing: history, rebuilds, image changes
    L(2, 2)           = -5.0;
    a.set_velocity_gradient(L);
    return a;
  }

  std::string units(const std::string &file, const std::string &dataset)
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    const hid_t a = H5Aopen(d, "units", H5P_DEFAULT);
    const hid_t t = H5Aget_type(a);
    std::vector<char> buf(H5Tget_size(t) + 1, '\0');
    H5Aread(a, t, buf.data());
    H5Tclose(t), H5Aclose(a), H5Dclose(d), H5Fclose(f);
    return buf.data();
  }
} // namespace

BOOST_AUTO_TEST_CASE(hdf5_restore_continues_bit_identically)
{
  for (const unsigned threads : {1u, 2u})
    {
      UnitCell a = sheared_packing(threads);
      a.run(500);
      const std::string h5  = "dem_hdf5_restart_" + std::to_string(threads) + ".h5";
      const std::string bin = "dem_hdf5_restart_" + std::to_string(threads) + ".state";
      save_hdf5(a, h5);
      a.save(bin);
      const unsigned long rebuilds_at_save = a.n_rebuilds();
      a.run(700);
      UnitCell b, c;
      load_hdf5(b, h5);
      c.load(bin);
      BOOST_TEST(b.n_steps() == 500u);
      b.run(700);
      c.run(700);
      BOOST_TEST(a.n_rebuilds() > rebuilds_at_save); // the continuation rebuilt the Verlet list
      BOOST_TEST(a.statistics().n_contacts > 100u);
      BOOST_TEST((a == b));
      BOOST_TEST((b == c)); // HDF5 and binary restarts agree
      BOOST_TEST(a.stress()(0, 1) == b.stress()(0, 1)); // exact
      for (unsigned i = 0; i < a.n_grains(); ++i)
        {
          BOOST_TEST((a.position(i) - b.position(i)).norm() == 0.0);
          BOOST_TEST((a.angular_velocity(i) - b.angular_velocity(i)).norm() == 0.0);
        }
      std::remove(h5.c_str());
      std::remove(bin.c_str());
    }
}

BOOST_AUTO_TEST_CASE(state_file_has_units_and_readable_contacts)
{
  UnitCell a = sheared_packing(1);
  a.run(200);
  save_hdf5(a, "dem_hdf5_units.h5");
  BOOST_TEST(units("dem_hdf5_units.h5", "/cell/H") == "m");
  BOOST_TEST(units("dem_hdf5_units.h5", "/grains/velocity") == "m/s");
  BOOST_TEST(units("dem_hdf5_units.h5", "/grains/angular_velocity") == "rad/s");
  BOOST_TEST(units("dem_hdf5_units.h5", "/contacts/tangential_spring") == "N");
  BOOST_TEST(units("dem_hdf5_units.h5", "/last_evaluation/stress") == "Pa");
  // The contact list read independently: the touching pairs are the cell's contacts.
  const hid_t f = H5Fopen("dem_hdf5_units.h5", H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, "/contacts/in_contact", H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  std::vector<unsigned char> touch(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  H5Dread(d, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, touch.data());
  H5Sclose(s), H5Dclose(d), H5Fclose(f);
  unsigned long n = 0;
  for (auto t : touch)
    n += t;
  BOOST_TEST(n == a.contacts().size());
  BOOST_TEST(n > 100u);
  std::remove("dem_hdf5_units.h5");
}

BOOST_AUTO_TEST_CASE(foreign_or_damaged_files_are_refused)
{
  UnitCell a = sheared_packing(1);
  a.run(50);
  const UnitCell before = a;
  BOOST_CHECK_THROW(load_hdf5(a, "dem_hdf5_missing.h5"), std::runtime_error);
  std::ofstream("dem_hdf5_text.h5") << "not hdf5\n";
  BOOST_CHECK_THROW(load_hdf5(a, "dem_hdf5_text.h5"), std::runtime_error);
  // A state with one dataset removed: the message names it, and the cell is unchanged.
  save_hdf5(a, "dem_hdf5_damaged.h5");
  const hid_t f = H5Fopen("dem_hdf5_damaged.h5", H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, "/contacts/tangential_spring", H5P_DEFAULT);
  H5Fclose(f);
  try
    {
      load_hdf5(a, "dem_hdf5_damaged.h5");
      BOOST_FAIL("a damaged state was accepted");
    }
  catch (const std::runtime_error &e)
    {
      BOOST_TEST(std::string(e.what()).find("/contacts/tangential_spring") != std::string::npos);
    }
  BOOST_TEST((a == before));
  std::remove("dem_hdf5_text.h5");
  std::remove("dem_hdf5_damaged.h5");
}
