// One hex element with one-point quadrature and a DEM cell at its point (seed §2.3.1 example a):
// biaxial compression: equilibrium, and the point stress equals the same cell driven by the same
// increments; a run stopped halfway and restarted from its per-point HDF5 restart files (plus the
// FE checkpoint, which names them) continues bit-identically.
#define BOOST_TEST_MODULE femdem_one_element
#include <boost/test/unit_test.hpp>

#include <fracas/dem/laboratory_scene.h>
#include <fracas/femdem/quasi_static_box.h>
#include <fracas/rve/rve_driven.h>

#include "femdem_test_util.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>

using namespace fracas;
using namespace fracas::femdem;
using QB = QuasiStaticBox;

namespace
{
  std::unique_ptr<rve::RveDriven<3>> dem_material(const StateStorage storage = StateStorage::memory,
                                                  const std::string &dir = "")
  {
    auto dm = std::make_unique<DemRVE<3>>();
    dm->set_settings(small_cell(), storage, dir);
    std::vector<std::unique_ptr<rve::RVE<3>>> rves;
    rves.push_back(std::move(dm));
    auto mat = std::make_unique<rve::RveDriven<3>>();
    mat->set_rves(std::move(rves), 0);
    mat->initialize(MaterialContext());
    return mat;
  }
  void biaxial(QB &box, const bool flat = false)
  {
    std::vector<QB::Displacement> d = {{QB::y_min, 1, 0., {{0., -1., 0.}}}, {QB::y_max, 1, 0., {{0., -1., 0.}}},
                                       {QB::x_min, 0}, {QB::z_min, 2}, {QB::z_max, 2}};
    std::vector<QB::Tie> ties;
    if (flat)
      ties.push_back({QB::x_max, 0});
    box.set_boundary_conditions(d, {{QB::x_max, 416e3}}, ties);
    box.set_tolerance(5e-3, 416e3);
  }
  std::string read(const std::string &f)
  {
    std::ifstream in(f, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  const double de = 5e-4;
} // namespace

BOOST_AUTO_TEST_CASE(one_element_biaxial_equilibrium_and_coupling)
{
  // The element's point stress must be the stress of the same cell driven directly by the
  // element's strain increments (the coupling adds nothing), the lateral face must be in
  // equilibrium with the pressure, and the reaction must equal the point stress. The pure-DEM
  // laboratory test with a stress servo is printed for comparison: it follows another strain path
  // inside each increment (axial first, then the servo), see results/fem_dem.md.
  auto mat = dem_material();
  QB   box(*mat, {0.01, 0.01, 0.01}, {1, 1, 1});
  biaxial(box);
  const auto   &d0    = static_cast<const DemRVE<3> &>(mat->rve(0)).data();
  dem::UnitCell cell  = d0.cell, servo = d0.cell;
  const auto    s     = small_cell();
  dem::RelaxationSettings rs = s.relax;
  rs.stress_tolerance        = 0.005;
  rs.max_strain_rate         = 2e-5 / servo.time_step();
  dealii::SymmetricTensor<2, 3> eps_prev;
  for (int k = 1; k <= 6; ++k)
    {
      BOOST_TEST(box.increment(k * de));
      const dealii::SymmetricTensor<2, 3> deps = box.strain(0) - eps_prev;
      eps_prev                                 = box.strain(0);
      bool   ok;
      double iuf;
      drive(cell, embed<3>(deps), s, ok, iuf);
      dem::MixedControl mc;
      mc.strain_increment(1, 1) = -de;
      mc.stress_controlled      = {{true, false, false}};
      mc.target_stress          = Eigen::Vector3d::Constant(-416e3);
      dem::quasi_static_increment(servo, mc, 20, rs);
      const double s_fe = box.reaction(QB::y_max, 1) / 1e-4;
      BOOST_TEST_MESSAGE("k " << k << " FE sigma_yy " << s_fe << " same cell, same increments " << cell.stress()(1, 1)
                              << " servo laboratory " << servo.stress()(1, 1) << " FE sigma_xx " << box.stress(0)[0][0]
                              << " iterations " << box.last_iterations());
      BOOST_TEST(box.stress(0)[1][1] == cell.stress()(1, 1)); // bit-identical: the coupling adds nothing
      BOOST_TEST(box.stress(0)[0][0] == -416e3, boost::test_tools::tolerance(0.01)); // lateral equilibrium
      BOOST_TEST(box.stress(0)[1][1] == s_fe, boost::test_tools::tolerance(1e-6));    // reaction = point stress
      BOOST_TEST(box.strain(0)[1][1] == -k * de, boost::test_tools::tolerance(1e-9)); // prescribed
    }
  BOOST_TEST(box.stress(0)[1][1] < -1.2 * 416e3); // it was really loaded
}

BOOST_AUTO_TEST_CASE(restart_from_hdf5_point_states_is_bit_identical)
{
  // Every point's DEM cell lives in its own HDF5 file (State storage = hdf5); the FE checkpoint
  // holds u, the quasi-Newton matrix and each point's header and names its committed file. The
  // half run is thrown away (a new material, new RVE, new box: a new process) and restarted from
  // its directory of HDF5 states; it must end bit-identical to the uninterrupted run.
  const int         n = 6;
  const std::string full_dir = "femdem_full_h5", half_dir = "femdem_half_h5";
  std::filesystem::remove_all(full_dir);
  std::filesystem::remove_all(half_dir);
  auto cell_of = [](const rve::RveDriven<3> &m, const QB &b, const std::string &dir) {
    const auto &q    = b.committed_state(0);
    const auto  flat = m.save_point(dealii::ArrayView<const double>(q.data(), q.size()));
    DemPointState<3> st;
    st.storage   = StateStorage::hdf5;
    st.directory = dir;
    st.restore(std::vector<double>(flat.begin() + 2, flat.end()));
    BOOST_TEST(st.cell == nullptr); // it was a reference to a file
    return *st.get_cell();
  };
  dem::UnitCell full_cell;
  {
    auto mat = dem_material(StateStorage::hdf5, full_dir);
    QB   full(*mat, {0.01, 0.01, 0.01}, {1, 1, 1});
    biaxial(full);
    for (int k = 1; k <= n; ++k)
      full.increment(k * de);
    full.save("femdem_full.ckpt");
    full_cell = cell_of(*mat, full, full_dir);
  }
  {
    auto mat = dem_material(StateStorage::hdf5, half_dir);
    QB   half(*mat, {0.01, 0.01, 0.01}, {1, 1, 1});
    biaxial(half);
    for (int k = 1; k <= n / 2; ++k)
      half.increment(k * de);
    half.save("femdem_half.ckpt");
  }
  {
    auto mat = dem_material(StateStorage::hdf5, half_dir); // a fresh process-like start
    QB   rest(*mat, {0.01, 0.01, 0.01}, {1, 1, 1});
    biaxial(rest);
    rest.restore("femdem_half.ckpt");
    BOOST_TEST(rest.n_increments() == unsigned(n / 2));
    for (int k = n / 2 + 1; k <= n; ++k)
      rest.increment(k * de);
    rest.save("femdem_restarted.ckpt");
    BOOST_TEST((cell_of(*mat, rest, half_dir) == full_cell)); // the whole DEM cell, bit for bit
  }
  const std::string a = read("femdem_full.ckpt"), b = read("femdem_restarted.ckpt");
  BOOST_TEST(a.size() < 4000u); // the cells are not in the checkpoint: it names their HDF5 files
  BOOST_TEST((a == b));         // u, quasi-Newton matrix, point stresses, strains, headers
  BOOST_TEST((read("femdem_half.ckpt") != a));
  BOOST_TEST(full_cell.n_grains() == 100u);

  // a restart whose HDF5 state is gone fails with a message naming the file
  for (const auto &f : std::filesystem::directory_iterator(half_dir))
    std::filesystem::remove(f.path());
  {
    auto mat = dem_material(StateStorage::hdf5, half_dir);
    QB   rest(*mat, {0.01, 0.01, 0.01}, {1, 1, 1});
    biaxial(rest);
    try
      {
        rest.restore("femdem_half.ckpt");
        BOOST_FAIL("restored without its HDF5 states");
      }
    catch (const std::exception &e)
      {
        BOOST_TEST_MESSAGE(e.what());
        BOOST_TEST(std::string(e.what()).find(".h5") != std::string::npos);
      }
  }
  std::filesystem::remove_all(full_dir);
  std::filesystem::remove_all(half_dir);
}

BOOST_AUTO_TEST_CASE(flat_lateral_face_keeps_the_element_unsheared)
{
  // Lateral face = flat: the four nodes of x = Lx share one x displacement, so the element is not
  // sheared (eps_xy = eps_xz = 0 exactly, as the periodic cell of the laboratory test) and the
  // face is still in equilibrium with the pressure; with the face free the element does shear.
  for (const bool flat : {true, false})
    {
      auto mat = dem_material();
      QB   box(*mat, {0.01, 0.01, 0.01}, {1, 1, 1});
      biaxial(box, flat);
      for (int k = 1; k <= 3; ++k)
        BOOST_TEST(box.increment(k * de));
      const auto &e = box.strain(0);
      BOOST_TEST_MESSAGE("flat " << flat << " eps_xx " << e[0][0] << " eps_xy " << e[0][1] << " eps_xz " << e[0][2]);
      if (flat)
        {
          BOOST_TEST(e[0][1] == 0.);
          BOOST_TEST(e[0][2] == 0.);
        }
      else
        BOOST_TEST(std::abs(e[0][1]) > 1e-7);
      BOOST_TEST(e[0][0] > 1e-5); // it expands laterally
      BOOST_TEST(box.stress(0)[0][0] == -416e3, boost::test_tools::tolerance(0.01));
      BOOST_TEST(std::abs(box.reaction(QB::x_max, 0)) <= 5e-3 * 416e3 * 1e-4); // the face's net residual
    }
}

BOOST_AUTO_TEST_CASE(laboratory_strain_path_replays_the_element)
{
  // The `dem laboratory` scene with Test = strain path, fed the element's strain history and
  // started from the same cell, is the same computation as the element's point: the same stress,
  // bit for bit, increment by increment (increments of 2e-4 stay below the RVE's 5e-4 split).
  const double d    = 2e-4;
  auto         mat  = dem_material();
  QB           box(*mat, {0.01, 0.01, 0.01}, {1, 1, 1});
  biaxial(box);
  const std::string dir = "femdem_replay";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  static_cast<const DemRVE<3> &>(mat->rve(0)).data().cell.save(dir + "/cell.state");
  std::ofstream path(dir + "/path.csv");
  path << std::setprecision(17) << "eps_xx,eps_yy,eps_zz,eps_xy,eps_yz,eps_xz\n";
  std::vector<dealii::SymmetricTensor<2, 3>> sig;
  for (int k = 1; k <= 4; ++k)
    {
      box.increment(k * d);
      const auto &e = box.strain(0);
      path << e[0][0] << ',' << e[1][1] << ',' << e[2][2] << ',' << e[0][1] << ',' << e[1][2] << ',' << e[0][2] << '\n';
      sig.push_back(box.stress(0));
    }
  path.close();
  BOOST_TEST(std::abs(box.strain(0)[0][1]) > 0.); // a full strain path, shear included
  const auto               s = small_cell();
  dealii::ParameterHandler prm;
  fracas::dem::LaboratoryScene::declare_parameters(prm);
  std::ostringstream in;
  in << "set Test = strain path\nset Strain path file = " << dir << "/path.csv\nset Initial state = " << dir
     << "/cell.state\nset Unbalanced force tolerance = " << s.relax.unbalanced_force_tolerance
     << "\nset Maximum relaxation steps = " << s.relax.max_steps << "\nset Apply steps = " << s.apply_steps << '\n';
  prm.parse_input_from_string(in.str());
  fracas::dem::LaboratoryScene lab;
  lab.parse_parameters(prm);
  fracas::RunContext ctx;
  ctx.comm             = MPI_COMM_SELF;
  ctx.output_directory = dir;
  lab.run(ctx);
  std::ifstream csv(dir + "/dem_strain_path.csv");
  std::string   line;
  std::getline(csv, line); // header
  std::getline(csv, line); // the initial state
  for (int k = 0; k < 4; ++k)
    {
      BOOST_REQUIRE(std::getline(csv, line));
      std::vector<double> v;
      std::stringstream   ss(line);
      for (std::string c; std::getline(ss, c, ',');)
        v.push_back(std::stod(c));
      // columns 10.. are sigma_xx, sigma_yy, sigma_zz, sigma_xy (10 significant digits)
      BOOST_TEST(v.at(10) == sig[k][0][0], boost::test_tools::tolerance(1e-9));
      BOOST_TEST(v.at(11) == sig[k][1][1], boost::test_tools::tolerance(1e-9));
      BOOST_TEST(v.at(13) == sig[k][0][1], boost::test_tools::tolerance(1e-6));
    }
  std::filesystem::remove_all(dir);
}
