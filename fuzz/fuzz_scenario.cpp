// libFuzzer: a whole scenario file through LoadScenario, the schema's own reader (robot, physics,
// link, operator, plugins, overlays, expect_*), with one --set assignment. The first line of the
// input is the assignment, the rest the file's text; every outcome must be a scenario or a
// ConfigError naming the file and key, never a crash, a hang or another exception.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace {

// one scratch file per process, rewritten for every input and removed at exit
struct ScratchFile {
  std::string path;
  ScratchFile() {
    const char* dir = std::getenv("TMPDIR");
    std::string pattern = std::string(dir && *dir ? dir : "/tmp") + "/fuzz_scenario.XXXXXX";
    const int fd = mkstemp(pattern.data());
    if (fd < 0) std::abort();
    close(fd);
    path = pattern;
  }
  ~ScratchFile() { std::remove(path.c_str()); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static ScratchFile file;
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t nl = input.find('\n');
  const std::string assignment = nl == std::string::npos ? "" : input.substr(0, nl);
  const std::string text = nl == std::string::npos ? input : input.substr(nl + 1);
  {
    std::ofstream out(file.path, std::ios::binary | std::ios::trunc);
    out << text;
  }
  try {
    if (assignment.empty()) {
      teletwin::LoadScenario(file.path);
    } else {
      teletwin::LoadScenario(file.path, {assignment});
    }
  } catch (const teletwin::ConfigError&) {
    // the expected outcome of bad input: a message
  }
  return 0;
}
