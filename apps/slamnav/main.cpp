// slamnav: one CLI, one subcommand per file (cmd_*.cpp). main() only dispatches
// and turns every error into one clear line and a non-zero exit.
#include <exception>
#include <iostream>

#include "Command.h"
#include "slamnav/common/Error.h"

namespace {
void printHelp() {
  std::cout << "slamnav — SLAM and navigation for wheeled robots and cars\n\nUsage: slamnav <command> [args]\n\n";
  for (const auto& c : slamnav::app::commandRegistry())
    std::cout << "  " << c.name << std::string(c.name.size() < 10 ? 10 - c.name.size() : 1, ' ')
              << c.summary << "\n";
  std::cout << "\nslamnav <command> --help shows a command's usage.\n";
}
}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    printHelp();
    return all.empty() ? 2 : 0;
  }
  for (const auto& c : slamnav::app::commandRegistry()) {
    if (c.name != all[0]) continue;
    const std::vector<std::string> rest(all.begin() + 1, all.end());
    for (const auto& a : rest)
      if (a == "--help" || a == "-h") {
        std::cout << "Usage: slamnav " << c.usage << "\n";
        return 0;
      }
    try {
      return c.run(slamnav::app::Args(c.name, rest));
    } catch (const slamnav::common::UsageError& e) {
      std::cerr << "slamnav: " << e.what() << "\nUsage: slamnav " << c.usage << "\n";
      return 2;
    } catch (const slamnav::common::Error& e) {
      std::cerr << "slamnav " << c.name << ": error: " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "slamnav " << c.name << ": internal error: " << e.what() << "\n";
      return 3;
    }
  }
  std::cerr << "slamnav: unknown command '" << all[0] << "' (slamnav --help lists them)\n";
  return 2;
}
