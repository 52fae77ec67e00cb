// The UR wire decoders on arbitrary bytes: the first byte picks the decoder, the rest is its input.
// 0: the controller's RTDE session (as a client's bytes), 1: a primary/secondary stream and its
// robot messages and state, 2: a real-time package, 3: Robotiq gripper lines, 4: a controller's
// RTDE answers to the ur_rtde driver (recipe answers, then data packages through its decoder).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "robots/ur5/robotiq.h"
#include "robots/ur5/rtde.h"
#include "robots/ur5/rtde_driver_outputs.h"
#include "robots/ur5/ur_primary.h"

using namespace teletwin::ur;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::string in(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 5) {
    case 0: {
      RtdeInputOwners owners;
      RegisterFile regs;
      ControllerSnapshot snap;
      RtdeServerSession s(1, ControllerVersion{}, &owners);
      std::string out;
      // in two halves: a packet may straddle them
      if (s.OnBytes(in.substr(0, in.size() / 2), regs, out)) s.OnBytes(in.substr(in.size() / 2), regs, out);
      s.OnCycle(0.0, snap, regs, out);
      break;
    }
    case 1: {
      PrimaryStream st;
      st.Feed(in);
      PrimaryPackage p;
      std::string err;
      while (st.Next(&p, &err) == PrimaryStream::Result::kPackage) {
        if (p.type == kPackageRobotMessage) DecodeRobotMessage(p.body);
        if (p.type == kPackageRobotState) DecodeRobotState(p.body);
      }
      break;
    }
    case 2: DecodeRealtimePackage(in); break;
    case 3: {
      RobotiqModel g;
      size_t start = 0;
      for (double t = 0; start <= in.size(); t += 0.01) {
        size_t nl = in.find('\n', start);
        g.Handle(in.substr(start, nl == std::string::npos ? std::string::npos : nl - start), t);
        g.Update(t, 0.02);
        if (nl == std::string::npos) break;
        start = nl + 1;
      }
      break;
    }
    case 4: {
      // bit 7 of the selector: protocol 1 (no recipe id in data packages)
      const int protocol = (data[0] & 0x80) ? 1 : 2;
      std::string why;
      std::vector<RtdeType> types = *CheckRecipeAnswer(
          DriverOutputNames(), true, "DOUBLE,VECTOR6D,VECTOR6D,INT32,INT32,UINT32,INT32,INT32,VECTOR6D", &why);
      uint8_t recipe = 1;
      RtdeStream st;
      st.Feed(in);
      RtdePacket p;
      for (int k = 0; k < 1000 && st.Next(&p, &why) == RtdeStream::Result::kPacket; ++k) {
        std::string_view body(p.payload);
        if (p.command == rtde_cmd::kSetupOutputs || p.command == rtde_cmd::kSetupInputs) {
          const bool outputs = p.command == rtde_cmd::kSetupOutputs;
          uint8_t id = 0;
          if (protocol >= 2 && !body.empty()) {
            id = static_cast<uint8_t>(body[0]);
            body.remove_prefix(1);
          }
          auto answered = CheckRecipeAnswer(outputs ? DriverOutputNames() : DriverInputNames(), outputs, body, &why);
          if (answered && outputs) {
            types = std::move(*answered);
            recipe = id;
          }
        } else if (p.command == rtde_cmd::kDataPackage) {
          DriverOutputs o;
          if (DecodeDriverOutputs(body, protocol, recipe, types, &o, &why) == DecodeOutcome::kOk) {
            // what the driver relies on: finite joints
            for (const auto* q : {&o.q_rad, &o.qd_rad, &o.q_target_rad})
              for (double x : *q)
                if (!std::isfinite(x)) __builtin_trap();
          }
        }
      }
      break;
    }
  }
  return 0;
}
