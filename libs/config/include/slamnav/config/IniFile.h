// A parsed INI file (MRPT CConfigFileBase underneath) that remembers where each
// key was written, so that errors can name file, line, [section] and key.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mrpt::config {
class CConfigFileBase;
}

namespace slamnav::config {

class IniFile {
 public:
  /// An empty configuration (every component keeps its defaults).
  IniFile();
  /// Read and parse `path`; throws common::ConfigError when missing, unreadable,
  /// or when a key is repeated within a section.
  static IniFile load(const std::string& path);
  /// Parse `text`; `name` stands for the file in error messages.
  static IniFile fromString(const std::string& text, const std::string& name);

  const std::string& name() const;
  std::vector<std::string> sections() const;                      ///< in file order
  std::vector<std::string> keys(const std::string& section) const;  ///< in file order
  bool hasSection(const std::string& section) const;
  std::optional<std::string> value(const std::string& section, const std::string& key) const;
  /// 1-based line of the key (or of the section header when key is empty); 0 if unknown.
  int line(const std::string& section, const std::string& key = "") const;

  /// The MRPT view of the same file, for MRPT classes that read their own options.
  const mrpt::config::CConfigFileBase& mrpt() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace slamnav::config
