// Run a command as a child process in a given folder, with its output to a log
// file, and measure its wall time, CPU time and peak RSS (wait4's rusage).
#pragma once

#include <string>
#include <vector>

struct ChildResult {
  int exit_code = -1;
  double seconds = 0;      ///< wall
  double cpu_seconds = 0;  ///< user + system
  double peak_rss_mib = 0;
};

ChildResult runChild(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log_path);
