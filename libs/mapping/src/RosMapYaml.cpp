#include "RosMapYaml.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "slamnav/common/Error.h"

namespace slamnav::mapping::detail {

using common::InputError;

namespace {
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  const auto b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
    return s.substr(1, s.size() - 2);
  return s;
}

double number(const std::string& v, const std::string& where) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(x))
    throw std::invalid_argument(where + ": expected a number, got '" + v + "'");
  return x;
}

std::array<double, 3> triple(std::string v, const std::string& where) {
  if (v.size() < 2 || v.front() != '[' || v.back() != ']')
    throw std::invalid_argument(where + ": expected [x, y, yaw], got '" + v + "'");
  std::istringstream ss(v.substr(1, v.size() - 2));
  std::array<double, 3> out{};
  std::string item;
  int n = 0;
  while (std::getline(ss, item, ',')) {
    if (n == 3) throw std::invalid_argument(where + ": expected 3 numbers");
    out[n++] = number(trim(item), where);
  }
  if (n != 3) throw std::invalid_argument(where + ": expected 3 numbers, got " + std::to_string(n));
  return out;
}

void assign(RosMapYaml& y, const std::string& key, const std::string& v, const std::string& where) {
  if (key == "image") y.image = unquote(v);
  else if (key == "resolution") y.resolution = number(v, where);
  else if (key == "origin") y.origin = triple(v, where);
  else if (key == "negate") y.negate = int(number(v, where));
  else if (key == "occupied_thresh") y.occupied_thresh = number(v, where);
  else if (key == "free_thresh") y.free_thresh = number(v, where);
  else if (key == "mode") y.mode = unquote(v);
  else throw std::invalid_argument(where + ": unknown key");
}

void check(const RosMapYaml& y, const std::set<std::string>& seen, const std::string& name) {
  auto fail = [&](const std::string& key, const std::string& why) {
    throw InputError(name, InputError::kNoRecord, "key '" + key + "': " + why);
  };
  for (const char* k : {"image", "resolution", "origin"})
    if (!seen.count(k)) fail(k, "missing");
  if (!(y.resolution > 0)) fail("resolution", "must be positive");
  if (y.negate != 0 && y.negate != 1) fail("negate", "must be 0 or 1");
  if (!(y.free_thresh >= 0 && y.free_thresh < y.occupied_thresh && y.occupied_thresh <= 1))
    fail("occupied_thresh", "need 0 <= free_thresh < occupied_thresh <= 1");
  if (y.mode != "trinary" && y.mode != "scale") fail("mode", "'" + y.mode + "' unsupported (trinary or scale)");
  if (std::abs(y.origin[2]) > 1e-9) fail("origin", "a rotated map (yaw != 0) cannot be an MRPT grid");
}
}  // namespace

RosMapYaml parseRosMapYaml(const std::string& text, const std::string& name) {
  RosMapYaml y;
  std::set<std::string> seen;
  std::istringstream in(text);
  std::string raw;
  for (std::size_t line = 1; std::getline(in, raw); ++line) {
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.resize(hash);
    const std::string l = trim(raw);
    if (l.empty()) continue;
    const auto colon = l.find(':');
    const std::string key = trim(l.substr(0, colon));
    const std::string where = "line " + std::to_string(line) + ": key '" + key + "'";
    if (colon == std::string::npos) throw InputError(name, InputError::kNoRecord, where + ": expected 'key: value'");
    try {
      assign(y, key, trim(l.substr(colon + 1)), where);
    } catch (const std::invalid_argument& e) {
      throw InputError(name, InputError::kNoRecord, e.what());
    }
    seen.insert(key);
  }
  check(y, seen, name);
  return y;
}

std::string formatRosMapYaml(const RosMapYaml& y) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "image: %s\nmode: %s\nresolution: %.7g\norigin: [%.7g, %.7g, %.7g]\nnegate: %d\n"
                "occupied_thresh: %.3f\nfree_thresh: %.3f\n",
                y.image.c_str(), y.mode.c_str(), y.resolution, y.origin[0], y.origin[1], y.origin[2], y.negate,
                y.occupied_thresh, y.free_thresh);
  return buf;
}

}  // namespace slamnav::mapping::detail
