// The evdev joystick driver's record decoder on arbitrary bytes: the first 24 bytes give two axes'
// kernel ranges (struct input_absinfo minimum, maximum, flat), the rest is a stream of 24-byte
// struct input_event records fed in pieces whose sizes the input gives too. Every accepted frame
// has axes within -1..1 and only device buttons (kButtonDevice0 << 0..15).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "devices/drivers/evdev_joystick.h"

namespace {
using namespace teletwin;

class TableAbs : public AbsInfoSource {
 public:
  explicit TableAbs(const uint8_t* d) {
    for (int a = 0; a < 2; ++a) {
      int32_t v[3];
      std::memcpy(v, d + 12 * a, sizeof v);
      ranges_[a] = AbsRange{0, v[0], v[1], 0, v[2] < 0 ? 0 : v[2] % 4096, 0};
    }
  }
  std::optional<AbsRange> Range(int, uint16_t code) override {
    if (code > 1) return std::nullopt;
    AbsRange r = ranges_[code];
    if (r.maximum <= r.minimum) r.maximum = r.minimum == INT32_MAX ? r.minimum : r.minimum + 1;
    if (r.maximum <= r.minimum) r.minimum = r.maximum - 1;
    r.value = r.minimum;
    return r;
  }

 private:
  AbsRange ranges_[2];
};

// the decoder behind the driver's file descriptor (/dev/null here)
class FuzzEvdev : public EvdevJoystick {
 public:
  using EvdevJoystick::EvdevJoystick;
  using EvdevJoystick::Consume;
  using EvdevJoystick::Open;
  const OperatorFrame& Latest() const { return latest_; }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 24) return 0;
  EvdevConfig config;
  config.device = "/dev/null";
  config.axis_codes = {0, 1, -1, 5, -1, -1};  // code 5 has no range: its events are ignored
  config.invert[1] = true;
  FuzzEvdev dev(config, std::make_unique<TableAbs>(data), nullptr, [] { return 0.0; });
  std::string why;
  const int fd = dev.Open(true, why);
  if (fd < 0) return 0;
  for (size_t i = 24; i < size;) {
    const size_t n = std::min<size_t>(size - i, 1 + data[i] % 50);
    dev.Consume(data + i, n);
    const OperatorFrame& f = dev.Latest();
    for (double a : f.axes)
      if (!std::isfinite(a) || a < -1 || a > 1) std::abort();
    if (f.buttons & ~(0xFFFFu << 8)) std::abort();  // kButtonDevice0 = 1 << 8
    i += n;
  }
  ::close(fd);
  return 0;
}
