// Internal: an MRPT config source that remembers which keys were asked for,
// so that keys a driver never reads can be reported as unknown.
#pragma once

#include <mrpt/config/CConfigFileMemory.h>

#include <set>
#include <string>

namespace slamnav::live {

class TrackingConfig : public mrpt::config::CConfigFileBase {
 public:
  explicit TrackingConfig(const std::string& ini_text) : inner_(ini_text) {}

  void getAllSections(std::vector<std::string>& sections) const override { inner_.getAllSections(sections); }
  void getAllKeys(const std::string& section, std::vector<std::string>& keys) const override {
    inner_.getAllKeys(section, keys);
  }
  void clear() override { inner_.clear(); }
  /// Lower-case names of the keys read so far.
  const std::set<std::string>& asked() const { return asked_; }
  /// The same names as the driver spelt them.
  const std::set<std::string>& askedAsSpelt() const { return spelt_; }

 protected:
  void writeString(const std::string& section, const std::string& name, const std::string& str) override {
    inner_.write(section, name, str);
  }
  std::string readString(const std::string& section, const std::string& name, const std::string& defaultStr,
                         bool failIfNotFound) const override {
    asked_.insert(lower(name));
    spelt_.insert(name);
    return inner_.read_string(section, name, defaultStr, failIfNotFound);
  }

 public:
  static std::string lower(std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }

 private:
  mrpt::config::CConfigFileMemory inner_;
  mutable std::set<std::string> asked_, spelt_;
};

}  // namespace slamnav::live
