// The configuration a run actually used: every key of every section it read,
// defaults included, written next to the run's outputs as effective.ini.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace slamnav::config {

class EffectiveConfig {
 public:
  struct Entry {
    std::string key, value, doc;
  };
  struct Section {
    std::string name;
    std::vector<Entry> entries;
  };

  /// Add (or replace) one key of a section; sections keep first-seen order.
  void set(const std::string& section, const std::string& key, const std::string& value,
           const std::string& doc = "");
  std::optional<std::string> value(const std::string& section, const std::string& key) const;
  const std::vector<Section>& sections() const { return sections_; }

  /// INI text with each key's documentation as a comment above it.
  std::string toIni() const;
  /// Write toIni() to `path` atomically.
  void save(const std::string& path) const;

 private:
  std::vector<Section> sections_;
};

}  // namespace slamnav::config
