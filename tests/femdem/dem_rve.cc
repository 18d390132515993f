// The DEM and dem-elastic RVEs at one point: stiffness probes against an update, Newton-safe
// re-evaluation, save/restore and out-of-core files bit-identical, hand-over from dem elastic to
// DEM, the imperfect cell, bad input.
#define BOOST_TEST_MODULE femdem_dem_rve
#include <boost/test/unit_test.hpp>

#include <fracas/core/input_error.h>
#include <fracas/rve/rve_driven.h>

#include "femdem_test_util.h"

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace fracas;
using namespace fracas::femdem;

namespace
{
  std::unique_ptr<DemRVE<3>> make_dem(const DemCellSettings &s, StateStorage storage = StateStorage::memory,
                                      const std::string &dir = "")
  {
    auto r = std::make_unique<DemRVE<3>>();
    r->set_settings(s, storage, dir);
    r->initialize(MaterialContext());
    return r;
  }
  rve::RVEInput<3> increment(double eyy, double exy = 0.)
  {
    rve::RVEInput<3> in;
    in.strain_increment[1][1] = eyy;
    in.strain_increment[0][1] = exy;
    return in;
  }
  bool same(const dealii::SymmetricTensor<2, 3> &a, const dealii::SymmetricTensor<2, 3> &b)
  {
    return std::memcmp(&a.access_raw_entry(0), &b.access_raw_entry(0), 6 * sizeof(double)) == 0;
  }
} // namespace

BOOST_AUTO_TEST_CASE(initial_stress_and_probed_stiffness_match_an_update)
{
  auto        r  = make_dem(small_cell());
  const auto &d  = r->data();
  BOOST_TEST_MESSAGE("grains " << d.cell.n_grains() << " porosity " << d.porosity << " Z " << d.coordination
                                << " C11 " << d.C(0, 0) << " C12 " << d.C(0, 1) << " C66 " << d.C(5, 5));
  for (int i = 0; i < 3; ++i)
    BOOST_TEST(d.stress0(i, i) == -416e3, boost::test_tools::tolerance(0.03));
  // a stable, positive stiffness: the diagonal dominates
  for (int i = 0; i < 6; ++i)
    BOOST_TEST(d.C(i, i) > 0.);
  BOOST_TEST(d.C(0, 0) > d.C(0, 1));
  // the tangent the RVE reports is the probe, and a small update follows it
  auto                 st = r->create_state({});
  auto                 up = st->clone();
  rve::RVEOutput<3>    out;
  r->update(increment(-4e-5), *st, *up, out);
  const double dsyy = up->stress[1][1] - st->stress[1][1];
  BOOST_TEST(dsyy / -4e-5 == d.C(1, 1), boost::test_tools::tolerance(0.25));
  BOOST_TEST(out.tangent[1][1][1][1] == d.C(1, 1));
  BOOST_TEST(up->strain[1][1] == -4e-5);
  // fine time step below the critical one of eqs. 2.63-2.64
  BOOST_TEST(d.cell.time_step() < d.critical_time_step);
}

BOOST_AUTO_TEST_CASE(update_is_const_reevaluation_is_identical)
{
  auto              r  = make_dem(small_cell());
  auto              st = r->create_state({});
  auto              a = st->clone(), b = st->clone();
  rve::RVEOutput<3> oa, ob;
  r->update(increment(-2e-4, 1e-4), *st, *a, oa);
  r->update(increment(-2e-4, 1e-4), *st, *b, ob); // Newton: again from the same committed state
  BOOST_TEST(same(oa.stress, ob.stress));
  BOOST_TEST(oa.stress[1][1] < st->stress[1][1]); // compressed further
}

