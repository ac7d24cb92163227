#include "slamnav/config/EffectiveConfig.h"

#include <sstream>

#include "slamnav/common/AtomicFile.h"

namespace slamnav::config {

void EffectiveConfig::set(const std::string& section, const std::string& key,
                          const std::string& value, const std::string& doc) {
  Section* sec = nullptr;
  for (auto& s : sections_)
    if (s.name == section) sec = &s;
  if (!sec) {
    sections_.push_back({section, {}});
    sec = &sections_.back();
  }
  for (auto& e : sec->entries)
    if (e.key == key) {
      e.value = value;
      e.doc = doc;
      return;
    }
  sec->entries.push_back({key, value, doc});
}

std::optional<std::string> EffectiveConfig::value(const std::string& section,
                                                  const std::string& key) const {
  for (const auto& s : sections_)
    if (s.name == section)
      for (const auto& e : s.entries)
        if (e.key == key) return e.value;
  return std::nullopt;
}

std::string EffectiveConfig::toIni() const {
  std::ostringstream o;
  o << "; Effective configuration of this run: every key, defaults included.\n";
  for (const auto& s : sections_) {
    o << "\n[" << s.name << "]\n";
    for (const auto& e : s.entries) {
      if (!e.doc.empty()) o << "; " << e.doc << "\n";
      o << e.key << " = " << e.value << "\n";
    }
  }
  return o.str();
}

void EffectiveConfig::save(const std::string& path) const {
  common::writeFileAtomically(path, toIni());
}

}  // namespace slamnav::config
