#include "Args.h"

#include <cstdlib>

#include "slamnav/common/Error.h"

namespace slamnav::app {

using common::UsageError;

Args::Args(std::string command, const std::vector<std::string>& argv,
           const std::set<std::string>& options, const std::set<std::string>& flags)
    : command_(std::move(command)), argv_(argv) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    const auto eq = name.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (flags.count(name)) {
      if (inline_value) throw UsageError(command_ + ": --" + name + " takes no value");
      flags_.insert(name);
    } else if (options.count(name)) {
      if (!inline_value) {
        if (i + 1 >= argv.size()) throw UsageError(command_ + ": --" + name + " needs a value");
        value = argv[++i];
      }
      options_[name] = value;
      repeated_[name].push_back(value);
    } else {
      throw UsageError(command_ + ": unknown option --" + name);
    }
  }
}

Args Args::parse(const std::set<std::string>& options, const std::set<std::string>& flags) const {
  return Args(command_, argv_, options, flags);
}

const std::string& Args::positional(std::size_t i, const std::string& what) const {
  if (i >= positional_.size()) throw UsageError(command_ + ": missing " + what);
  return positional_[i];
}

std::optional<std::string> Args::option(const std::string& name) const {
  const auto it = options_.find(name);
  if (it == options_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Args::options(const std::string& name) const {
  const auto it = repeated_.find(name);
  return it == repeated_.end() ? std::vector<std::string>{} : it->second;
}

std::string Args::required(const std::string& name) const {
  auto v = option(name);
  if (!v) throw UsageError(command_ + ": missing --" + name);
  return *v;
}

std::optional<double> Args::number(const std::string& name) const {
  auto v = option(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (v->empty() || end != v->c_str() + v->size())
    throw UsageError(command_ + ": --" + name + " expects a number, got '" + *v + "'");
  return x;
}

}  // namespace slamnav::app
