#pragma once
// The operator seam: everything an operator end produces (poses of tracked points, glove flexion,
// buttons and triggers) and what flows back to it (OperatorFeedback: a force for a haptic device,
// the scene as a display shows it to an operator model). Scripted operator models, recorded
// replays and real drivers all implement OperatorDevice.

#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "core/types.h"
#include "devices/operator_feedback.h"

namespace teletwin {

// the tracked points the seeds use
enum class Tracked : int {
  kHead = 0,         // head tracker / VR headset (000 eq. 3.2, 003)
  kLeftHand,         // left hand tracker or left VR controller
  kRightHand,        // right hand tracker or right VR controller
  kStylus,           // haptic device stylus (001)
  kCount
};
constexpr int kTrackedCount = static_cast<int>(Tracked::kCount);
const char* ToString(Tracked t);

// buttons of the operator end, as bits of OperatorFrame::buttons
enum Button : uint32_t {
  kButtonLeftMenu = 1u << 0,   // the left controller's clutch (003: start / stop teleoperation)
  kButtonRightMenu = 1u << 1,
  kButtonStylus1 = 1u << 2,
  kButtonStylus2 = 1u << 3,
  // jog mode of the keyboard and teach box (seed 000 section 4.2; a MELFA teach box's XYZ / TOOL /
  // JOINT modes): none set = XYZ (world axes). Bits that were 0 in every earlier operator.csv, so old
  // recordings replay as XYZ jogs
  kButtonJogJoint = 1u << 4,   // JOINT mode: the X/Y/Z jog keys jog J1/J2/J3 (with kButtonJogAbc: J4/J5/J6)
  kButtonJogTool = 1u << 5,    // TOOL mode: X/Y/Z and A/B/C act along and about the tool's axes
  kButtonJogAbc = 1u << 6,     // the X/Y/Z jog keys act as A/B/C (rotation about x, y, z), or J4..J6
  // the buttons of a joystick, gamepad or 6-DoF mouse, in the device's order (docs/DEVICES.md)
  kButtonDevice0 = 1u << 8,    // ... kButtonDevice0 << 15 (16 buttons)
  // jog keys of the keyboard and teach box (seed 000 section 4.2): held while the bit is set
  kButtonJogXPlus = 1u << 24,
  kButtonJogXMinus = 1u << 25,
  kButtonJogYPlus = 1u << 26,
  kButtonJogYMinus = 1u << 27,
  kButtonJogZPlus = 1u << 28,
  kButtonJogZMinus = 1u << 29,
  kButtonJogFine = 1u << 30,   // the fine jog speed
  kButtonJogStop = 1u << 31,   // all keys up at once (the keyboard's space bar)
};

// the analogue axes of OperatorFrame::axes: translation x, y, z and rotation about x, y, z (a
// 6-DoF mouse), or a joystick's axes in its order
enum OperatorAxis : int { kAxisX = 0, kAxisY, kAxisZ, kAxisRx, kAxisRy, kAxisRz };
constexpr int kAxisCount = 6;

// one sample of the operator end, in the operator's tracker frame (SI units)
struct OperatorFrame {
  double stamp_s = 0;                              // time the sample was taken
  std::array<Pose, kTrackedCount> X_Tracker_point; // pose of each tracked point
  std::array<bool, kTrackedCount> valid{};         // whether each point is tracked
  std::array<double, 5> glove_left{};              // finger flexion, thumb..little, scaled 0 (open) .. 1 (closed)
  std::array<double, 5> glove_right{};
  uint32_t buttons = 0;                            // Button bits
  double trigger_left = 0;                         // analogue triggers, 0..1
  double trigger_right = 0;
  // analogue axes of a joystick, gamepad or 6-DoF mouse (OperatorAxis), each scaled -1..1 from
  // the device's own range (0 at rest)
  std::array<double, 6> axes{};

  OperatorFrame() { X_Tracker_point.fill(Pose::Identity()); }
  const Pose& Point(Tracked t) const { return X_Tracker_point[static_cast<int>(t)]; }
  bool Valid(Tracked t) const { return valid[static_cast<int>(t)]; }
};

enum class DeviceStatus { kOk, kNoData, kUnsupported, kFault };
const char* ToString(DeviceStatus s);

class OperatorDevice {
 public:
  virtual ~OperatorDevice() = default;
  virtual std::string Name() const = 0;
  // the sample at time now_s (scripted models) or the latest one (real devices)
  virtual DeviceStatus Read(double now_s, OperatorFrame& out) = 0;
  // what the loop sends back every robot cycle (the trial's one feedback channel): a haptic device
  // renders `force`, an operator model perceives the scene; kUnsupported when it takes nothing
  virtual DeviceStatus Feedback(double now_s, const OperatorFeedback& feedback) { return DeviceStatus::kUnsupported; }
  // the device's metrics at the end of a trial (names prefixed "operator.")
  virtual void ReportMetrics(std::map<std::string, double>& metrics) const {}
  // the trial ended (called once, after the loop): a driver saves what it learned (a glove's
  // calibration); events go to the trial's log
  virtual void End(double now_s) {}
  // age of the latest sample a real device handed out, s, on the driver's monotonic clock
  // (infinity before the first); 0 for models and replays, whose samples are always current
  virtual double SampleAgeS() const { return 0; }
};

}  // namespace teletwin
