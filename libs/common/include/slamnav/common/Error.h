// Typed errors for bad user input, thrown at the I/O and config boundaries.
// Broken internal contracts are assertions; expected algorithmic failures are
// returned values. main() catches Error, prints one line and exits non-zero.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace slamnav::common {

/// Base of every user-facing error: what() is one self-contained line.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A configuration problem: file, [section] key and what is wrong.
class ConfigError : public Error {
 public:
  ConfigError(std::string file, std::string section, std::string key, const std::string& problem);
  const std::string& file() const { return file_; }
  const std::string& section() const { return section_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_, section_, key_;
};

/// An input data problem: file, record index (0-based, or kNoRecord) and what is wrong.
class InputError : public Error {
 public:
  static constexpr std::size_t kNoRecord = static_cast<std::size_t>(-1);
  InputError(std::string file, std::size_t record, const std::string& problem);
  const std::string& file() const { return file_; }
  std::size_t record() const { return record_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::size_t record_;
  std::string problem_;
};

/// The input ended in the middle of a record (truncated or corrupt file).
/// Every record before `record()` was delivered and stays usable.
class TruncatedInputError : public InputError {
 public:
  using InputError::InputError;
};

/// A command-line usage problem.
class UsageError : public Error {
 public:
  using Error::Error;
};

}  // namespace slamnav::common
