#include "Command.h"

namespace slamnav::app {

std::vector<Command>& commandRegistry() {
  static std::vector<Command> registry;
  return registry;
}

CommandRegistrar::CommandRegistrar(const char* name, const char* summary, const char* usage,
                                   CommandFn fn) {
  commandRegistry().push_back({name, summary, usage, std::move(fn)});
}

}  // namespace slamnav::app
