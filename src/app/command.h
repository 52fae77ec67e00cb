#pragma once
// Subcommand registry of the `teletwin` command line. Each app/cmd_*.cpp defines one command and
// registers it with a static CommandRegistrar; main() dispatches on the first argument.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace teletwin::app {

// One subcommand: its name, a one-line summary, a usage text, and its entry point, which gets the
// arguments after the subcommand name and returns the process exit code.
struct Command {
  std::string name;
  std::string summary;
  std::string usage;
  std::function<int(const std::vector<std::string>& args)> run;
};

// all registered commands, by name
std::map<std::string, Command>& Commands();

// registers a command at static-initialisation time
struct CommandRegistrar {
  explicit CommandRegistrar(Command command);
};

// thrown for a command-line mistake; main() prints the message and the command's usage, exit 2
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace teletwin::app
