#include "Command.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "slamnav/common/Error.h"

namespace slamnav::app {

std::vector<Command>& commandRegistry() {
  static std::vector<Command> registry;
  return registry;
}

CommandRegistrar::CommandRegistrar(const char* name, const char* summary, const char* usage,
                                   CommandFn fn) {
  commandRegistry().push_back({name, summary, usage, std::move(fn)});
}

void forwardCommand(const char* executable, const Args& args) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw common::Error("cannot find the running executable (/proc/self/exe): " + ec.message());
  const std::string target = (self.parent_path() / executable).string();
  std::vector<std::string> tokens{target, args.command()};
  tokens.insert(tokens.end(), args.raw().begin(), args.raw().end());
  std::vector<char*> argv;
  for (auto& t : tokens) argv.push_back(t.data());
  argv.push_back(nullptr);
  ::execv(target.c_str(), argv.data());
  throw common::Error("cannot run " + target + " (the executable that runs `slamnav " + args.command() +
                      "`, built beside slamnav): " + std::strerror(errno));
}

}  // namespace slamnav::app
