#pragma once
// Shared helpers of the test suites: read a whole file, run the built `teletwin` command line.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace teletwin::test {

// the bytes of a file ("" if it cannot be read)
inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct CliOutput {
  int code;          // exit code
  std::string text;  // stdout and stderr together
};

// runs `teletwin ARGS` (TELETWIN_CLI) with an optional environment prefix such as
// "TELETWIN_DATA_DIR=/x"
inline CliOutput RunCli(const std::string& args, const std::string& env = "") {
  const std::string cmd = (env.empty() ? "" : env + " ") + std::string(TELETWIN_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) text.append(buf.data(), n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), text};
}

}  // namespace teletwin::test
