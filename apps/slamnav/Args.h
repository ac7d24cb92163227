// Minimal strict command-line parsing: positionals, "--key value" options and
// "--flag" switches. Unknown options are usage errors.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace slamnav::app {

class Args {
 public:
  /// `options` take a value, `flags` do not; anything else starting with "--" is an error.
  Args(std::string command, const std::vector<std::string>& argv, const std::set<std::string>& options,
       const std::set<std::string>& flags);
  Args(std::string command, std::vector<std::string> argv) : command_(std::move(command)), argv_(std::move(argv)) {}

  /// Re-parse the raw arguments against the option set of the command.
  Args parse(const std::set<std::string>& options, const std::set<std::string>& flags) const;

  const std::string& command() const { return command_; }
  /// The arguments after the command name, as given.
  const std::vector<std::string>& raw() const { return argv_; }
  const std::vector<std::string>& positional() const { return positional_; }
  /// The positional at `i`, or a UsageError naming `what`.
  const std::string& positional(std::size_t i, const std::string& what) const;
  std::optional<std::string> option(const std::string& name) const;
  /// Every value of a repeatable option, in command-line order (option() gives the last).
  std::vector<std::string> options(const std::string& name) const;
  /// The option's value, or a UsageError when it is missing.
  std::string required(const std::string& name) const;
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  /// Parse an option as a number; UsageError when malformed.
  std::optional<double> number(const std::string& name) const;

 private:
  std::string command_;
  std::vector<std::string> argv_;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> options_;
  std::map<std::string, std::vector<std::string>> repeated_;
  std::set<std::string> flags_;
};

}  // namespace slamnav::app
