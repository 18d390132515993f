// Direct homogenization of a periodic unit cell, seed Ch. 4 §4.2 (eqs. 4.1-4.4, 4.9).
#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <fracas/core/input_error.h>
#include <fracas/rve/periodic_homogenization.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>

namespace fracas
{
  namespace rve
  {
    using namespace dealii;

    unsigned int full_index(const unsigned int dim, const unsigned int i, const unsigned int j)
    {
      if (dim == 3)
        return voigt_index(i, j);
      // 2D: 11, 22, 33, 12
      if (i == j)
        return i;
      return 3;
    }

    Eigen::MatrixXd phase_stiffness_full(const Phase &p, const unsigned int dim)
    {
      if (dim == 3)
        return p.C;
      const int       map[4] = {0, 1, 2, 5};
      Eigen::MatrixXd C(4, 4);
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          C(a, b) = p.C(map[a], map[b]);
      return C;
    }

    namespace
    {
      using Clock = std::chrono::steady_clock;
      double seconds_since(const Clock::time_point t)
      {
        return std::chrono::duration<double>(Clock::now() - t).count();
      }

      SymmetricTensor<4, 3> tensor_of(const Voigt6 &C)
      {
        SymmetricTensor<4, 3> T;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = i; j < 3; ++j)
            for (unsigned int k = 0; k < 3; ++k)
              for (unsigned int l = k; l < 3; ++l)
                T[i][j][k][l] = C(voigt_index(i, j), voigt_index(k, l));
        return T;
      }

      template <int dim>
      SymmetricTensor<4, dim> restrict_tensor(const SymmetricTensor<4, 3> &T)
      {
        SymmetricTensor<4, dim> R;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            for (unsigned int k = 0; k < dim; ++k)
              for (unsigned int l = k; l < dim; ++l)
                R[i][j][k][l] = T[i][j][k][l];
        return R;
      }

      template <int dim>
      SymmetricTensor<2, 3> embed(const SymmetricTensor<2, dim> &e)
      {
        SymmetricTensor<2, 3> E;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            E[i][j] = e[i][j];
        return E;
      }

      template <int dim>
      SymmetricTensor<2, dim> restrict2(const SymmetricTensor<2, 3> &e)
      {
        SymmetricTensor<2, dim> R;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = i; j < dim; ++j)
            R[i][j] = e[i][j];
        return R;
      }

