// CHOLMOD behind the quasi-static integrator's direct solver (see the header).
#include <fracas/integrator/cholmod_direct.h>

#include <Epetra_CrsMatrix.h>
#include <Epetra_Import.h>
#include <Epetra_Map.h>
#include <Epetra_Vector.h>
#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fracas
{
  struct CholmodDirect::Impl
  {
    cholmod_common                    common;
    cholmod_factor                   *L = nullptr;
    std::unique_ptr<Epetra_Map>       root_map;
    std::unique_ptr<Epetra_Import>    importer;
    std::unique_ptr<Epetra_CrsMatrix> root;
    std::unique_ptr<Epetra_Vector>    root_b, root_x;
    // rank 0: the gathered matrix in compressed columns (K symmetric: its rows are its columns).
    std::vector<SuiteSparse_long>     col_ptr, row_idx;
    std::vector<double>               values;
    bool                              is_root = false, factorized = false;

    Impl() { cholmod_l_start(&common); }
    ~Impl()
    {
      if (L)
        cholmod_l_free_factor(&L, &common);
      cholmod_l_finish(&common);
    }
  };

  CholmodDirect::CholmodDirect()
    : impl(std::make_unique<Impl>())
  {}

  CholmodDirect::~CholmodDirect() = default;

  void CholmodDirect::factorize(const dealii::TrilinosWrappers::SparseMatrix &K)
  {
    const Epetra_CrsMatrix &A    = K.trilinos_matrix();
    const Epetra_Comm      &comm = A.Comm();
    Impl                   &m    = *impl;
    if (!m.importer)
      {
        const int n_global = A.RowMap().NumGlobalElements();
        m.is_root          = comm.MyPID() == 0;
        m.root_map         = std::make_unique<Epetra_Map>(n_global, m.is_root ? n_global : 0, 0, comm);
        m.importer         = std::make_unique<Epetra_Import>(*m.root_map, A.RowMap());
        m.root_b           = std::make_unique<Epetra_Vector>(*m.root_map);
        m.root_x           = std::make_unique<Epetra_Vector>(*m.root_map);
      }
    m.root = std::make_unique<Epetra_CrsMatrix>(Copy, *m.root_map, 0);
    if (m.root->Import(A, *m.importer, Insert) != 0 || m.root->FillComplete() != 0)
      throw std::runtime_error("cholmod: gathering the tangent on rank 0 failed");

    int         ok = 1;
    std::string why;
    if (m.is_root)
      {
        const int   n       = m.root->NumMyRows();
        const auto &colmap  = m.root->ColMap();
        // the pattern of the last analysis: a new one is analysed again
        const std::vector<SuiteSparse_long> old_ptr = m.col_ptr, old_idx = m.row_idx;
        m.col_ptr.assign(n + 1, 0);
        m.row_idx.resize(m.root->NumMyNonzeros());
        m.values.resize(m.root->NumMyNonzeros());
        double largest = 0.;
        for (int i = 0; i < n; ++i)
          {
            int     len;
            double *v;
            int    *idx;
            m.root->ExtractMyRowView(i, len, v, idx);
            SuiteSparse_long p = m.col_ptr[i];
            // each column's rows sorted (CHOLMOD's packed, sorted form; the symmetry check below)
            std::vector<std::pair<SuiteSparse_long, double>> entries(len);
            for (int k = 0; k < len; ++k)
              entries[k] = {colmap.GID(idx[k]), v[k]};
            std::sort(entries.begin(), entries.end());
            for (const auto &e : entries)
              {
                m.row_idx[p] = e.first;
                m.values[p]  = e.second;
                largest      = std::max(largest, std::abs(e.second));
                ++p;
              }
            m.col_ptr[i + 1] = p;
          }
        const bool new_pat = old_ptr != m.col_ptr || old_idx != m.row_idx;
        // Symmetry: every (i, j) against (j, i). CHOLMOD reads one triangle only, so an asymmetric
        // tangent would be solved as another matrix without a word.
        double asym = 0.;
        for (int j = 0; j < n && asym <= 1e-10 * largest; ++j)
          for (SuiteSparse_long p = m.col_ptr[j]; p < m.col_ptr[j + 1]; ++p)
            {
              const SuiteSparse_long i = m.row_idx[p];
              if (i <= j)
                continue;
              const auto b = m.row_idx.begin() + m.col_ptr[i], e = m.row_idx.begin() + m.col_ptr[i + 1];
              const auto q = std::lower_bound(b, e, SuiteSparse_long(j));
              const double other = (q != e && *q == j) ? m.values[q - m.row_idx.begin()] : 0.;
              asym = std::max(asym, std::abs(m.values[p] - other));
            }
        if (asym > 1e-10 * largest)
          {
            ok  = 0;
            why = "the tangent is not symmetric (|K_ij - K_ji| up to " + std::to_string(asym / largest) +
                  " of its largest entry); use Direct solver package = klu";
          }
        else
          {
            cholmod_sparse S;
            S.nrow = S.ncol = n;
            S.nzmax         = m.values.size();
            S.p             = m.col_ptr.data();
            S.i             = m.row_idx.data();
            S.nz            = nullptr;
            S.x             = m.values.data();
            S.z             = nullptr;
            S.stype         = 1; // the upper triangle (i <= j) of a symmetric matrix
            S.itype         = CHOLMOD_LONG;
            S.xtype         = CHOLMOD_REAL;
            S.dtype         = CHOLMOD_DOUBLE;
            S.sorted        = 1;
            S.packed        = 1;
            if (new_pat || !m.L)
              {
                if (m.L)
                  cholmod_l_free_factor(&m.L, &m.common);
                m.L = cholmod_l_analyze(&S, &m.common);
              }
            if (!m.L || !cholmod_l_factorize(&S, m.L, &m.common) || m.common.status != CHOLMOD_OK)
              {
                ok  = 0;
                why = m.common.status == CHOLMOD_NOT_POSDEF ?
                        "the tangent is not positive definite (column " + std::to_string(m.L ? m.L->minor : -1) +
                          "); use Direct solver package = klu" :
                        "the factorization failed (CHOLMOD status " + std::to_string(m.common.status) + ")";
              }
            else
              factor_nnz = m.common.lnz;
          }
      }
    int fatal = !ok && (why.find("not symmetric") != std::string::npos ||
                        why.find("not positive definite") != std::string::npos);
    int all_fatal = fatal;
    comm.MaxAll(&fatal, &all_fatal, 1);
    int all_ok = ok;
    comm.MinAll(&ok, &all_ok, 1);
    double nnz = factor_nnz;
    comm.Broadcast(&nnz, 1, 0);
    factor_nnz = nnz;
    m.factorized = all_ok;
    if (!all_ok && all_fatal)
      throw Unsuitable("cholmod: " + (m.is_root ? why : std::string("the tangent is unsuitable (rank 0)")));
    if (!all_ok)
      throw std::runtime_error("cholmod: " + (m.is_root ? why : std::string("failed on rank 0")));
  }

  void CholmodDirect::solve(dealii::TrilinosWrappers::MPI::Vector &x, const dealii::TrilinosWrappers::MPI::Vector &b)
  {
    Impl &m = *impl;
    if (!m.factorized) // on every rank alike (only rank 0 holds the factor)
      throw std::runtime_error("cholmod: solve without a factorization");
    m.root_b->Import(b.trilinos_vector(), *m.importer, Insert);
    if (m.is_root)
      {
        cholmod_dense B;
        B.nrow = B.d = m.root_b->MyLength();
        B.ncol       = 1;
        B.nzmax      = B.nrow;
        B.x          = m.root_b->Values();
        B.z          = nullptr;
        B.xtype      = CHOLMOD_REAL;
        B.dtype      = CHOLMOD_DOUBLE;
        cholmod_dense *X = cholmod_l_solve(CHOLMOD_A, m.L, &B, &m.common);
        if (X)
          {
            std::copy_n(static_cast<double *>(X->x), B.nrow, m.root_x->Values());
            cholmod_l_free_dense(&X, &m.common);
          }
        else // out of memory: NaN, which every caller stops on, rather than a rank-0-only throw
          m.root_x->PutScalar(std::numeric_limits<double>::quiet_NaN());
      }
    x.trilinos_vector().Export(*m.root_x, *m.importer, Insert);
  }
} // namespace fracas
