// Subcommand registry: each cmd_*.cpp registers one subcommand with
// SLAMNAV_COMMAND(name, summary, function) and main() dispatches by name.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "Args.h"

namespace slamnav::app {

using CommandFn = std::function<int(const Args&)>;

struct Command {
  std::string name, summary, usage;
  CommandFn run;
};

std::vector<Command>& commandRegistry();

struct CommandRegistrar {
  CommandRegistrar(const char* name, const char* summary, const char* usage, CommandFn fn);
};

}  // namespace slamnav::app

#define SLAMNAV_COMMAND(name, summary, usage, fn) \
  static const ::slamnav::app::CommandRegistrar kRegistrar_##fn(name, summary, usage, fn)
