#include <fracas/core/json.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fracas
{
  std::string json_escape(const std::string &s)
  {
    std::string r = "\"";
    for (const char c : s)
      switch (c)
        {
          case '"': r += "\\\""; break;
          case '\\': r += "\\\\"; break;
          case '\n': r += "\\n"; break;
          case '\t': r += "\\t"; break;
          default:
            if (static_cast<unsigned char>(c) < 0x20)
              {
                char buf[8];
                std::snprintf(buf, sizeof(buf), "\\u%04x", c);
                r += buf;
              }
            else
              r += c;
        }
    return r + "\"";
  }

  std::string format_double(const double v)
  {
    if (!std::isfinite(v))
      return "null";
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    return buf;
  }

  Json::Value &Json::slot(const std::string &key)
  {
    if (values.count(key) == 0)
      order.push_back(key);
    return values[key];
  }

  Json &Json::set(const std::string &key, const double value)
  {
    slot(key) = Value{format_double(value), nullptr};
    return *this;
  }
  Json &Json::set(const std::string &key, const long value)
  {
    slot(key) = Value{std::to_string(value), nullptr};
    return *this;
  }
  Json &Json::set(const std::string &key, const unsigned long value)
  {
    slot(key) = Value{std::to_string(value), nullptr};
    return *this;
  }
  Json &Json::set(const std::string &key, const bool value)
  {
    slot(key) = Value{value ? "true" : "false", nullptr};
    return *this;
  }
  Json &Json::set(const std::string &key, const std::string &value)
  {
    slot(key) = Value{json_escape(value), nullptr};
    return *this;
  }
  Json &Json::set(const std::string &key, const std::vector<double> &v)
  {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      s += (i ? ", " : "") + format_double(v[i]);
    slot(key) = Value{s + "]", nullptr};
    return *this;
  }
  Json &Json::object(const std::string &key)
  {
    Value &v = slot(key);
    if (!v.child)
      v = Value{"", std::make_shared<Json>()};
    return *v.child;
  }

  std::string Json::dump(const unsigned int indent) const
  {
    const std::string pad(indent + 2, ' ');
    std::ostringstream o;
    o << "{";
    for (std::size_t i = 0; i < order.size(); ++i)
      {
        const Value &v = values.at(order[i]);
        o << (i ? ",\n" : "\n") << pad << json_escape(order[i]) << ": "
          << (v.child ? v.child->dump(indent + 2) : v.literal);
      }
    if (!order.empty())
      o << "\n" << std::string(indent, ' ');
    o << "}";
    return o.str();
  }

  void write_file_atomically(const std::string &path, const std::string &content)
  {
    const std::string tmp = path + ".tmp";
    {
      std::ofstream f(tmp);
      if (!f)
        throw std::runtime_error("cannot write " + tmp);
      f << content;
      f.flush();
      if (!f)
        throw std::runtime_error("write failed: " + tmp);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
} // namespace fracas
