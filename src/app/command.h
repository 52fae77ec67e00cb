#pragma once
// Subcommands of the `teletwin` command line. Each app/cmd_*.cpp defines one command and registers
// it with a static CommandRegistrar; main() dispatches on the first argument.

#include <functional>
#include <map>
#include <string>
#include <stdexcept>
#include <vector>

#include "scenario/registry.h"

namespace teletwin::app {

// a subcommand (scenario/registry.h: name, summary, usage, entry point); commands live in the one
// Registry with everything else a user can name
using Command = CommandInfo;

// registers a command of this executable at static-initialisation time (Registry::AddCommand)
struct CommandRegistrar {
  explicit CommandRegistrar(Command command);
};

// thrown for a command-line mistake; main() prints the message and the command's usage, exit 2
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace teletwin::app
