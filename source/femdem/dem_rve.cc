// The `DEM` and `dem elastic` RVEs (see include/fracas/femdem/dem_rve.h).
#include <fracas/core/input_error.h>
#include <fracas/dem/hdf5_io.h>
#include <fracas/femdem/dem_rve.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fracas::femdem
{
  namespace
  {
    template <int dim>
    constexpr unsigned int n_sym = dim * (dim + 1) / 2;
    constexpr int          vi[6] = {0, 1, 2, 1, 0, 0}, vj[6] = {0, 1, 2, 2, 2, 1};
    int                    voigt(const int i, const int j)
    {
      if (i == j)
        return i;
      const int a = std::min(i, j), b = std::max(i, j);
      return a == 1 ? 3 : (b == 2 ? 4 : 5);
    }
  } // namespace

  template <int dim>
  dealii::SymmetricTensor<4, dim> stiffness_tensor(const Eigen::Matrix<double, 6, 6> &C)
  {
    dealii::SymmetricTensor<4, dim> T;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int l = k; l < dim; ++l)
            T[i][j][k][l] = C(voigt(i, j), voigt(k, l));
    return T;
  }

  template <int dim>
  dealii::SymmetricTensor<2, dim> block(const Eigen::Matrix3d &s)
  {
    dealii::SymmetricTensor<2, dim> t;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = i; j < dim; ++j)
        t[i][j] = 0.5 * (s(i, j) + s(j, i));
    return t;
  }

  template <int dim>
  Eigen::Matrix3d embed(const dealii::SymmetricTensor<2, dim> &e)
  {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        m(i, j) = e[i][j];
    return m;
  }

  // ---------------------------------------------------------------------------- point state
  template <int dim>
  std::shared_ptr<const dem::UnitCell> DemPointState<dim>::get_cell() const
  {
    if (cell)
      return cell;
    if (file.empty())
      throw std::logic_error("DEM RVE: a point state without a cell");
    auto c = std::make_shared<dem::UnitCell>();
    if (storage == StateStorage::hdf5)
      dem::load_hdf5(*c, file);
    else
      c->load(file);
    return c;
  }

  template <int dim>
  std::vector<double> DemPointState<dim>::save() const
  {
    std::vector<double> v;
    for (unsigned int k = 0; k < n_sym<dim>; ++k)
      v.push_back(this->strain.access_raw_entry(k));
    for (unsigned int k = 0; k < n_sym<dim>; ++k)
      v.push_back(this->stress.access_raw_entry(k));
    v.push_back(double(uid));
    v.push_back(double(parity));
    v.push_back(double(steps));
    v.push_back(double(unconverged));
    v.push_back(unbalanced_force_index);
    v.push_back(double(variant));
    if (storage == StateStorage::hdf5 && !cell)
      {
        v.push_back(-1.); // the cell is in its HDF5 restart file, named by uid and parity
        return v;
      }
    std::ostringstream o(std::ios::binary);
    get_cell()->save(o);
    const std::string bytes = o.str();
    v.push_back(double(bytes.size()));
    const std::size_t n0 = v.size();
    v.resize(n0 + (bytes.size() + sizeof(double) - 1) / sizeof(double), 0.);
    std::memcpy(v.data() + n0, bytes.data(), bytes.size());
    return v;
  }

  template <int dim>
  void DemPointState<dim>::restore(const std::vector<double> &v)
  {
    const std::size_t head = 2 * n_sym<dim> + 7;
    if (v.size() < head)
      throw std::invalid_argument("DEM RVE state: too short (" + std::to_string(v.size()) + " values)");
    for (unsigned int k = 0; k < n_sym<dim>; ++k)
      {
        this->strain.access_raw_entry(k) = v[k];
        this->stress.access_raw_entry(k) = v[n_sym<dim> + k];
      }
    unsigned int p         = 2 * n_sym<dim>;
    uid                    = static_cast<unsigned long>(v[p++]);
    parity                 = static_cast<int>(v[p++]);
    steps                  = static_cast<unsigned long>(v[p++]);
    unconverged            = static_cast<unsigned long>(v[p++]);
    unbalanced_force_index = v[p++];
    variant                = static_cast<unsigned int>(v[p++]);
    if (owner)
      {
        owner->reserve_uid(uid);
        if (variant >= owner->n_variants())
          throw std::invalid_argument("DEM RVE state: packing variant " + std::to_string(variant) + ", but this RVE has " +
                                      std::to_string(owner->n_variants()) + " (Packing variants)");
      }
    if (v[p] == -1.)
      {
        // the cell stays in its HDF5 restart file
        if (v.size() != head)
          throw std::invalid_argument("DEM RVE state: a reference to an HDF5 file must not carry cell bytes");
        if (storage != StateStorage::hdf5 || directory.empty())
          throw std::invalid_argument("DEM RVE state: names an HDF5 restart file, but this RVE's State storage is not hdf5");
        file = directory + "/point_" + std::to_string(uid) + "_" + std::to_string(parity) + ".h5";
        if (!std::filesystem::exists(file))
          throw std::invalid_argument("DEM RVE state: the restart file " + file + " is missing");
        cell.reset();
        return;
      }
    const std::size_t nb   = static_cast<std::size_t>(v[p++]);
    if (v.size() != head + (nb + sizeof(double) - 1) / sizeof(double))
      throw std::invalid_argument("DEM RVE state: cell bytes do not match the vector length");
    std::string bytes(nb, '\0');
    std::memcpy(bytes.data(), v.data() + head, nb);
    std::istringstream in(bytes, std::ios::binary);
    auto               c = std::make_shared<dem::UnitCell>();
    c->load(in, "DEM RVE state");
    cell = c;
    file.clear();
  }

  // ---------------------------------------------------------------------------- DEM
  template <int dim>
  void DemRVE<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    DemCellSettings::declare_parameters(prm);
    prm.declare_entry("State storage", "memory", dealii::Patterns::Selection("memory|hdf5|binary"),
                      "memory: each point's cell in memory; hdf5: each point's cell in its own HDF5 restart file "
                      "point_<id>_<0|1>.h5 (two alternating files, committed and trial) under State directory, "
                      "and checkpoints name these files instead of copying the cells; binary: the same with the "
                      "binary UnitCell format (.state), checkpoints copy the cells.");
    prm.declare_entry("State directory", "dem_point_states", dealii::Patterns::Anything(),
                      "Directory of the per-point files (State storage = hdf5 or binary); created if missing.");
    prm.declare_entry("Packing variants", "1", dealii::Patterns::Integer(1, 64),
                      "1: every point starts from the one packing. n > 1: n packings are generated with the seeds "
                      "Random seed, Random seed + 1, ..., + n - 1 (a generated packing only, not a Packing file), and "
                      "each point starts from the one a hash of its position picks (the same on any number of "
                      "ranks): a specimen whose points differ as the seeds' cells do.");
    prm.declare_entry("Variant map seed", "0", dealii::Patterns::Integer(0),
                      "Mixed into the hash of Packing variants: another map of the same variants over the points.");
  }

  template <int dim>
  void DemRVE<dim>::parse_parameters(dealii::ParameterHandler &prm)
  {
    DemCellSettings st;
    st.parse_parameters(prm, this->get_parameter_path());
    const std::string  kind = prm.get("State storage");
    const StateStorage storage_kind =
      kind == "hdf5" ? StateStorage::hdf5 : (kind == "binary" ? StateStorage::binary : StateStorage::memory);
    const std::string dir = prm.get("State directory");
    require(storage_kind == StateStorage::memory || !dir.empty(), this->get_parameter_path() + "/State directory",
            "must not be empty");
    set_settings(st, storage_kind, dir);
    const auto nv = static_cast<unsigned int>(prm.get_integer("Packing variants"));
    require(nv == 1 || st.packing_file.empty(), this->get_parameter_path() + "/Packing variants",
            "variants are generated from consecutive seeds: leave Packing file empty, or set 1");
    set_variants(nv, static_cast<unsigned long>(prm.get_integer("Variant map seed")));
  }

  template <int dim>
  void DemRVE<dim>::set_variants(const unsigned int n, const unsigned long seed)
  {
    if (n < 1)
      throw InputError(s.where + "/Packing variants", "must be at least 1");
    if (n > 1 && !s.packing_file.empty())
      throw InputError(s.where + "/Packing variants", "variants need a generated packing (Packing file empty)");
    n_var    = n;
    map_seed = seed;
  }

  template <int dim>
  unsigned int DemRVE<dim>::variant_of(const dealii::Point<dim> &x) const
  {
    if (n_var == 1)
      return 0;
    // splitmix64 over the position rounded to 1 nm: every rank computes a point's coordinates
    // with the same arithmetic, so the map does not depend on the partition
    auto mix = [](std::uint64_t z) {
      z += 0x9e3779b97f4a7c15ULL;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      return z ^ (z >> 31);
    };
    std::uint64_t h = mix(map_seed);
    for (unsigned int d = 0; d < dim; ++d)
      h = mix(h ^ static_cast<std::uint64_t>(std::llround(x[d] * 1e9)));
    return static_cast<unsigned int>(h % n_var);
  }

  template <int dim>
  void DemRVE<dim>::set_settings(const DemCellSettings &st, const StateStorage kind, const std::string &dir)
  {
    s         = st;
    storage   = kind;
    directory = dir;
  }

  template <int dim>
  std::string DemRVE<dim>::state_file(const unsigned long uid, const int parity) const
  {
    return directory + "/point_" + std::to_string(uid) + "_" + std::to_string(parity) +
           (storage == StateStorage::hdf5 ? ".h5" : ".state");
  }

  template <int dim>
  void DemRVE<dim>::reserve_uid(const unsigned long uid) const
  {
    unsigned long cur = next_uid.load();
    while (cur <= uid && !next_uid.compare_exchange_weak(cur, uid + 1))
      {
      }
  }

  template <int dim>
  void DemRVE<dim>::initialize(const MaterialContext &ctx)
  {
    this->context = ctx;
    variants.clear();
    variant_stiffness.clear();
    double top = -1.;
    for (unsigned int k = 0; k < n_var; ++k)
      {
        DemCellSettings sk = s;
        sk.seed += k;
        variants.push_back(dem_cell(sk));
        variant_stiffness.push_back(stiffness_tensor<dim>(variants.back()->C));
        // the stiffest variant (largest eigenvalue of its probed stiffness) serves the time-step estimates
        const double lmax = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(variants.back()->C)
                              .eigenvalues()
                              .maxCoeff();
        if (lmax > top)
          top = lmax, stiffest = k;
      }
    cell = variants.front();
    if (storage != StateStorage::memory)
      {
        std::error_code ec;
        std::filesystem::create_directories(directory, ec);
        if (ec)
          throw InputError(this->get_parameter_path() + "/State directory", "cannot create " + directory);
      }
  }

  template <int dim>
  void DemRVE<dim>::store(DemPointState<dim> &st, dem::UnitCell &&c) const
  {
    if (storage == StateStorage::memory)
      {
        st.cell = std::make_shared<const dem::UnitCell>(std::move(c));
        st.file.clear();
        return;
      }
    // the trial goes to the file the committed state does not use
    st.parity = 1 - st.parity;
    st.file   = state_file(st.uid, st.parity);
    if (storage == StateStorage::hdf5)
      dem::save_hdf5(c, st.file);
    else
      c.save(st.file);
    st.cell.reset();
  }

  template <int dim>
  std::unique_ptr<rve::RVEPointState<dim>> DemRVE<dim>::create_state(const dealii::Point<dim> &x) const
  {
    auto        st = std::make_unique<DemPointState<dim>>();
    st->variant    = variant_of(x);
    const auto &vc = variants.at(st->variant);
    st->uid        = next_uid++;
    st->stress     = block<dim>(vc->stress0);
    st->cell       = std::shared_ptr<const dem::UnitCell>(vc, &vc->cell); // the shared starting cell
    st->storage   = storage;
    st->directory = directory;
    st->owner     = this;
    // (a file is first written by the first update: until then the point is the shared cell)
    return st;
  }

  template <int dim>
  std::unique_ptr<rve::RVEPointState<dim>> DemRVE<dim>::adopt(const dealii::Point<dim> &x,
                                                             const dealii::SymmetricTensor<2, dim> &strain,
                                                             const dealii::SymmetricTensor<2, dim> &) const
  {
    // Bring a fresh cell to the point's current strain along a proportional path.
    auto          st = create_state(x);
    auto         &d  = static_cast<DemPointState<dim> &>(*st);
    dem::UnitCell c  = variants.at(d.variant)->cell;
    bool          ok;
    double        iuf = 0.;
    const auto    n   = drive(c, embed<dim>(strain), s, ok, iuf);
    d.steps += n;
    d.unconverged += ok ? 0 : 1;
    d.unbalanced_force_index = iuf;
    d.strain                 = strain;
    d.stress                 = block<dim>(c.stress());
    store(d, std::move(c));
    count.adoptions++;
    count.adoption_steps += n;
    return st;
  }

  template <int dim>
  void DemRVE<dim>::update(const rve::RVEInput<dim> &in, const rve::RVEPointState<dim> &committed_base,
                           rve::RVEPointState<dim> &updated_base, rve::RVEOutput<dim> &out) const
  {
    const auto &committed = dynamic_cast<const DemPointState<dim> &>(committed_base);
    auto       &updated   = dynamic_cast<DemPointState<dim> &>(updated_base);
    dem::UnitCell c       = *committed.get_cell();
    bool          ok;
    double        iuf = committed.unbalanced_force_index;
    const auto    n   = drive(c, embed<dim>(in.strain_increment), s, ok, iuf);
    const Eigen::Matrix3d sig = c.stress();
    if (!sig.allFinite())
      throw NumericalFailure("DEM RVE: non-finite stress in the cell of point " + std::to_string(committed.uid), 0, 0.);
    updated.uid                    = committed.uid;
    updated.parity                 = committed.parity;
    updated.storage                = storage;
    updated.directory              = directory;
    updated.owner                  = this;
    updated.steps                  = committed.steps + n;
    updated.unconverged            = committed.unconverged + (ok ? 0 : 1);
    updated.unbalanced_force_index = iuf;
    updated.variant                = committed.variant;
    updated.strain                 = committed.strain + in.strain_increment;
    updated.stress                 = block<dim>(sig);
    out.stress                     = updated.stress;
    out.tangent                    = variant_stiffness.at(committed.variant);
    out.stored_energy_density      = c.elastic_energy() / c.periodic_cell().volume();
    out.dissipated_energy_density  = 0.; // not tracked per point
    count.updates++;
    count.steps += n;
    count.unconverged += ok ? 0 : 1;
    store(updated, std::move(c));
  }

  template <int dim>
  dealii::SymmetricTensor<4, dim> DemRVE<dim>::elastic_stiffness() const
  {
    return variant_stiffness.at(stiffest); // the stiffest variant: a safe critical time step
  }

  template <int dim>
  double DemRVE<dim>::density() const
  {
    double porosity = 0.; // the variants' mean
    for (const auto &v : variants)
      porosity += v->porosity / variants.size();
    return s.density * (1. - porosity); // bulk density of the granular material (no DEM mass scaling)
  }

  template <int dim>
  double DemRVE<dim>::relative_cost() const
  {
    return 100. * cell->cell.n_grains(); // ~ grains x relaxation steps / cost of an elastic update
  }

  // ---------------------------------------------------------------------------- dem elastic
  template <int dim>
  void DemElasticRVE<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    DemCellSettings::declare_parameters(prm);
  }

  template <int dim>
  void DemElasticRVE<dim>::parse_parameters(dealii::ParameterHandler &prm)
  {
    DemCellSettings st;
    st.parse_parameters(prm, this->get_parameter_path());
    set_settings(st);
  }

  template <int dim>
  void DemElasticRVE<dim>::set_settings(const DemCellSettings &st)
  {
    s = st;
  }

  template <int dim>
  void DemElasticRVE<dim>::initialize(const MaterialContext &ctx)
  {
    this->context = ctx;
    cell          = dem_cell(s);
    C             = stiffness_tensor<dim>(cell->C);
    sigma0        = block<dim>(cell->stress0);
  }

  namespace
  {
    template <int dim>
    class ElasticState : public rve::RVEPointState<dim>
    {
    public:
      std::unique_ptr<rve::RVEPointState<dim>> clone() const override { return std::make_unique<ElasticState>(*this); }
      std::vector<double>                      save() const override
      {
        std::vector<double> v;
        for (unsigned int k = 0; k < n_sym<dim>; ++k)
          v.push_back(this->strain.access_raw_entry(k));
        for (unsigned int k = 0; k < n_sym<dim>; ++k)
          v.push_back(this->stress.access_raw_entry(k));
        return v;
      }
      void restore(const std::vector<double> &v) override
      {
        if (v.size() != 2 * n_sym<dim>)
          throw std::invalid_argument("dem elastic RVE state: wrong length");
        for (unsigned int k = 0; k < n_sym<dim>; ++k)
          {
            this->strain.access_raw_entry(k) = v[k];
            this->stress.access_raw_entry(k) = v[n_sym<dim> + k];
          }
      }
    };
  } // namespace

  template <int dim>
  std::unique_ptr<rve::RVEPointState<dim>> DemElasticRVE<dim>::create_state(const dealii::Point<dim> &) const
  {
    auto st    = std::make_unique<ElasticState<dim>>();
    st->stress = sigma0;
    return st;
  }

  template <int dim>
  std::unique_ptr<rve::RVEPointState<dim>> DemElasticRVE<dim>::adopt(const dealii::Point<dim> &,
                                                                    const dealii::SymmetricTensor<2, dim> &strain,
                                                                    const dealii::SymmetricTensor<2, dim> &) const
  {
    auto st    = std::make_unique<ElasticState<dim>>();
    st->strain = strain;
    st->stress = sigma0 + C * strain;
    return st;
  }

  template <int dim>
  void DemElasticRVE<dim>::update(const rve::RVEInput<dim> &in, const rve::RVEPointState<dim> &committed,
                                  rve::RVEPointState<dim> &updated, rve::RVEOutput<dim> &out) const
  {
    // incremental, so that it follows the same strain measure as the DEM cell it stands for
    updated.strain                = committed.strain + in.strain_increment;
    updated.stress                = sigma0 + C * updated.strain;
    out.stress                    = updated.stress;
    out.tangent                   = C;
    out.stored_energy_density     = 0.5 * ((updated.stress - sigma0) * updated.strain);
    out.dissipated_energy_density = 0.;
  }

  template <int dim>
  double DemElasticRVE<dim>::density() const
  {
    return s.density * (1. - cell->porosity);
  }

  template class DemPointState<2>;
  template class DemPointState<3>;
  template class DemRVE<2>;
  template class DemRVE<3>;
  template class DemElasticRVE<2>;
  template class DemElasticRVE<3>;
  template dealii::SymmetricTensor<4, 2> stiffness_tensor<2>(const Eigen::Matrix<double, 6, 6> &);
  template dealii::SymmetricTensor<4, 3> stiffness_tensor<3>(const Eigen::Matrix<double, 6, 6> &);
  template dealii::SymmetricTensor<2, 2> block<2>(const Eigen::Matrix3d &);
  template dealii::SymmetricTensor<2, 3> block<3>(const Eigen::Matrix3d &);
  template Eigen::Matrix3d embed<2>(const dealii::SymmetricTensor<2, 2> &);
  template Eigen::Matrix3d embed<3>(const dealii::SymmetricTensor<2, 3> &);
} // namespace fracas::femdem

FRACAS_REGISTER_RVE(fracas::femdem::DemRVE, "DEM",
                    "One periodic DEM unit cell per point (seed Ch. 2, Box 2.1): driven by the strain increment, "
                    "relaxed to the I_uf threshold (eq. 2.57), Cauchy stress by eq. 2.44b; no rotation (the "
                    "corotational decorator does that). Tangent: the probed small-strain stiffness (not consistent).")
FRACAS_REGISTER_RVE(fracas::femdem::DemElasticRVE, "dem elastic",
                    "Linear elastic about the packing's initial stress, with the stiffness measured from the same "
                    "DEM cell by six small-strain probes (the cheap fidelity of adaptive FEM x DEM runs).")
