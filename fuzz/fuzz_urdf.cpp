// The URDF importer's readers on arbitrary text, as `teletwin import` reads a URDF before it
// builds anything: the soundness check (CheckUrdfFile: XML, finite numbers, one tree, signs and
// ranges), the <teletwin> extension (ReadUrdfExtension) and, for a file both accept, urdfdom's
// parser. Each either accepts or throws ImportError naming the file; nothing else may escape.
// The readers take a path, so the input goes to a file of this process first (in $TMPDIR, else
// /tmp), removed when the process exits (fuzz/fuzz_input_file.h).
#include <cstdint>
#include <string>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "fuzz/fuzz_input_file.h"
#include "importer/teletwin_extension.h"
#include "importer/urdf_check.h"
#include "importer/urdf_importer.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // urdfdom's chatter
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace teletwin::importer;
  static const teletwin::fuzz::FuzzInputFile file("fuzz_urdf", ".urdf");
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string& path = file.Write(text);
  bool sound = false;
  try {
    CheckUrdfFile(path);
    sound = true;
  } catch (const ImportError& e) {
    if (std::string(e.what()).find(path) == std::string::npos) std::abort();  // the error names the file
  }
  bool extension = false;
  try {
    ReadUrdfExtension(path);
    extension = true;
  } catch (const ImportError& e) {
    if (std::string(e.what()).find(path) == std::string::npos) std::abort();
  }
  if (sound && extension) urdf::parseURDF(text);
  return 0;
}
