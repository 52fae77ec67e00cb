// `teletwin list`: robots, scenes and scenarios found under the data directory.

#include <filesystem>
#include <iostream>

#include "command.h"
#include "scenario/experiment.h"
#include "scenario/scenario.h"
#include "scenario/trial.h"
#include "teletwin_version.h"

namespace teletwin::app {
namespace {

int RunList(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  const fs::path root = DataRoot();
  for (const auto& [title, dir] : {std::pair{"robots", "models/robots"}, {"scenes", "models/scenes"},
                                   {"scenarios", "scenarios"}}) {
    std::cout << title << ":\n";
    std::vector<std::string> names;
    if (fs::is_directory(root / dir))
      for (const auto& e : fs::directory_iterator(root / dir))
        if (e.is_regular_file()) names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    for (const auto& n : names) std::cout << "  " << n << "\n";
  }
  auto print = [](const char* title, const std::vector<std::string>& names) {
    std::cout << title << ":\n";
    for (const auto& n : names) std::cout << "  " << n << "\n";
  };
  print("plugin types", Registry::Instance().PluginTypes());
  print("operator models", Registry::Instance().OperatorModels());
  RegisterBuiltinExperiments();
  std::vector<std::string> experiments;
  for (const auto& [name, e] : Experiments()) experiments.push_back(name);
  print("experiments", experiments);
  return 0;
}

const CommandRegistrar kList({"list", "list robots, scenes, scenarios, plugin types, operator models, experiments", "teletwin list", RunList});

}  // namespace
}  // namespace teletwin::app
