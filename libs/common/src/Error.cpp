#include "slamnav/common/Error.h"

namespace slamnav::common {
namespace {
std::string configMessage(const std::string& file, const std::string& section,
                          const std::string& key, const std::string& problem) {
  std::string m = file.empty() ? std::string("<config>") : file;
  m += ": [" + section + "]";
  if (!key.empty()) m += " " + key;
  return m + ": " + problem;
}
std::string inputMessage(const std::string& file, std::size_t record, const std::string& problem) {
  std::string m = file;
  if (record != InputError::kNoRecord) m += ": record " + std::to_string(record);
  return m + ": " + problem;
}
}  // namespace

ConfigError::ConfigError(std::string file, std::string section, std::string key,
                         const std::string& problem)
    : Error(configMessage(file, section, key, problem)),
      file_(std::move(file)),
      section_(std::move(section)),
      key_(std::move(key)) {}

InputError::InputError(std::string file, std::size_t record, const std::string& problem)
    : Error(inputMessage(file, record, problem)),
      file_(std::move(file)),
      record_(record),
      problem_(problem) {}

}  // namespace slamnav::common
