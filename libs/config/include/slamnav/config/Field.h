// Declarations used by every XxxParams::visit(): value bounds and choices, and
// the error a validate() throws to name its bad field.
#pragma once

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamnav::config {

/// Numeric bounds of a field; an out-of-range value is a configuration error.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< lo itself excluded
  bool hi_open = false;  ///< hi itself excluded

  bool contains(double v) const;
  std::string describe() const;  ///< e.g. "in (0, inf)"
};
inline Bounds anyValue() { return {}; }
inline Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Bounds nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Bounds atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Bounds between(double lo, double hi) { return {lo, hi, false, false}; }

/// The allowed spellings of a string field.
struct Choices {
  std::vector<std::string> values;
  bool contains(const std::string& v) const;
};

/// Thrown by XxxParams::validate() for a value that breaks a cross-field rule;
/// the loader turns it into a ConfigError naming file and [section] key.
class InvalidParam : public std::runtime_error {
 public:
  InvalidParam(std::string key, const std::string& problem)
      : std::runtime_error(problem), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace slamnav::config