      /** Components (i, j) of the load cases, in the order of C_full. */
      std::vector<std::pair<unsigned int, unsigned int>> load_components(const unsigned int dim)
      {
        if (dim == 3)
          return {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
        return {{0, 0}, {1, 1}, {2, 2}, {0, 1}};
      }

      /** Boundary ids 2d / 2d+1 on the faces x_d = min / max of the bounding box; throws unless
          every boundary face lies on one of them (the cell must be a box). */
      template <int dim>
      void color_box_faces(Triangulation<dim> &tria, const UnitCellDescription &cell,
                           Point<dim> &lo, Point<dim> &hi)
      {
        const auto box = GridTools::compute_bounding_box(tria);
        lo             = box.get_boundary_points().first;
        hi             = box.get_boundary_points().second;
        const double tol = 1e-8 * lo.distance(hi);
        for (const auto &c : tria.active_cell_iterators())
          for (const unsigned int f : c->face_indices())
            if (c->face(f)->at_boundary())
              {
                const Point<dim> x  = c->face(f)->center();
                bool             ok = false;
                for (unsigned int d = 0; d < dim && !ok; ++d)
                  {
                    bool all_lo = true, all_hi = true;
                    for (const unsigned int v : c->face(f)->vertex_indices())
                      {
                        all_lo = all_lo && std::abs(c->face(f)->vertex(v)[d] - lo[d]) < tol;
                        all_hi = all_hi && std::abs(c->face(f)->vertex(v)[d] - hi[d]) < tol;
                      }
                    if (all_lo || all_hi)
                      {
                        c->face(f)->set_boundary_id(2 * d + (all_hi ? 1 : 0));
                        ok = true;
                      }
                  }
                if (!ok)
                  {
                    std::ostringstream s;
                    s << "the mesh is not a box cell: boundary face at " << x
                      << " lies on no face of its bounding box";
                    throw InputError(cell.parameter(cell.type == CellType::gmsh ? "Mesh file" : "Cell type"), s.str());
                  }
              }
      }

      template <int dim>
      void make_mesh(const UnitCellDescription &cell, Triangulation<dim> &tria, Point<dim> &lo,
                     Point<dim> &hi)
      {
        Point<dim>                p0, p1;
        std::vector<unsigned int> reps(dim, cell.elements_per_side);
        for (unsigned int d = 0; d < dim; ++d)
          p1[d] = cell.size[d];
        if (cell.type == CellType::gmsh)
          {
            GridIn<dim>   gi;
            std::ifstream in(cell.mesh_file);
            if (!in)
              throw InputError(cell.parameter("Mesh file"), "cannot open '" + cell.mesh_file + "'");
            gi.attach_triangulation(tria);
            try
              {
                gi.read_msh(in);
              }
            catch (const ExceptionBase &e)
              {
                throw InputError(cell.parameter("Mesh file"),
                                 "cannot read '" + cell.mesh_file + "' as a gmsh mesh of quadrilaterals/"
                                 "hexahedra: " + std::string(e.get_exc_name()));
              }
            for (const auto &c : tria.active_cell_iterators())
              {
                const unsigned int id = c->material_id();
                unsigned int       ph = id;
                if (!cell.physical_to_phase.empty())
                  {
                    const auto it = cell.physical_to_phase.find(id);
                    if (it == cell.physical_to_phase.end())
                      throw InputError(cell.parameter("Physical groups"),
                                       "physical group " + std::to_string(id) + " of the mesh has no phase");
                    ph = it->second;
                  }
                if (ph >= cell.phases.size())
                  throw InputError(cell.parameter("Physical groups"),
                                   "physical group " + std::to_string(id) + " maps to phase " + std::to_string(ph) +
                                     " but only " + std::to_string(cell.phases.size()) + " phases are given");
                c->set_material_id(ph);
              }
          }
        else if (cell.type == CellType::voxels)
          {
            for (unsigned int d = 0; d < dim; ++d)
              reps[d] = cell.voxel_counts[d];
            GridGenerator::subdivided_hyper_rectangle(tria, reps, p0, p1);
            for (const auto &c : tria.active_cell_iterators())
              {
                const Point<dim> x = c->center();
                unsigned int     index = 0, stride = 1;
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    const unsigned int k = std::min<unsigned int>(
                      reps[d] - 1, static_cast<unsigned int>(std::floor(x[d] / cell.size[d] * reps[d])));
                    index += k * stride;
                    stride *= reps[d];
                  }
                c->set_material_id(cell.voxels[index]);
              }
          }
        else
          {
            GridGenerator::subdivided_hyper_rectangle(tria, reps, p0, p1);
            for (const auto &c : tria.active_cell_iterators())
              c->set_material_id(0);
          }
        color_box_faces(tria, cell, lo, hi);
        tria.refine_global(cell.global_refinements);
      }

