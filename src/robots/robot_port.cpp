#include "robots/robot_port.h"

namespace teletwin {

const char* ToString(PortStatus s) {
  switch (s) {
    case PortStatus::kOk: return "ok";
    case PortStatus::kRefusedRange: return "refused_range";
    case PortStatus::kRefusedInvalid: return "refused_invalid";
    case PortStatus::kUnsupported: return "unsupported";
    case PortStatus::kNoData: return "no_data";
    case PortStatus::kFault: return "fault";
    case PortStatus::kSafetyStop: return "safety_stop";
  }
  return "unknown";
}

}  // namespace teletwin
