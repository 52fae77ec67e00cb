// libFuzzer: trajectory.csv, read strictly.

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "scenario/trajectory_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    teletwin::ReadTrajectoryLog(in, "trajectory.csv");
  } catch (const std::runtime_error&) {
    // the expected outcome of bad input: a message naming the line
  }
  return 0;
}