      template <int dim>
      HomogenizationResult run(const UnitCellDescription &cell)
      {
        const auto         t0 = Clock::now();
        HomogenizationResult r;
        r.dim = dim;
        cell.check();
        const unsigned int np = cell.phases.size();

        Triangulation<dim> tria;
        Point<dim>         lo, hi;
        make_mesh(cell, tria, lo, hi);

        FESystem<dim>   fe(FE_Q<dim>(cell.degree), dim);
        DoFHandler<dim> dof(tria);
        dof.distribute_dofs(fe);

        // Periodicity constraints on opposite faces, then pin one node (rigid translation).
        AffineConstraints<double> constraints;
        for (unsigned int d = 0; d < dim; ++d)
          {
            std::vector<GridTools::PeriodicFacePair<typename DoFHandler<dim>::cell_iterator>> pairs;
            unsigned int n_faces = 0, n_faces_hi = 0;
            for (const auto &c : tria.cell_iterators_on_level(0))
              for (const unsigned int f : c->face_indices())
                if (c->face(f)->at_boundary())
                  {
                    n_faces += c->face(f)->boundary_id() == 2 * d;
                    n_faces_hi += c->face(f)->boundary_id() == 2 * d + 1;
                  }
            std::string why;
            try
              {
                GridTools::collect_periodic_faces(dof, 2 * d, 2 * d + 1, d, pairs);
              }
            catch (const ExceptionBase &)
              {
                why = " (deal.II: unmatched faces on periodic boundaries)";
                pairs.clear();
              }
            if (!why.empty() || pairs.size() != n_faces || n_faces != n_faces_hi)
              throw InputError(cell.parameter(cell.type == CellType::gmsh ? "Mesh file" : "Cell type"),
                               "non-periodic mesh: of the " + std::to_string(n_faces) + " and " +
                                 std::to_string(n_faces_hi) + " faces on the two sides normal to axis " +
                                 std::to_string(d) + ", only " + std::to_string(pairs.size()) +
                                 " match as periodic pairs: opposite faces of a unit cell must carry "
                                 "the same face mesh" + why);
            DoFTools::make_periodicity_constraints<dim, dim>(pairs, constraints);
          }
        for (unsigned int comp = 0; comp < dim; ++comp)
          {
            const ComponentMask mask = fe.component_mask(FEValuesExtractors::Scalar(comp));
            const IndexSet      dofs = DoFTools::extract_dofs(dof, mask);
            for (const auto i : dofs)
              if (!constraints.is_constrained(i))
                {
                  constraints.add_line(i);
                  break;
                }
          }
        constraints.close();

        DynamicSparsityPattern dsp(dof.n_dofs());
        DoFTools::make_sparsity_pattern(dof, dsp, constraints, false);
        SparsityPattern sp;
        sp.copy_from(dsp);
        SparseMatrix<double> K(sp);

        const auto               comps = load_components(dim);
        const unsigned int       nl    = comps.size();
        std::vector<Vector<double>> rhs(nl, Vector<double>(dof.n_dofs())), sol = rhs;

        // Per phase: 3D tensor, its in-plane restriction, and C : E^J for each unit strain.
        std::vector<SymmetricTensor<4, 3>>                C3(np);
        std::vector<SymmetricTensor<4, dim>>              Cd(np);
        std::vector<std::vector<SymmetricTensor<2, 3>>>   sigmaE(np, std::vector<SymmetricTensor<2, 3>>(nl));
        std::vector<SymmetricTensor<2, 3>>                E(nl);
        for (unsigned int J = 0; J < nl; ++J)
          E[J][comps[J].first][comps[J].second] = (comps[J].first == comps[J].second) ? 1. : 0.5;
        for (unsigned int b = 0; b < np; ++b)
          {
            C3[b] = tensor_of(cell.phases[b].C);
            Cd[b] = restrict_tensor<dim>(C3[b]);
            for (unsigned int J = 0; J < nl; ++J)
              sigmaE[b][J] = C3[b] * E[J];
          }

        const bool           per_point = cell.phase_per_point();
        const QGauss<dim>    q_mesh(cell.degree + 1);
        const QIterated<dim> q_param(QGauss<1>(cell.degree + 1), cell.quadrature_subdivisions);
        const Quadrature<dim> &quad = per_point ? static_cast<const Quadrature<dim> &>(q_param) :
                                                  static_cast<const Quadrature<dim> &>(q_mesh);
        FEValues<dim> fv(fe, quad, update_gradients | update_JxW_values | update_quadrature_points);
        const FEValuesExtractors::Vector u(0);
        const unsigned int               nd = fe.n_dofs_per_cell(), nq = quad.size();
        FullMatrix<double>               Kc(nd, nd);
        std::vector<Vector<double>>      fc(nl, Vector<double>(nd));
        std::vector<types::global_dof_index> ids(nd);
        std::vector<SymmetricTensor<2, dim>> eps(nd);
        auto phase_of = [&](const typename DoFHandler<dim>::active_cell_iterator &c, const unsigned int q) {
          if (!per_point)
            return static_cast<unsigned int>(c->material_id());
          std::array<double, 3> y{};
          const Point<dim>     &x = fv.quadrature_point(q);
          for (unsigned int d = 0; d < dim; ++d)
            y[d] = x[d] - lo[d];
          return cell.phase_at(y);
        };
        r.setup_seconds = seconds_since(t0);

        const auto t1 = Clock::now();
        for (const auto &c : dof.active_cell_iterators())
          {
            fv.reinit(c);
            Kc = 0;
            for (auto &f : fc)
              f = 0;
            for (unsigned int q = 0; q < nq; ++q)
              {
                const unsigned int b  = phase_of(c, q);
                const double       dx = fv.JxW(q);
                for (unsigned int i = 0; i < nd; ++i)
                  eps[i] = fv[u].symmetric_gradient(i, q);
                for (unsigned int j = 0; j < nd; ++j)
                  {
                    const SymmetricTensor<2, dim> Ce = Cd[b] * eps[j];
                    for (unsigned int i = 0; i < nd; ++i)
                      Kc(i, j) += (eps[i] * Ce) * dx;
                  }
                for (unsigned int J = 0; J < nl; ++J)
                  {
                    const SymmetricTensor<2, dim> s = restrict2<dim>(sigmaE[b][J]);
                    for (unsigned int i = 0; i < nd; ++i)
                      fc[J](i) -= (eps[i] * s) * dx;
                  }
              }
            c->get_dof_indices(ids);
            constraints.distribute_local_to_global(Kc, fc[0], ids, K, rhs[0]);
            for (unsigned int J = 1; J < nl; ++J)
              constraints.distribute_local_to_global(fc[J], ids, rhs[J]);
          }
        r.assemble_seconds = seconds_since(t1);

        const auto t2 = Clock::now();
        // Direct (UMFPACK, one factorization for all load cases) in 2D; CG with SSOR in 3D, where
        // the fill-in of a direct factorization costs more than the iterations.
        const bool use_direct = cell.solver == "direct" || (cell.solver == "auto" && dim == 2);
        try
          {
            if (use_direct)
              {
                SparseDirectUMFPACK direct;
                direct.initialize(K);
                for (unsigned int J = 0; J < nl; ++J)
                  direct.vmult(sol[J], rhs[J]);
              }
            else
              {
                PreconditionSSOR<SparseMatrix<double>> ssor;
                ssor.initialize(K, 1.2);
                for (unsigned int J = 0; J < nl; ++J)
                  {
                    SolverControl            control(10 * dof.n_dofs() + 100, 1e-13 * rhs[J].l2_norm() + 1e-300);
                    SolverCG<Vector<double>> cg(control);
                    cg.solve(K, sol[J], rhs[J], ssor);
                    r.cg_iterations += control.last_step();
                  }
              }
            for (unsigned int J = 0; J < nl; ++J)
              {
                constraints.distribute(sol[J]);
                for (const double v : sol[J])
                  if (!std::isfinite(v))
                    throw NumericalFailure("unit-cell fluctuation is not finite (singular cell problem)", 0, 0.);
              }
          }
        catch (const ExceptionBase &e)
          {
            throw NumericalFailure(std::string("unit-cell problem could not be solved (singular?): ") + e.get_exc_name(), 0, 0.);
          }
        r.solve_seconds = seconds_since(t2);

        // Cell and phase averages (eq. 4.4, 4.9).
        std::vector<SymmetricTensor<2, 3>>              avg_sigma(nl);
        std::vector<std::vector<SymmetricTensor<2, 3>>> ph_eps(np, std::vector<SymmetricTensor<2, 3>>(nl)),
          ph_sig = ph_eps;
        std::vector<double> vol(np, 0.);
        double              V = 0;
        std::vector<std::vector<SymmetricTensor<2, dim>>> grads(nl, std::vector<SymmetricTensor<2, dim>>(nq));
        for (const auto &c : dof.active_cell_iterators())
          {
            fv.reinit(c);
            for (unsigned int J = 0; J < nl; ++J)
              fv[u].get_function_symmetric_gradients(sol[J], grads[J]);
            for (unsigned int q = 0; q < nq; ++q)
              {
                const unsigned int b  = phase_of(c, q);
                const double       dx = fv.JxW(q);
                vol[b] += dx;
                V += dx;
                for (unsigned int J = 0; J < nl; ++J)
                  {
                    const SymmetricTensor<2, 3> e = E[J] + embed<dim>(grads[J][q]);
                    const SymmetricTensor<2, 3> s = C3[b] * e;
                    avg_sigma[J] += s * dx;
                    ph_eps[b][J] += e * dx;
                    ph_sig[b][J] += s * dx;
                  }
              }
          }

        r.C_full.resize(nl, nl);
        for (unsigned int J = 0; J < nl; ++J)
          for (unsigned int I = 0; I < nl; ++I)
            r.C_full(I, J) = avg_sigma[J][comps[I].first][comps[I].second] / V;
        if (!r.C_full.allFinite())
          throw NumericalFailure("effective stiffness is not finite", 0, 0.);
        r.volume_fractions.resize(np);
        r.density = 0;
        for (unsigned int b = 0; b < np; ++b)
          {
            r.volume_fractions[b] = vol[b] / V;
            r.density += r.volume_fractions[b] * cell.phases[b].density;
          }
        const Eigen::MatrixXd Cinv = r.C_full.inverse();
        r.strain_concentration.assign(np, Eigen::MatrixXd::Zero(nl, nl));
        r.stress_influence.assign(np, Eigen::MatrixXd::Zero(nl, nl));
        for (unsigned int b = 0; b < np; ++b)
          if (vol[b] > 0)
            {
              Eigen::MatrixXd B(nl, nl);
              for (unsigned int J = 0; J < nl; ++J)
                for (unsigned int I = 0; I < nl; ++I)
                  {
                    const auto [i, j] = comps[I];
                    r.strain_concentration[b](I, J) = ph_eps[b][J][i][j] / vol[b] * (i == j ? 1. : 2.);
                    B(I, J)                          = ph_sig[b][J][i][j] / vol[b];
                  }
              r.stress_influence[b] = B * Cinv; // eq. (4.4): <sigma>_b = M^b <sigma>
            }

        if (dim == 3)
          {
            r.C         = r.C_full;
            r.constants = engineering_constants(r.C_full);
          }
        else
          {
            const int idx[3] = {0, 1, 3};
            r.C.resize(3, 3);
            r.C_plane_stress.resize(3, 3);
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b)
                {
                  r.C(a, b)              = r.C_full(idx[a], idx[b]);
                  r.C_plane_stress(a, b) = r.C_full(idx[a], idx[b]) - r.C_full(idx[a], 2) * r.C_full(2, idx[b]) / r.C_full(2, 2);
                }
            Voigt6    C6  = Voigt6::Identity();
            const int m[4] = {0, 1, 2, 5};
            for (int a = 0; a < 4; ++a)
              for (int b = 0; b < 4; ++b)
                C6(m[a], m[b]) = r.C_full(a, b);
            r.constants     = engineering_constants(C6);
            r.constants.G23 = r.constants.G13 = std::numeric_limits<double>::quiet_NaN();
          }
        const double lmin = r.min_eigenvalue();
        if (!(lmin > 1e-12 * r.C_full.cwiseAbs().maxCoeff()))
          throw NumericalFailure("effective stiffness is not positive definite (smallest eigenvalue " +
                                   std::to_string(lmin) + ")", 0, 0.);
        r.n_cells      = tria.n_active_cells();
        r.n_dofs       = dof.n_dofs();
        r.n_load_cases = nl;
        r.wall_seconds = seconds_since(t0);
        return r;
      }

      std::mutex                                                         cache_mutex;
      std::map<std::string, std::shared_ptr<const HomogenizationResult>> cache;
      unsigned long                                                      n_computations = 0;
    } // namespace

    HomogenizationResult compute_homogenization(const UnitCellDescription &cell)
    {
      return cell.dim == 2 ? run<2>(cell) : run<3>(cell);
    }

    std::shared_ptr<const HomogenizationResult> homogenize(const UnitCellDescription &cell)
    {
      const std::string           key = cell.key();
      std::lock_guard<std::mutex> lock(cache_mutex);
      const auto                  it = cache.find(key);
      if (it != cache.end())
        return it->second;
      auto r = std::make_shared<const HomogenizationResult>(compute_homogenization(cell));
      ++n_computations;
      cache[key] = r;
      return r;
    }

    unsigned long homogenization_computations()
    {
      std::lock_guard<std::mutex> lock(cache_mutex);
      return n_computations;
    }

    void clear_homogenization_cache()
    {
      std::lock_guard<std::mutex> lock(cache_mutex);
      cache.clear();
    }

    template <int dim>
    SymmetricTensor<4, dim> effective_stiffness(const HomogenizationResult &r, const PlaneCondition plane)
    {
      AssertThrow(r.dim == dim, ExcMessage("effective_stiffness: dimension of the unit cell differs"));
      SymmetricTensor<4, dim> T;
      const Eigen::MatrixXd  &C = (dim == 2 && plane == PlaneCondition::plane_stress) ? r.C_plane_stress : r.C;
      auto                    idx = [](const unsigned int i, const unsigned int j) {
        return dim == 3 ? voigt_index(i, j) : (i == j ? i : 2u);
      };
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = k; l < dim; ++l)
              T[i][j][k][l] = C(idx(i, j), idx(k, l));
      return T;
    }

    template <int dim>
    SymmetricTensor<4, dim> homogenized_stiffness(ParameterHandler &prm, const std::string &path,
                                                  const PlaneCondition plane)
    {
      UnitCellDescription d;
      d.parse_parameters(prm, dim, path);
      return effective_stiffness<dim>(*homogenize(d), plane);
    }

    template SymmetricTensor<4, 2> effective_stiffness<2>(const HomogenizationResult &, PlaneCondition);
    template SymmetricTensor<4, 3> effective_stiffness<3>(const HomogenizationResult &, PlaneCondition);
    template SymmetricTensor<4, 2> homogenized_stiffness<2>(ParameterHandler &, const std::string &, PlaneCondition);
    template SymmetricTensor<4, 3> homogenized_stiffness<3>(ParameterHandler &, const std::string &, PlaneCondition);
  } // namespace rve
} // namespace fracas
