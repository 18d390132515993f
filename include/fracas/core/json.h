#pragma once
// A small ordered JSON object for summary.json: numbers, strings, booleans, arrays of numbers,
// nested objects. Written atomically by write_file_atomically().
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fracas
{
  class Json
  {
  public:
    Json &set(const std::string &key, double value);
    Json &set(const std::string &key, long value);
    Json &set(const std::string &key, unsigned long value);
    Json &set(const std::string &key, int value) { return set(key, static_cast<long>(value)); }
    Json &set(const std::string &key, unsigned int value) { return set(key, static_cast<unsigned long>(value)); }
    Json &set(const std::string &key, bool value);
    Json &set(const std::string &key, const std::string &value);
    Json &set(const std::string &key, const char *value) { return set(key, std::string(value)); }
    Json &set(const std::string &key, const std::vector<double> &values);
    /** Nested object (created if absent). */
    Json &object(const std::string &key);

    std::string dump(unsigned int indent = 0) const;
    bool        empty() const { return order.empty(); }

  private:
    struct Value
    {
      std::string           literal; // already JSON-encoded scalar or array
      std::shared_ptr<Json> child;
    };
    std::vector<std::string>     order;
    std::map<std::string, Value> values;
    Value                       &slot(const std::string &key);
  };

  std::string json_escape(const std::string &s);
  /** Format a double so that it round-trips (17 significant digits), NaN/inf as null. */
  std::string format_double(double v);

  /** Write to PATH.tmp then rename: a crash never leaves a half-written file. */
  void write_file_atomically(const std::string &path, const std::string &content);
} // namespace fracas
