// Strict text -> value conversion for SectionReader, and value -> text for
// SectionWriter. A value must be consumed entirely: "0.5m" is not 0.5.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <sstream>

#include "slamnav/config/Loader.h"

namespace slamnav::config {

bool Bounds::contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Bounds::describe() const {
  auto num = [](double x) {
    if (std::isinf(x)) return std::string(x > 0 ? "inf" : "-inf");
    std::ostringstream o;
    o << x;
    return o.str();
  };
  return std::string("in ") + (lo_open || std::isinf(lo) ? "(" : "[") + num(lo) + ", " + num(hi) +
         (hi_open || std::isinf(hi) ? ")" : "]");
}

bool Choices::contains(const std::string& v) const {
  if (values.empty()) return true;
  for (const auto& c : values)
    if (c == v) return true;
  return false;
}

SectionReader::SectionReader(const IniFile& ini, std::string section)
    : ini_(ini), section_(std::move(section)) {}

void SectionReader::fail(const std::string& key, const std::string& problem) const {
  const int line = ini_.line(section_, key);
  std::string where = ini_.name().empty() ? "<defaults>" : ini_.name();
  if (line > 0) where += ":" + std::to_string(line);
  throw common::ConfigError(where, section_, key, problem);
}

const std::string* SectionReader::raw(const char* key) {
  declared_.emplace_back(key);
  auto v = ini_.value(section_, key);
  if (!v) return nullptr;
  scratch_ = *v;
  return &scratch_;
}

namespace {
bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}
bool parseInteger(const std::string& s, long long& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno != ERANGE;
}
std::string shortest(double v) {
  char buf[64];
  for (int prec = 6; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
}  // namespace

void SectionReader::field(const char* key, double& v, const char* /*doc*/, const Bounds& b) {
  const std::string* s = raw(key);
  if (!s) return;
  double x;
  if (!parseDouble(*s, x) || !std::isfinite(x)) fail(key, "expected a number, got '" + *s + "'");
  if (!b.contains(x)) fail(key, "value " + *s + " out of range: must be " + b.describe());
  v = x;
}

void SectionReader::field(const char* key, float& v, const char* doc, const Bounds& b) {
  double d = v;
  field(key, d, doc, b);
  v = static_cast<float>(d);
}

template <class Int>
void SectionReader::readInteger(const char* key, Int& v, const Bounds& b, double type_lo, double type_hi) {
  const std::string* s = raw(key);
  if (!s) return;
  long long x;
  if (!parseInteger(*s, x)) fail(key, "expected an integer, got '" + *s + "'");
  Bounds eff = b;
  eff.lo = std::max(eff.lo, type_lo);
  eff.hi = std::min(eff.hi, type_hi);
  if (!eff.contains(static_cast<double>(x)))
    fail(key, "value " + *s + " out of range: must be " + eff.describe());
  v = static_cast<Int>(x);
}

void SectionReader::field(const char* key, int& v, const char*, const Bounds& b) {
  readInteger(key, v, b, -2147483648.0, 2147483647.0);
}
void SectionReader::field(const char* key, std::uint32_t& v, const char*, const Bounds& b) {
  readInteger(key, v, b, 0.0, 4294967295.0);
}
void SectionReader::field(const char* key, std::uint64_t& v, const char*, const Bounds& b) {
  readInteger(key, v, b, 0.0, 9.2e18);
}

void SectionReader::field(const char* key, bool& v, const char*) {
  const std::string* s = raw(key);
  if (!s) return;
  if (*s == "true" || *s == "1" || *s == "yes" || *s == "on")
    v = true;
  else if (*s == "false" || *s == "0" || *s == "no" || *s == "off")
    v = false;
  else
    fail(key, "expected true or false, got '" + *s + "'");
}

void SectionReader::field(const char* key, std::string& v, const char*, const Choices& c) {
  const std::string* s = raw(key);
  if (!s) return;
  if (!c.contains(*s)) {
    std::string list;
    for (const auto& x : c.values) list += (list.empty() ? "" : ", ") + x;
    const std::string hint = didYouMean(*s, c.values);
    fail(key, "value '" + *s + "' is not one of {" + list + "}" +
                  (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
  }
  v = *s;
}

void SectionReader::field(const char* key, std::vector<double>& v, const char*, const Bounds& b) {
  const std::string* s = raw(key);
  if (!s) return;
  std::vector<double> out;
  std::string tok;
  std::istringstream in(*s);
  while (in >> tok) {
    if (!tok.empty() && tok.back() == ',') tok.pop_back();
    if (tok.empty()) continue;
    double x;
    if (!parseDouble(tok, x) || !std::isfinite(x))
      fail(key, "expected a list of numbers, got '" + tok + "' in '" + *s + "'");
    if (!b.contains(x)) fail(key, "element " + tok + " out of range: must be " + b.describe());
    out.push_back(x);
  }
  v = out;
}

void SectionReader::finish() const {
  for (const auto& k : ini_.keys(section_)) {
    bool known = false;
    for (const auto& d : declared_) known = known || d == k;
    if (known) continue;
    const std::string hint = didYouMean(k, declared_);
    fail(k, "unknown key" + (hint.empty() ? std::string() : "; did you mean '" + hint + "'?"));
  }
}

void SectionWriter::field(const char* key, const double& v, const char* doc, const Bounds&) {
  out_.set(section_, key, shortest(v), doc);
}
void SectionWriter::field(const char* key, const float& v, const char* doc, const Bounds&) {
  out_.set(section_, key, shortest(v), doc);
}
void SectionWriter::field(const char* key, const int& v, const char* doc, const Bounds&) {
  out_.set(section_, key, std::to_string(v), doc);
}
void SectionWriter::field(const char* key, const std::uint32_t& v, const char* doc, const Bounds&) {
  out_.set(section_, key, std::to_string(v), doc);
}
void SectionWriter::field(const char* key, const std::uint64_t& v, const char* doc, const Bounds&) {
  out_.set(section_, key, std::to_string(v), doc);
}
void SectionWriter::field(const char* key, const bool& v, const char* doc) {
  out_.set(section_, key, v ? "true" : "false", doc);
}
void SectionWriter::field(const char* key, const std::string& v, const char* doc, const Choices& c) {
  std::string d = doc;
  if (!c.values.empty()) {
    d += " {";
    for (size_t i = 0; i < c.values.size(); ++i) d += (i ? "|" : "") + c.values[i];
    d += "}";
  }
  out_.set(section_, key, v, d);
}
void SectionWriter::field(const char* key, const std::vector<double>& v, const char* doc, const Bounds&) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + shortest(v[i]);
  out_.set(section_, key, s, doc);
}

}  // namespace slamnav::config