BOOST_AUTO_TEST_CASE(save_restore_continues_bit_identically_in_memory_and_in_files)
{
  const std::string dir = "femdem_test_states", hdir = "femdem_test_states_h5";
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(hdir);
  auto mem  = make_dem(small_cell());
  auto file = make_dem(small_cell(), StateStorage::binary, dir);
  auto h5   = make_dem(small_cell(), StateStorage::hdf5, hdir);
  std::unique_ptr<rve::RVEPointState<3>> sm = mem->create_state({}), sf = file->create_state({}),
                                         sh = h5->create_state({});
  rve::RVEOutput<3>                      om, of, oh;
  for (int k = 0; k < 3; ++k)
    {
      auto tm = sm->clone(), tf = sf->clone(), th = sh->clone();
      mem->update(increment(-3e-4, 2e-4), *sm, *tm, om);
      file->update(increment(-3e-4, 2e-4), *sf, *tf, of);
      h5->update(increment(-3e-4, 2e-4), *sh, *th, oh);
      BOOST_TEST(same(om.stress, of.stress)); // out-of-core = in memory
      BOOST_TEST(same(om.stress, oh.stress)); // through HDF5 as well
      sm = std::move(tm);
      sf = std::move(tf);
      sh = std::move(th);
    }
  BOOST_TEST(std::filesystem::exists(dir + "/point_0_1.state"));
  BOOST_TEST(static_cast<DemPointState<3> &>(*sf).cell == nullptr); // lives in its file
  // the HDF5 point: committed after 3 updates at parity 1; the file is HDF5 (signature) and a
  // checkpoint of the point names it instead of copying the cell
  const auto &dh = static_cast<DemPointState<3> &>(*sh);
  BOOST_TEST(dh.cell == nullptr);
  BOOST_TEST(dh.file == hdir + "/point_0_1.h5");
  {
    std::ifstream in(dh.file, std::ios::binary);
    char          sig[8] = {};
    in.read(sig, 8);
    BOOST_TEST((std::string(sig, 8) == std::string("\x89HDF\r\n\x1a\n", 8)));
  }
  const std::vector<double> href = sh->save();
  BOOST_TEST(href.size() == 6u + 6u + 7u); // strain, stress, header: no cell bytes
  BOOST_TEST(href.back() == -1.);
  auto hre = h5->create_state({});
  hre->restore(href);
  BOOST_TEST((*static_cast<DemPointState<3> &>(*hre).get_cell() == *static_cast<DemPointState<3> &>(*sm).get_cell()));
  {
    auto a = sm->clone(), b = hre->clone();
    mem->update(increment(-3e-4), *sm, *a, om);
    h5->update(increment(-3e-4), *hre, *b, oh);
    BOOST_TEST(same(om.stress, oh.stress));
  }
  BOOST_TEST(h5->create_state({})->save().at(12) >= 1.); // the restored uid 0 is not handed out again
  auto mre = mem->create_state({});
  BOOST_CHECK_THROW(mre->restore(href), std::invalid_argument); // a memory RVE cannot take a file reference
  std::filesystem::remove(hdir + "/point_0_1.h5");
  BOOST_CHECK_THROW(h5->create_state({})->restore(href), std::invalid_argument); // missing restart file
  std::filesystem::remove_all(hdir);
  // flat save -> restore into a fresh state; the next update is bit-identical
  const std::vector<double> flat = sf->save();
  auto                      re   = mem->create_state({});
  re->restore(flat);
  BOOST_TEST(same(re->stress, sm->stress));
  auto a = sm->clone(), b = re->clone();
  mem->update(increment(-3e-4), *sm, *a, om);
  mem->update(increment(-3e-4), *re, *b, of);
  BOOST_TEST(same(om.stress, of.stress));
  BOOST_TEST((*static_cast<DemPointState<3> &>(*a).get_cell() == *static_cast<DemPointState<3> &>(*b).get_cell()));
  std::vector<double> bad(flat.begin(), flat.end() - 1);
  BOOST_CHECK_THROW(re->restore(bad), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(dem_elastic_hands_a_point_to_its_dem_cell)
{
  // slot 1: dem elastic, slot 2: DEM; the point switches after 2 increments (by request)
  auto el = std::make_unique<DemElasticRVE<3>>();
  el->set_settings(small_cell());
  auto dm = std::make_unique<DemRVE<3>>();
  dm->set_settings(small_cell());
  std::vector<std::unique_ptr<rve::RVE<3>>> rves;
  rves.push_back(std::move(el));
  rves.push_back(std::move(dm));
  rve::RveDriven<3> mat;
  mat.set_rves(std::move(rves), 0);
  mat.initialize(MaterialContext());
  const auto         &C = static_cast<const DemElasticRVE<3> &>(mat.rve(0)).data().C;
  std::vector<double> committed(mat.n_state_variables()), state(committed.size());
  mat.initialize_state(dealii::ArrayView<double>(committed.data(), committed.size()));
  MaterialInputs<3>  in(1);
  MaterialOutputs<3> out(1);
  dealii::SymmetricTensor<2, 3> eps;
  std::vector<double>           syy;
  for (int k = 1; k <= 4; ++k)
    {
      if (k == 3)
        mat.request_switch(0, 1);
      in.strain_increment[0]       = dealii::SymmetricTensor<2, 3>();
      in.strain_increment[0][1][1] = -5e-5;
      eps += in.strain_increment[0];
      in.strain[0]    = eps;
      in.committed[0] = dealii::ArrayView<const double>(committed.data(), committed.size());
      in.state[0]     = dealii::ArrayView<double>(state.data(), state.size());
      mat.evaluate(in, out);
      committed = state;
      syy.push_back(out.stress[0][1][1]);
    }
  BOOST_TEST(mat.slot_of(0) == 1u);
  const double s0 = static_cast<const DemElasticRVE<3> &>(mat.rve(0)).data().stress0(1, 1);
  BOOST_TEST(syy[1] == s0 - 1e-4 * C(1, 1), boost::test_tools::tolerance(1e-9)); // elastic
  // the DEM cell brought to eps_yy = -1e-4, then one more increment: close to the elastic line
  const double el3 = s0 - 1.5e-4 * C(1, 1);
  BOOST_TEST(std::abs(syy[2] - el3) < 0.3 * std::abs(el3 - s0));
  BOOST_TEST(static_cast<const DemRVE<3> &>(mat.rve(1)).counters().adoptions == 1u);
}

BOOST_AUTO_TEST_CASE(a_pending_switch_adopts_once_per_committed_state)
{
  // A switch requested between increments is carried out in the next increment, which a
  // quasi-Newton solver evaluates several times from the same committed state. The point must be
  // adopted by its DEM cell once (one adoption per switch), every iteration must start from that
  // adopted cell (the same trial for the same input, bit for bit), and a later increment must not
  // adopt again.
  auto el = std::make_unique<DemElasticRVE<3>>();
  el->set_settings(small_cell());
  auto dm = std::make_unique<DemRVE<3>>();
  dm->set_settings(small_cell());
  std::vector<std::unique_ptr<rve::RVE<3>>> rves;
  rves.push_back(std::move(el));
  rves.push_back(std::move(dm));
  rve::RveDriven<3> mat;
  mat.set_rves(std::move(rves), 0);
  mat.initialize(MaterialContext());
  const auto         &dem = static_cast<const DemRVE<3> &>(mat.rve(1));
  std::vector<double> committed(mat.n_state_variables()), state(committed.size());
  mat.initialize_state(dealii::ArrayView<double>(committed.data(), committed.size()));
  MaterialInputs<3>             in(1);
  MaterialOutputs<3>            out(1);
  dealii::SymmetricTensor<2, 3> eps;
  auto                          evaluate = [&](const double de) {
    in.strain_increment[0]       = dealii::SymmetricTensor<2, 3>();
    in.strain_increment[0][1][1] = de;
    in.strain[0]                 = eps + in.strain_increment[0];
    in.committed[0]              = dealii::ArrayView<const double>(committed.data(), committed.size());
    in.state[0]                  = dealii::ArrayView<double>(state.data(), state.size());
    mat.evaluate(in, out);
    return out.stress[0];
  };
  evaluate(-1e-4); // elastic
  committed = state;
  eps[1][1] = -1e-4;
  mat.request_switch(0, 1);
  // three "iterations" of the next increment, the first and the last with the same input
  const auto s1 = evaluate(-5e-5);
  evaluate(-8e-5);
  const auto s3 = evaluate(-5e-5);
  BOOST_TEST(dem.counters().adoptions == 1u);
  BOOST_TEST(same(s1, s3));
  BOOST_TEST(mat.slot_of(0) == 1u);
  committed = state;
  eps[1][1] -= 5e-5;
  evaluate(-5e-5);
  evaluate(-6e-5);
  BOOST_TEST(dem.counters().adoptions == 1u);
  BOOST_TEST(dem.counters().updates == 5u); // every evaluation after the request ran the DEM cell
}

BOOST_AUTO_TEST_CASE(imperfect_cell_is_looser_and_reequilibrated)
{
  auto        full = make_dem(small_cell());
  auto        imp  = make_dem(small_cell(10));
  const auto &a = full->data(), &b = imp->data();
  BOOST_TEST(b.cell.n_grains() == a.cell.n_grains() - 10);
  BOOST_TEST(b.porosity > a.porosity);
  BOOST_TEST(-b.stress0.trace() / 3. == 416e3, boost::test_tools::tolerance(0.03));
}

BOOST_AUTO_TEST_CASE(a_bad_packing_file_or_variants_with_a_file_name_the_parameter)
{
  auto s  = small_cell();
  s.where = "Material model/Rve-driven/RVE 1/DEM";
  auto expect = [](const auto &call, const std::string &parameter) {
    try
      {
        call();
        BOOST_FAIL("no error");
      }
    catch (const InputError &e)
      {
        BOOST_TEST(std::string(e.what()).find(parameter) != std::string::npos, e.what());
      }
  };
  s.packing_file = "no/such/packing.state";
  DemRVE<3> missing;
  missing.set_settings(s);
  expect([&] { missing.initialize(MaterialContext()); }, "RVE 1/DEM/Packing file");
  // variants are generated from consecutive seeds: a packing file cannot have them
  DemRVE<3> variants;
  variants.set_settings(s);
  expect([&] { variants.set_variants(4); }, "RVE 1/DEM/Packing variants");
}

BOOST_AUTO_TEST_CASE(packing_variants_follow_the_position_and_keep_their_own_cell)
{
  auto r = std::make_unique<DemRVE<3>>();
  r->set_settings(small_cell());
  r->set_variants(3);
  r->initialize(MaterialContext());
  // three distinct packings (consecutive seeds), each at the pressure; variant 0 is the single-packing cell
  BOOST_TEST(r->variant_data(0).porosity == make_dem(small_cell())->data().porosity);
  BOOST_TEST(r->variant_data(1).porosity != r->variant_data(0).porosity);
  BOOST_TEST(r->variant_data(2).porosity != r->variant_data(1).porosity);
  for (unsigned int k = 0; k < 3; ++k)
    BOOST_TEST(-r->variant_data(k).stress0.trace() / 3. == 416e3, boost::test_tools::tolerance(0.03));
  // the map: a function of the position only, every variant used over a grid, another map seed another map
  auto other = std::make_unique<DemRVE<3>>();
  other->set_settings(small_cell());
  other->set_variants(3, 7);
  std::vector<unsigned int> used(3, 0);
  unsigned int              moved = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 21; ++j)
      {
        const dealii::Point<3> x(0.0025 + 0.005 * i, 0.0025 + 0.005 * j, 0.0025);
        const unsigned int     v = r->variant_of(x);
        BOOST_TEST(v == r->variant_of(dealii::Point<3>(x)));
        ++used.at(v);
        moved += other->variant_of(x) != v;
      }
  for (unsigned int k = 0; k < 3; ++k)
    BOOST_TEST(used[k] > 168u / 6u); // at least half the share of a uniform map
  BOOST_TEST(moved > 168u / 3u);
  // a point starts from its variant's cell and stress, updates with its variant's tangent, and keeps the
  // variant through save / restore
  dealii::Point<3> x;
  while (r->variant_of(x) == 0)
    x[0] += 0.001;
  const unsigned int k  = r->variant_of(x);
  auto               st = r->create_state(x);
  BOOST_TEST(static_cast<DemPointState<3> &>(*st).variant == k);
  BOOST_TEST((*static_cast<DemPointState<3> &>(*st).get_cell() == r->variant_data(k).cell));
  BOOST_TEST(st->stress[1][1] == r->variant_data(k).stress0(1, 1));
  auto              up = st->clone();
  rve::RVEOutput<3> out;
  r->update(increment(-1e-4), *st, *up, out);
  BOOST_TEST(out.tangent[1][1][1][1] == r->variant_data(k).C(1, 1));
  auto back = r->create_state({});
  back->restore(up->save());
  BOOST_TEST(static_cast<DemPointState<3> &>(*back).variant == k);
  auto single = make_dem(small_cell()); // one packing: a state of variant k > 0 is refused
  auto lone   = single->create_state({});
  BOOST_CHECK_THROW(lone->restore(up->save()), std::invalid_argument);
  // the time-step estimate takes the stiffest variant (largest eigenvalue of its probed stiffness)
  unsigned int stiffest = 0;
  double       top      = 0.;
  for (unsigned int v = 0; v < 3; ++v)
    {
      const double l =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(r->variant_data(v).C).eigenvalues().maxCoeff();
      if (l > top)
        top = l, stiffest = v;
    }
  BOOST_TEST(r->elastic_stiffness()[1][1][1][1] == r->variant_data(stiffest).C(1, 1));
  BOOST_TEST(r->elastic_stiffness()[0][1][0][1] == r->variant_data(stiffest).C(5, 5));
}

