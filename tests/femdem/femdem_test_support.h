// Shared pieces of the FEM x DEM scene tests (tests/femdem/*.cc): MPI for deal.II from the Boost.Test
// arguments, a reader of the scenes' CSV outputs into named columns (empty cells -> NaN), and one number
// of a summary.json.
#pragma once

#include <boost/test/unit_test.hpp>

#include <deal.II/base/mpi.h>

#include <fracas/core/json.h>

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

  /** The entries of the tests' DEM cell: 100 grains (0.8-1.0 mm, seed 3), loose relaxation (I_uf 0.05,
      10-500 steps); to be placed inside a `DEM` or `Dem elastic` subsection. */
  inline const std::string small_dem_cell = R"(
        set Number of grains = 100
        set Minimum diameter = 0.8e-3
        set Maximum diameter = 1.0e-3
        set Size distribution = uniform diameter
        set Random seed = 3
        set Unbalanced force tolerance = 0.05
        set Apply steps = 10
        set Minimum relaxation steps = 10
        set Maximum relaxation steps = 500
)";

  /** The Rve-driven subsection of the tests' DEM points: one such cell; to be placed inside
      'subsection Material model'. */
  inline const std::string small_dem_rve = R"(
  subsection Rve-driven
    set Initial RVE = 1
    subsection RVE 1
      set Model name = DEM
      subsection DEM)" + small_dem_cell + R"(      end
    end
  end
)";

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
  /** The number after "key": in the summary's dump; NaN if the key is not there. */
  inline double metric(const fracas::Json &summary, const std::string &key)
  {
    const std::string js = summary.dump(0);
    const auto        at = js.find("\"" + key + "\"");
    if (at == std::string::npos)
      return NAN;
    return std::stod(js.substr(js.find(':', at) + 1));
  }
} // namespace femdem_test
