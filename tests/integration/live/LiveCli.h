// Running `slamnav` from the live integration tests: the command's exit code
// and output, file contents, and a fresh output folder under the test's TMPDIR.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace slamnav::test {

struct CliRun {
  int exit_code;
  std::string output;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `SLAMNAV_EXE args`, stdout and stderr captured in TMPDIR/log_name.
inline CliRun runSlamnav(const std::string& args, const std::string& log_name) {
  const std::string log = (std::filesystem::temp_directory_path() / log_name).string();
  const int rc = std::system((std::string(SLAMNAV_EXE) + " " + args + " > " + log + " 2>&1").c_str());
  return {WEXITSTATUS(rc), slurp(log)};
}

/// TMPDIR/name, removed if it exists (the command creates it).
inline std::string freshDir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  return d.string();
}

}  // namespace slamnav::test
