#pragma once
// history.csv: one header line, one row per recorded step, written by rank 0 and flushed per
// row so that a crash keeps every recorded step.
#include <mpi.h>

#include <fstream>
#include <string>
#include <vector>

namespace fracas
{
  class HistoryWriter
  {
  public:
    HistoryWriter(const std::string &path, const std::vector<std::string> &columns, MPI_Comm comm);
    /** Values in the order of the columns (collective data, written by rank 0). */
    void write(const std::vector<double> &values);

  private:
    std::ofstream file;
    std::size_t   n_columns;
    bool          root;
  };
} // namespace fracas
