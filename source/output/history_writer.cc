#include <fracas/output/history_writer.h>

#include <cstdio>
#include <stdexcept>

namespace fracas
{
  HistoryWriter::HistoryWriter(const std::string &path, const std::vector<std::string> &columns,
                               MPI_Comm comm)
    : n_columns(columns.size())
  {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    root = rank == 0;
    if (!root)
      return;
    file.open(path);
    if (!file)
      throw std::runtime_error("cannot write " + path);
    for (std::size_t i = 0; i < columns.size(); ++i)
      file << (i ? "," : "") << columns[i];
    file << '\n';
  }

  void HistoryWriter::write(const std::vector<double> &values)
  {
    if (!root)
      return;
    if (values.size() != n_columns)
      throw std::logic_error("history row has the wrong number of columns");
    char buf[32];
    for (std::size_t i = 0; i < values.size(); ++i)
      {
        std::snprintf(buf, sizeof(buf), "%.16e", values[i]);
        file << (i ? "," : "") << buf;
      }
    file << '\n';
    file.flush();
  }
} // namespace fracas
