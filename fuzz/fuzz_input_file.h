#pragma once
// The one input file of a fuzz target whose reader takes a path: each input is written to it
// (in $TMPDIR, else /tmp, named after the target and the process), and it is removed when the
// process exits (libFuzzer ends with exit(), which runs the static's destructor).

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace teletwin::fuzz {

class FuzzInputFile {
 public:
  // e.g. ("fuzz_urdf", ".urdf"): /tmp/fuzz_urdf.<pid>.urdf
  FuzzInputFile(const char* target, const char* extension) {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/" + target + "." + std::to_string(::getpid()) + extension;
  }
  FuzzInputFile(const FuzzInputFile&) = delete;
  FuzzInputFile& operator=(const FuzzInputFile&) = delete;
  ~FuzzInputFile() { std::remove(path_.c_str()); }

  // the file now holds exactly `text`; its path
  const std::string& Write(const std::string& text) const {
    std::ofstream(path_, std::ios::binary | std::ios::trunc) << text;
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace teletwin::fuzz
