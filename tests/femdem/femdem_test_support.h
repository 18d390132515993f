// Shared pieces of the FEM x DEM scene tests (tests/femdem/*.cc): MPI for deal.II from the Boost.Test
// arguments, and a reader of the scenes' CSV outputs into named columns (empty cells -> NaN).
#pragma once

#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace femdem_test
{
  struct MpiFixture
  {
    MpiFixture()
    {
      static dealii::Utilities::MPI::MPI_InitFinalize mpi(boost::unit_test::framework::master_test_suite().argc,
                                                          boost::unit_test::framework::master_test_suite().argv, 1);
    }
  };

  using Columns = std::map<std::string, std::vector<double>>;

  inline Columns read_csv(const std::string &file)
  {
    std::ifstream            in(file);
    std::string              line, h;
    std::getline(in, line);
    std::vector<std::string> names;
    std::istringstream       hs(line);
    while (std::getline(hs, h, ','))
      names.push_back(h);
    Columns cols;
    while (std::getline(in, line))
      {
        std::istringstream ls(line);
        std::string        v;
        for (const auto &n : names)
          {
            std::getline(ls, v, ',');
            cols[n].push_back(v.empty() ? NAN : std::stod(v));
          }
      }
    return cols;
  }
} // namespace femdem_test
