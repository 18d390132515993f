// The extended digital database (EDD) on disk: manifest.csv + one lab-test CSV per test.
#include <fracas/dafalias_manzari/calibration.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace fracas
{
  namespace dafalias_manzari
  {
    namespace
    {
      std::vector<std::string> split(const std::string &line)
      {
        std::vector<std::string> out;
        std::string              cell;
        std::istringstream       in(line);
        while (std::getline(in, cell, ','))
          out.push_back(cell);
        return out;
      }

      const char *manifest_header = "name,file,source,set,test,e0,p0,b,max_strain,n_steps,weight";

      LabResult read_curve(const std::string &path)
      {
        std::ifstream f(path);
        if (!f)
          throw std::runtime_error("EDD: cannot read " + path);
        std::string header;
        std::getline(f, header);
        const auto                 cols = split(header);
        std::map<std::string, int> at;
        for (unsigned int i = 0; i < cols.size(); ++i)
          at[cols[i]] = i;
        for (const char *need : {"eps_a", "eps_v", "gamma", "p", "q", "e"})
          if (!at.count(need))
            throw std::runtime_error("EDD: " + path + " has no column '" + need + "'");
        LabResult r;
        for (std::string line; std::getline(f, line);)
          {
            if (line.empty())
              continue;
            const auto v = split(line);
            auto       get = [&](const char *c) { return at.count(c) && at[c] < int(v.size()) ? std::stod(v[at[c]]) : 0.; };
            Record     rec;
            rec.eps_a = get("eps_a");
            rec.eps_v = get("eps_v");
            rec.gamma = get("gamma");
            rec.p     = get("p");
            rec.q     = get("q");
            rec.eta   = get("eta");
            rec.e     = get("e");
            rec.psi   = get("psi");
            rec.du    = get("du");
            rec.tau   = get("tau");
            rec.sigma_v = get("sigma_v");
            r.records.push_back(rec);
          }
        if (r.records.empty())
          throw std::runtime_error("EDD: " + path + " holds no data");
        return r;
      }
    } // namespace

    std::vector<DatabaseEntry> read_database(const std::string &dir)
    {
      std::ifstream f(dir + "/manifest.csv");
      if (!f)
        throw std::runtime_error("EDD: cannot read " + dir + "/manifest.csv");
      std::string header;
      std::getline(f, header);
      if (header != manifest_header)
        throw std::runtime_error(std::string("EDD: manifest header must be ") + manifest_header);
      std::vector<DatabaseEntry> db;
      for (std::string line; std::getline(f, line);)
        {
          if (line.empty() || line[0] == '#')
            continue;
          const auto v = split(line);
          if (v.size() != 11)
            throw std::runtime_error("EDD: manifest line needs 11 fields: " + line);
          DatabaseEntry e;
          e.name            = v[0];
          e.file            = v[1];
          e.source          = v[2];
          e.set             = v[3];
          e.test.type       = test_type_from_string(v[4]);
          e.test.e0         = std::stod(v[5]);
          e.test.p0         = std::stod(v[6]);
          e.test.b          = std::stod(v[7]);
          e.test.max_strain = std::stod(v[8]);
          e.test.n_steps    = std::stoul(v[9]);
          e.weight          = std::stod(v[10]);
          if (e.source != "experiment" && e.source != "dem" && e.source != "synthetic")
            throw std::runtime_error("EDD: source must be experiment|dem|synthetic: " + line);
          if (e.set != "training" && e.set != "verification")
            throw std::runtime_error("EDD: set must be training|verification: " + line);
          e.data = read_curve(dir + "/" + e.file);
          db.push_back(e);
        }
      return db;
    }

    void write_database(const std::string &dir, const std::vector<DatabaseEntry> &entries)
    {
      std::filesystem::create_directories(dir);
      std::ofstream m(dir + "/manifest.csv");
      m.precision(10);
      m << manifest_header << "\n";
      for (const auto &e : entries)
        {
          m << e.name << ',' << e.file << ',' << e.source << ',' << e.set << ',' << to_string(e.test.type) << ','
            << e.test.e0 << ',' << e.test.p0 << ',' << e.test.b << ',' << e.test.max_strain << ',' << e.test.n_steps << ','
            << e.weight << "\n";
          write_csv(dir + "/" + e.file, e.data);
        }
    }
  } // namespace dafalias_manzari
} // namespace fracas
