#pragma once
// Input errors (exit status 2) and numerical failures (exit status 3).
//
// Every check of a .prm value throws InputError naming the full parameter path, so the
// top-level driver can print "fracas: input error in FILE: <parameter>: <what>" and exit 2
// before any output is written.
#include <stdexcept>
#include <string>

namespace fracas
{
  /** A bad .prm value, missing file or inconsistent combination. Exit status 2. */
  class InputError : public std::runtime_error
  {
  public:
    InputError(const std::string &parameter, const std::string &what)
      : std::runtime_error(parameter + ": " + what)
      , parameter_(parameter)
    {}
    const std::string &parameter() const { return parameter_; }

  private:
    std::string parameter_;
  };

  /** NaN, blow-up, Newton divergence, inverted element. Exit status 3. */
  class NumericalFailure : public std::runtime_error
  {
  public:
    NumericalFailure(const std::string &what, const unsigned long step, const double time)
      : std::runtime_error(what)
      , step_(step)
      , time_(time)
    {}
    unsigned long step() const { return step_; }
    double        time() const { return time_; }

  private:
    unsigned long step_;
    double        time_;
  };

  /** Throw InputError(parameter, what) unless cond holds. */
  inline void require(const bool cond, const std::string &parameter, const std::string &what)
  {
    if (!cond)
      throw InputError(parameter, what);
  }
} // namespace fracas
