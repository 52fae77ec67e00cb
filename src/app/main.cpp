// teletwin: entry point and subcommand dispatch.

#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>

#include "command.h"
#include "teletwin_version.h"

namespace teletwin::app {

CommandRegistrar::CommandRegistrar(Command command) {
  teletwin::Registry::Instance().AddCommand(std::move(command), "teletwin (src/app)");
}

namespace {

void PrintHelp() {
  std::cout << "teletwin " << TELETWIN_VERSION
            << ": digital twin and test bench for robot teleoperation\n\n"
               "usage: teletwin COMMAND [ARGS...]\n\ncommands:\n";
  for (const auto& [name, command] : teletwin::Registry::Instance().Commands()) {
    std::printf("  %-12s %s\n", name.c_str(), command.summary.c_str());
  }
  std::cout << "\n`teletwin COMMAND --help` shows a command's usage; `teletwin --version` the version.\n";
}

}  // namespace
}  // namespace teletwin::app

int main(int argc, char** argv) {
  using namespace teletwin::app;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    PrintHelp();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "teletwin " << TELETWIN_VERSION << "\n";
    return 0;
  }
  const Command* found = teletwin::Registry::Instance().Command(args[0]);
  if (!found) {
    std::cerr << "teletwin: unknown command '" << args[0] << "'\n";
    PrintHelp();
    return 2;
  }
  const Command& command = *found;
  std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const auto& a : rest) {
    if (a == "--help" || a == "-h") {
      std::cout << "usage: " << command.usage << "\n";
      return 0;
    }
  }
  try {
    return command.run(rest);
  } catch (const UsageError& e) {
    std::cerr << "teletwin " << command.name << ": " << e.what() << "\nusage: " << command.usage << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "teletwin " << command.name
              << ": error: out of memory (an input beyond what this machine holds; docs/RELIABILITY.md lists teletwin's limits)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "teletwin " << command.name << ": error: " << e.what() << "\n";
    return 1;
  }
}
