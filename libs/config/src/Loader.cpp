#include "slamnav/config/Loader.h"

namespace slamnav::config {

Loader::Loader(IniFile ini) : ini_(std::move(ini)) {}

void Loader::claim(const std::string& section) {
  // Two components reading one section would each reject the other's keys.
  if (!claimed_.insert(section).second)
    throw common::ConfigError(ini_.name(), section, "", "section read twice (internal error)");
}

void Loader::claimRaw(const std::string& section) {
  claim(section);
  for (const auto& k : ini_.keys(section)) effective_.set(section, k, ini_.value(section, k).value_or(""));
}

std::vector<std::string> Loader::sectionsWithPrefix(const std::string& prefix) const {
  std::vector<std::string> out;
  for (const auto& s : ini_.sections())
    if (s.rfind(prefix, 0) == 0) out.push_back(s);
  return out;
}

std::string Loader::location(const std::string& section, const std::string& key) const {
  std::string where = ini_.name().empty() ? "<defaults>" : ini_.name();
  const int line = ini_.line(section, key);
  if (line > 0) where += ":" + std::to_string(line);
  return where;
}

void Loader::finish() const {
  const std::vector<std::string> known(claimed_.begin(), claimed_.end());
  for (const auto& s : ini_.sections()) {
    if (claimed_.count(s)) continue;
    const std::string hint = didYouMean(s, known);
    throw common::ConfigError(location(s, ""), s, "",
                              "unknown section" + (hint.empty() ? std::string() : "; did you mean [" + hint + "]?"));
  }
}

}  // namespace slamnav::config
