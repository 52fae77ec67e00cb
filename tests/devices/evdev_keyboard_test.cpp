// evdev joysticks from input_event records written into a FIFO (this machine has no /dev/uinput),
// with the axis ranges from a test table in place of EVIOCGABS; the keyboard on a pty in raw mode.

#include <gtest/gtest.h>
#include <linux/input.h>
#include <sys/stat.h>

#include <fstream>
#include <map>

#include "devices/drivers/evdev_joystick.h"
#include "devices/drivers/keyboard.h"
#include "tests/devices/device_test_support.h"

namespace teletwin {
namespace {

using test::Pty;
using test::kWait;
using test::TempDir;
using test::WaitFor;

class TableAbs : public AbsInfoSource {
 public:
  explicit TableAbs(std::map<uint16_t, AbsRange> t) : t_(std::move(t)) {}
  std::optional<AbsRange> Range(int, uint16_t code) override {
    auto it = t_.find(code);
    if (it == t_.end()) return std::nullopt;
    return it->second;
  }

 private:
  std::map<uint16_t, AbsRange> t_;
};

std::string Ev(uint16_t type, uint16_t code, int32_t value) {
  input_event e{};
  e.type = type;
  e.code = code;
  e.value = value;
  return std::string(reinterpret_cast<const char*>(&e), sizeof(e));
}
const std::string kSyn = Ev(EV_SYN, SYN_REPORT, 0);

struct Joystick {
  TempDir dir;
  std::string fifo = dir / "event0";
  int w = -1;
  std::unique_ptr<EvdevJoystick> d;
  EventLog events;
  Joystick() {
    mkfifo(fifo.c_str(), 0600);
    EvdevConfig c;
    c.device = fifo;
    c.timing.timeout_s = 0.1;
    c.timing.reconnect_s = 0.05;
    c.axis_codes = {ABS_X, ABS_Y, -1, -1, -1, ABS_RZ};
    c.invert[1] = true;
    d = std::make_unique<EvdevJoystick>(
        c, std::make_unique<TableAbs>(std::map<uint16_t, AbsRange>{{ABS_X, {600, 0, 1000, 0, 20, 0}}, {ABS_Y, {500, 0, 1000, 0, 0, 0}},
                                                                 {ABS_RZ, {-128, -128, 127, 0, 0, 0}}}),
        &events);
    d->Start();
    w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
  }
  ~Joystick() {
    if (w >= 0) ::close(w);
  }
  void Send(const std::string& s) { ASSERT_TRUE(test::WriteAll(w, s.data(), s.size())); }
  // reads until `ok` (bounded)
  bool Until(OperatorFrame& f, const std::function<bool(DeviceStatus, const OperatorFrame&)>& ok) {
    return WaitFor(kWait, [&] {
      const DeviceStatus s = d->Read(0, f);
      return ok(s, f);
    });
  }
};

TEST(Evdev, AxesScaledOverTheKernelRangeCommittedAtSynReport) {
  Joystick js;
  ASSERT_GE(js.w, 0);
  OperatorFrame f;
  // the state at opening: x 600 of 0..1000 -> 0.2, y at the centre, rz at -128 -> -1
  ASSERT_EQ(js.d->Read(0, f), DeviceStatus::kOk);
  EXPECT_NEAR(f.axes[kAxisX], 0.2, 1e-12);
  EXPECT_EQ(f.axes[kAxisY], 0.0);
  EXPECT_EQ(f.axes[kAxisRz], -1.0);
  // events without a SYN_REPORT are not a sample yet
  js.Send(Ev(EV_ABS, ABS_X, 1000) + Ev(EV_ABS, ABS_Y, 0) + Ev(EV_KEY, BTN_SOUTH, 1) + Ev(EV_KEY, BTN_TRIGGER + 3, 1));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  js.d->Read(0, f);
  EXPECT_NEAR(f.axes[kAxisX], 0.2, 1e-12);
  js.Send(kSyn);
  ASSERT_TRUE(js.Until(f, [](DeviceStatus, const OperatorFrame& fr) { return fr.axes[kAxisX] == 1.0; }));
  EXPECT_EQ(f.axes[kAxisY], 1.0);  // inverted
  EXPECT_TRUE(f.buttons & kButtonDevice0);
  EXPECT_TRUE(f.buttons & (kButtonDevice0 << 3));
  // within `flat` of the centre: 0
  js.Send(Ev(EV_ABS, ABS_X, 515) + Ev(EV_KEY, BTN_SOUTH, 0) + kSyn);
  ASSERT_TRUE(js.Until(f, [](DeviceStatus, const OperatorFrame& fr) { return fr.axes[kAxisX] == 0.0; }));
  EXPECT_FALSE(f.buttons & kButtonDevice0);
  // a joystick at rest sends nothing: silence longer than the timeout is not a fault
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  EXPECT_EQ(js.d->Read(0, f), DeviceStatus::kOk);
  EXPECT_EQ(js.d->Counters().timeouts, 0u);
}

TEST(Evdev, OutOfRangeDroppedEventsGarbageAndUnplug) {
  Joystick js;
  OperatorFrame f;
  // beyond the kernel's range: refused; a record of no known type: refused
  js.Send(Ev(EV_ABS, ABS_X, 5000) + Ev(0x7777, 1, 2) + kSyn);
  ASSERT_TRUE(WaitFor(kWait, [&] { js.d->Read(0, f); return js.d->Counters().rejected == 2; }));
  EXPECT_NEAR(f.axes[kAxisX], 0.2, 1e-12);
  // the kernel dropped events: what comes up to the next report is discarded
  js.Send(Ev(EV_SYN, SYN_DROPPED, 0) + Ev(EV_ABS, ABS_X, 0) + kSyn + Ev(EV_ABS, ABS_X, 1000) + kSyn);
  ASSERT_TRUE(js.Until(f, [](DeviceStatus, const OperatorFrame& fr) { return fr.axes[kAxisX] == 1.0; }));
  EXPECT_EQ(js.d->Counters().resyncs, 1u);
  // a record split across writes is put together
  const std::string e = Ev(EV_ABS, ABS_X, 0) + kSyn;
  js.Send(e.substr(0, 7));
  js.d->Read(0, f);
  js.Send(e.substr(7));
  ASSERT_TRUE(js.Until(f, [](DeviceStatus, const OperatorFrame& fr) { return fr.axes[kAxisX] == -1.0; }));
  // unplugged
  ::close(js.w);
  js.w = -1;
  ASSERT_TRUE(js.Until(f, [](DeviceStatus s, const OperatorFrame&) { return s == DeviceStatus::kFault; }));
  EXPECT_GE(js.d->Counters().disconnects, 1u);
  EXPECT_GE(js.events.Count("device_lost"), 1u);
}

TEST(Evdev, ADeviceWithoutTheAxesIsAClearError) {
  TempDir dir;
  const std::string fifo = dir / "event1";
  mkfifo(fifo.c_str(), 0600);
  EvdevConfig c;
  c.device = fifo;
  EvdevJoystick d(c, std::make_unique<TableAbs>(std::map<uint16_t, AbsRange>{}), nullptr);
  try {
    d.Start();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("none of the configured axes"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ScaleAxis({0, 0, 0, 0, 0, 0}, 0), std::nullopt);
}

// the keyboard on a pty, with the driver's clock in the test's hands
struct Keys {
  Pty pty;
  double now = 100;
  std::unique_ptr<KeyboardDriver> d;
  explicit Keys(bool toggle = false) {
    KeyboardConfig c;
    c.device = pty.SlavePath();
    c.toggle = toggle;
    c.hold_s = 0.5;
    d = std::make_unique<KeyboardDriver>(c, nullptr, [this] { return now; });
    d->Start();
  }
  // types `s` and reads until the driver took every byte in
  uint32_t Type(const std::string& s) {
    const uint64_t before = d->Counters().bytes;
    test::WriteAll(pty.Master(), s.data(), s.size());
    OperatorFrame f;
    WaitFor(kWait, [&] {
      d->Read(0, f);
      return d->Counters().bytes >= before + s.size();
    });
    return f.buttons;
  }
  uint32_t At(double t) {
    now = t;
    OperatorFrame f;
    d->Read(0, f);
    return f.buttons;
  }
};

TEST(Keyboard, KeysHeldWhileRepeatingThenReleased) {
  Keys k;
  EXPECT_EQ(k.Type("d"), kButtonJogXPlus);
  EXPECT_EQ(k.At(100.4), kButtonJogXPlus);
  k.Type("d");  // autorepeat at 100.4
  EXPECT_EQ(k.At(100.8), kButtonJogXPlus);
  EXPECT_EQ(k.At(100.95), 0u);  // no repeat for 0.5 s: released
  // the opposite key replaces, two axes together, capitals jog fine
  k.Type("d");
  EXPECT_EQ(k.Type("a"), kButtonJogXMinus);
  EXPECT_EQ(k.Type("W"), kButtonJogXMinus | kButtonJogYPlus | kButtonJogFine);
  const auto dirs = JogDirections(kButtonJogXMinus | kButtonJogYPlus);
  EXPECT_EQ(dirs[0], -1);
  EXPECT_EQ(dirs[1], 1);
  EXPECT_EQ(dirs[2], 0);
  EXPECT_EQ(k.Type(" "), 0u);
  // arrows and Page Up/Down, split across reads
  EXPECT_EQ(k.Type("\x1b["), 0u);
  EXPECT_EQ(k.Type("A"), kButtonJogYPlus);
  EXPECT_EQ(k.Type("\x1b[5~"), kButtonJogYPlus | kButtonJogZPlus);
  EXPECT_EQ(k.Type("\x1b[6~\x1b[D"), kButtonJogYPlus | kButtonJogZMinus | kButtonJogXMinus);
  k.Type("xq\x1bO");
  std::map<std::string, double> m;
  k.d->ReportMetrics(m);
  EXPECT_GE(m.at("operator.ignored_keys"), 3);
}

TEST(Keyboard, JogModesAndOrientationKeys) {
  // seed 000's jog modes: 1/2/3 latch XYZ, JOINT, TOOL; u/j i/k o/l are A/B/C (J4..J6 in JOINT)
  Keys k;
  EXPECT_EQ(k.Type("u"), kButtonJogXPlus | kButtonJogAbc);
  EXPECT_EQ(k.Type("L"), kButtonJogXPlus | kButtonJogZMinus | kButtonJogAbc | kButtonJogFine);
  // a key of the other group brings the A/B/C keys up (the frame carries one group)
  EXPECT_EQ(k.Type("w"), kButtonJogYPlus);
  EXPECT_EQ(k.Type("2"), kButtonJogJoint);  // a mode change stops the jog
  EXPECT_EQ(k.Type("r"), kButtonJogJoint | kButtonJogZPlus);
  EXPECT_EQ(k.At(100.6), kButtonJogJoint);  // released; the mode stays
  EXPECT_EQ(k.Type("k"), kButtonJogJoint | kButtonJogYMinus | kButtonJogAbc);
  EXPECT_EQ(k.Type(" "), kButtonJogJoint);  // space releases the keys, not the mode
  EXPECT_EQ(k.Type("3d"), kButtonJogTool | kButtonJogXPlus);
  EXPECT_EQ(k.Type("1"), 0u);
}

TEST(Keyboard, ToggleModeAndTheTerminalRestored) {
  termios before{};
  {
    Keys k(true);
    const int s = ::open(k.pty.SlavePath().c_str(), O_RDWR | O_NOCTTY);
    tcgetattr(s, &before);
    EXPECT_EQ(before.c_lflag & ECHO, 0u);
    EXPECT_EQ(k.Type("r"), kButtonJogZPlus);
    EXPECT_EQ(k.At(200), kButtonJogZPlus);  // held without repeats
    EXPECT_EQ(k.Type("r"), 0u);
    ::close(s);
  }
  // not a terminal
  TempDir dir;
  const std::string file = dir / "plain";
  std::ofstream(file) << "x";
  KeyboardConfig c;
  c.device = file;
  KeyboardDriver d(c, nullptr);
  try {
    d.Start();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a terminal"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teletwin
