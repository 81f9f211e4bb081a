// Refusing a bad parameter with one structured error for every library: the
// field it concerns, what is wrong and what is allowed, so that the scenario
// loader can point at the file and line that set it. what() reads
// "key: what (allowed: ...)" for callers that only print it.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace vfsim {

class ParameterError : public std::invalid_argument {
 public:
  // `key`: the field of what the library was given, in its own names
  // ("units[1].direction" of a fixture's units, "waypoints[2]" of a PathSpec),
  // or a key its caller handed it (a boundary's); the caller maps it to its
  // input's key (the scenario loader to the file's). A law names its scenario
  // key (tools/scenario/law_registry.h).
  ParameterError(std::string key, std::string what, std::string allowed);
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string key_, problem_, allowed_;
};

// Throws ParameterError(key, "value is not allowed", allowed) unless ok.
void RequireParameter(bool ok, const std::string& key, double value, const std::string& allowed);

// A broken invariant: the caller passed what the library cannot work with.
// User input never reaches a library unchecked (the scenario loader judges
// it, once, by the schema's bounds and its checks across fields), so this
// is a bug in the caller, not bad input: it names the condition and where.
// Thrown rather than aborting, so that a Python session or a sweep reports it.
class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};
[[noreturn]] void InvariantFailed(const char* condition, const char* function, const std::string& detail);
#define VFSIM_DEMAND(condition, detail) \
  do {                                  \
    if (!(condition)) ::vfsim::InvariantFailed(#condition, __func__, detail); \
  } while (false)

inline bool IsPositive(double v) { return std::isfinite(v) && v > 0; }
inline bool IsNonNegative(double v) { return std::isfinite(v) && v >= 0; }

}  // namespace vfsim
