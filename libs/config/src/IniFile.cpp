#include "slamnav/config/IniFile.h"

#include <mrpt/config/CConfigFileMemory.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "slamnav/common/Error.h"

namespace slamnav::config {
namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}
}  // namespace

struct IniFile::Impl {
  std::string name;
  mrpt::config::CConfigFileMemory mrpt_cfg;
  std::vector<std::string> section_order;
  std::map<std::string, std::vector<std::string>> key_order;
  std::map<std::string, int> lines;  // "section\nkey" -> line

  static std::string lineKey(const std::string& s, const std::string& k) { return s + '\n' + k; }
};

IniFile::IniFile() : impl_(std::make_shared<Impl>()) {}

const std::string& IniFile::name() const { return impl_->name; }

// Our own light pass over the text: it records line numbers and refuses repeated
// keys (MRPT silently keeps one of them); MRPT then parses the values.
IniFile IniFile::fromString(const std::string& text, const std::string& name) {
  auto impl = std::make_shared<Impl>();
  impl->name = name;
  std::istringstream in(text);
  std::string raw_line, section;
  int n = 0;
  while (std::getline(in, raw_line)) {
    ++n;
    const std::string l = trim(raw_line);
    if (l.empty() || l[0] == ';' || l[0] == '#' || l[0] == '@' || l.rfind("//", 0) == 0) continue;
    if (l[0] == '[') {
      const auto close = l.find(']');
      if (close == std::string::npos)
        throw common::ConfigError(name + ":" + std::to_string(n), l, "", "section header without ']'");
      section = trim(l.substr(1, close - 1));
      if (impl->lines.count(Impl::lineKey(section, "")))
        throw common::ConfigError(name + ":" + std::to_string(n), section, "",
                                  "section repeated (first at line " +
                                      std::to_string(impl->lines[Impl::lineKey(section, "")]) + ")");
      impl->section_order.push_back(section);
      impl->key_order[section];
      impl->lines[Impl::lineKey(section, "")] = n;
      continue;
    }
    const auto eq = l.find('=');
    if (eq == std::string::npos)
      throw common::ConfigError(name + ":" + std::to_string(n), section, trim(l),
                                "expected 'key = value'");
    const std::string key = trim(l.substr(0, eq));
    if (section.empty())
      throw common::ConfigError(name + ":" + std::to_string(n), "", key,
                                "key outside of any [section]");
    const std::string lk = Impl::lineKey(section, key);
    if (impl->lines.count(lk))
      throw common::ConfigError(name + ":" + std::to_string(n), section, key,
                                "key repeated (first at line " + std::to_string(impl->lines[lk]) + ")");
    impl->lines[lk] = n;
    impl->key_order[section].push_back(key);
  }
  impl->mrpt_cfg.setContent(text);
  IniFile f;
  f.impl_ = impl;
  return f;
}

IniFile IniFile::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw common::ConfigError(path, "", "", "cannot open configuration file");
  std::stringstream ss;
  ss << in.rdbuf();
  return fromString(ss.str(), path);
}

std::vector<std::string> IniFile::sections() const { return impl_->section_order; }

std::vector<std::string> IniFile::keys(const std::string& section) const {
  const auto it = impl_->key_order.find(section);
  return it == impl_->key_order.end() ? std::vector<std::string>{} : it->second;
}

bool IniFile::hasSection(const std::string& section) const {
  return impl_->key_order.count(section) > 0;
}

std::optional<std::string> IniFile::value(const std::string& section, const std::string& key) const {
  if (!impl_->lines.count(Impl::lineKey(section, key))) return std::nullopt;
  return trim(impl_->mrpt_cfg.read_string(section, key, ""));
}

int IniFile::line(const std::string& section, const std::string& key) const {
  const auto it = impl_->lines.find(Impl::lineKey(section, key));
  return it == impl_->lines.end() ? 0 : it->second;
}

const mrpt::config::CConfigFileBase& IniFile::mrpt() const { return impl_->mrpt_cfg; }

}  // namespace slamnav::config
