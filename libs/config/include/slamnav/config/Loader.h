// Strict loading of XxxParams structs from INI sections.
//
// A Params struct declares its keys once, in a visitor:
//
//   struct TimeCheckParams {
//     double max_gap_s = 1.0;
//     template <class V> void visit(V& v) {
//       v.field("max_gap_s", max_gap_s, "largest gap between stamps", config::positive());
//     }
//     void validate() const;  // throws config::InvalidParam(key, why)
//   };
//
// Loader::load() reads that section: an unknown key (with a "did you mean"),
// a malformed or out-of-range value, or a failed validate() is a ConfigError
// naming file, line, [section] and key. Loader::finish() rejects sections no
// component read. Every loaded section lands in effective(), defaults included.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "slamnav/common/Error.h"
#include "slamnav/config/EffectiveConfig.h"
#include "slamnav/config/Field.h"
#include "slamnav/config/IniFile.h"

namespace slamnav::config {

/// Visitor that reads fields of one section strictly.
class SectionReader {
 public:
  SectionReader(const IniFile& ini, std::string section);

  void field(const char* key, double& v, const char* doc, const Bounds& b = {});
  void field(const char* key, float& v, const char* doc, const Bounds& b = {});
  void field(const char* key, int& v, const char* doc, const Bounds& b = {});
  void field(const char* key, std::uint32_t& v, const char* doc, const Bounds& b = {});
  void field(const char* key, std::uint64_t& v, const char* doc, const Bounds& b = {});
  void field(const char* key, bool& v, const char* doc);
  void field(const char* key, std::string& v, const char* doc, const Choices& c = {});
  void field(const char* key, std::vector<double>& v, const char* doc, const Bounds& b = {});

  /// Throws ConfigError for any key in the section that no field() asked for.
  void finish() const;

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  const std::string* raw(const char* key);
  template <class Int>
  void readInteger(const char* key, Int& v, const Bounds& b, double type_lo, double type_hi);

  const IniFile& ini_;
  std::string section_;
  std::vector<std::string> declared_;
  std::string scratch_;
};

/// Visitor that records the current value of every field into an EffectiveConfig.
class SectionWriter {
 public:
  SectionWriter(EffectiveConfig& out, std::string section) : out_(out), section_(std::move(section)) {}

  void field(const char* key, const double& v, const char* doc, const Bounds& = {});
  void field(const char* key, const float& v, const char* doc, const Bounds& = {});
  void field(const char* key, const int& v, const char* doc, const Bounds& = {});
  void field(const char* key, const std::uint32_t& v, const char* doc, const Bounds& = {});
  void field(const char* key, const std::uint64_t& v, const char* doc, const Bounds& = {});
  void field(const char* key, const bool& v, const char* doc);
  void field(const char* key, const std::string& v, const char* doc, const Choices& = {});
  void field(const char* key, const std::vector<double>& v, const char* doc, const Bounds& = {});

 private:
  EffectiveConfig& out_;
  std::string section_;
};

class Loader {
 public:
  explicit Loader(IniFile ini = IniFile());

  /// Read `section` into a copy of `params` (whose values are the defaults).
  template <class P>
  P load(const std::string& section, P params = P{}) {
    claim(section);
    SectionReader reader(ini_, section);
    params.visit(reader);
    reader.finish();
    try {
      params.validate();
    } catch (const InvalidParam& e) {
      throw common::ConfigError(location(section, e.key()), section, e.key(), e.what());
    }
    SectionWriter writer(effective_, section);
    P copy = params;
    copy.visit(writer);
    return params;
  }

  /// Mark a section as read by a component that parses it itself (e.g. an MRPT
  /// driver's own options); its keys are copied verbatim into effective().
  void claimRaw(const std::string& section);

  /// Sections of the file whose name starts with `prefix` (e.g. "sensor.").
  std::vector<std::string> sectionsWithPrefix(const std::string& prefix) const;

  /// Throws ConfigError naming the first section of the file that nobody read.
  void finish() const;

  const IniFile& ini() const { return ini_; }
  const EffectiveConfig& effective() const { return effective_; }
  EffectiveConfig& effective() { return effective_; }

 private:
  void claim(const std::string& section);
  std::string location(const std::string& section, const std::string& key) const;

  IniFile ini_;
  EffectiveConfig effective_;
  std::set<std::string> claimed_;
};

/// Closest candidate to `word` by edit distance, or "" when none is close.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace slamnav::config
