// libFuzzer: a whole scenario file through LoadScenario, the schema's own reader (robot, physics,
// link, operator, plugins, overlays, expect_*), with one --set assignment. The first line of the
// input is the assignment, the rest the file's text; every outcome must be a scenario or a
// ConfigError naming the file and key, never a crash, a hang or another exception.

#include <cstdint>
#include <string>

#include "fuzz/fuzz_input_file.h"
#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const teletwin::fuzz::FuzzInputFile file("fuzz_scenario", ".yaml");
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t nl = input.find('\n');
  const std::string assignment = nl == std::string::npos ? "" : input.substr(0, nl);
  const std::string text = nl == std::string::npos ? input : input.substr(nl + 1);
  const std::string& path = file.Write(text);
  try {
    if (assignment.empty()) {
      teletwin::LoadScenario(path);
    } else {
      teletwin::LoadScenario(path, {assignment});
    }
  } catch (const teletwin::ConfigError&) {
    // the expected outcome of bad input: a message
  }
  return 0;
}
