#pragma once
// The keyboard at a terminal (`operator.driver: keyboard`) for seed 000's keyboard baseline: the
// terminal in raw mode (no echo, no line buffering; Ctrl-C still interrupts), keys turned into
// the jog bits of OperatorFrame::buttons (kButtonJog*), which vms_jog turns into the same
// Cartesian jog commands its keyboard model makes. A terminal sends key presses and their
// autorepeat, never releases: a key counts as held until hold_s after its last repeat (longer
// than the terminal's autorepeat delay), or, with `toggle`, from one press to the next.
// Keys: d/a +X/-X, w/s +Y/-Y, r/f +Z/-Z, the arrows (right/left X, up/down Y), Page Up/Down Z;
// u/j, i/k, o/l: A+/A-, B+/B-, C+/C- (rotation about x, y, z; J4/J5/J6 in JOINT mode), one group
// (X/Y/Z or A/B/C) at a time; 1, 2, 3: XYZ, JOINT (X/Y/Z keys jog J1/J2/J3), TOOL mode, latched;
// capitals (Shift) jog at the fine speed; space releases every key (the mode stays).

#include <termios.h>

#include <array>
#include <string>

#include "devices/drivers/stream_driver.h"

namespace teletwin {

struct KeyboardConfig {
  std::string device = "/dev/tty";  // the controlling terminal (or a pty's slave)
  double hold_s = 0.7;              // a key is held this long after its last press or repeat
  bool toggle = false;              // a press starts a jog, the next press of that key stops it
  DriverTiming timing;              // event_driven is set
};

// the jog bit of one key (with kButtonJogAbc for A/B/C), 0 for a key that is not a jog key;
// `fine` is set for capitals
uint32_t JogBitOfKey(char key, bool& fine);
// held jog directions of a frame, -1, 0 or +1 per axis (x, y, z)
std::array<int, 3> JogDirections(uint32_t buttons);

class KeyboardDriver : public StreamDriver {
 public:
  KeyboardDriver(KeyboardConfig config, EventLog* events, DriverClock clock = MonotonicNowS);
  ~KeyboardDriver() override;
  void ReportMetrics(std::map<std::string, double>& metrics) const override;

 protected:
  int Open(bool first, std::string& why) override;
  void Consume(const uint8_t* bytes, size_t n) override;
  void BeforeDrain() override;
  void ResetDecoder() override { escape_.clear(); }

 private:
  void Press(uint32_t bit, bool fine);
  KeyboardConfig config_;
  termios saved_{};
  bool saved_valid_ = false;
  std::string escape_;                 // an escape sequence in progress
  std::array<double, 8> last_press_s_; // per jog bit (kButtonJogXPlus.. kButtonJogFine)
  uint64_t presses_ = 0, ignored_ = 0;
};

}  // namespace teletwin
