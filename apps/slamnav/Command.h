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

/// Replaces this process with `executable` (looked up beside the running one),
/// passing it the command name and `args` unchanged; returns only by throwing a
/// common::Error that names the executable.
[[noreturn]] void forwardCommand(const char* executable, const Args& args);

}  // namespace slamnav::app

#define SLAMNAV_COMMAND(name, summary, usage, fn) \
  static const ::slamnav::app::CommandRegistrar kRegistrar_##fn(name, summary, usage, fn)

/// A command that runs in another executable of the same build (see DriverCommands.h).
#define SLAMNAV_FORWARDED_COMMAND(id, name, summary, usage, executable)        \
  static const ::slamnav::app::CommandRegistrar kRegistrar_##id(              \
      name, summary, usage, [](const ::slamnav::app::Args& a) -> int { ::slamnav::app::forwardCommand(executable, a); })
