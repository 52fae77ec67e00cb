// The 5DT gloves: a Data Glove 5 emulated on a pty (A, G, C, D; 9-byte reports with checksum),
// Data Glove 16 packets through a pty, the Ultra's 64-byte HID reports written into a FIFO;
// calibration (saved per user, atomically), the 16 gestures with gesture 0 the fist, and
// garbage, bad checksums, out-of-range values, silence and a hangup.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <atomic>
#include <fstream>
#include <mutex>
#include <thread>

#include "core/random.h"
#include "devices/drivers/glove_5dt.h"
#include "tests/devices/device_test_support.h"

namespace teletwin {
namespace {

using test::Pty;
using test::kWait;
using test::TempDir;
using test::WaitFor;

std::string Dg5Report(const std::array<uint8_t, 5>& fingers, uint8_t pitch = 128, uint8_t roll = 64) {
  uint8_t r[9] = {0x80, fingers[0], fingers[1], fingers[2], fingers[3], fingers[4], pitch, roll, 0};
  r[8] = Dg5Checksum(r);
  return std::string(reinterpret_cast<char*>(r), 9);
}

std::string Dg16Packet(const std::array<uint16_t, 16>& v) {
  uint8_t p[36] = {'<', 'D'};
  for (int i = 0; i < 16; ++i) p[2 + 2 * i] = static_cast<uint8_t>(v[i] >> 8), p[3 + 2 * i] = static_cast<uint8_t>(v[i] & 0xFF);
  p[34] = Dg16Checksum(p);
  p[35] = '>';
  return std::string(reinterpret_cast<char*>(p), 36);
}

std::string UltraReport(const std::array<int16_t, 16>& v) {
  std::string r(64, '\0');
  for (int i = 0; i < 16; ++i) r[2 * i] = static_cast<char>((v[i] >> 8) & 0xFF), r[2 * i + 1] = static_cast<char>(v[i] & 0xFF);
  return r;
}

// a Data Glove 5 on the master side of a pty
class Dg5Emulator {
 public:
  Dg5Emulator(int fd, bool right) : fd_(fd), right_(right) { thread_ = std::thread([this] { Run(); }); }
  ~Dg5Emulator() {
    stop_ = true;
    thread_.join();
  }
  void SetFingers(const std::array<uint8_t, 5>& f) {
    std::lock_guard<std::mutex> l(m_);
    fingers_ = f;
  }
  void Inject(const std::string& s) {
    std::lock_guard<std::mutex> l(m_);
    inject_ += s;
  }
  void Mute(bool on) { mute_ = on; }
  std::string Log() {
    std::lock_guard<std::mutex> l(m_);
    return log_;
  }

 private:
  void Send(const std::string& s) { test::WriteAll(fd_, s.data(), s.size()); }
  void Run() {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    auto next = std::chrono::steady_clock::now();
    while (!stop_ && std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 1) > 0 && (p.revents & POLLIN)) {
        char c;
        while (::read(fd_, &c, 1) == 1) {
          std::lock_guard<std::mutex> l(m_);
          log_ += c;
          if (c == 'A') Send("\x55");
          if (c == 'G') {
            std::string info(32, '\0');
            info[0] = 'B', info[1] = 'R', info[2] = 2, info[3] = 0;
            info[4] = right_ ? 1 : 0;
            info[5] = 0x10;  // pitch and roll present
            std::memcpy(&info[16], "DG5 emulator", 12);
            Send(info);
          }
          if (c == 'C') Send(Dg5Report(fingers_));
          if (c == 'D') streaming_ = true;
        }
      }
      if (streaming_ && !mute_ && std::chrono::steady_clock::now() >= next) {
        next += std::chrono::milliseconds(5);
        std::lock_guard<std::mutex> l(m_);
        Send(inject_ + Dg5Report(fingers_));
        inject_.clear();
      }
    }
  }
  int fd_;
  bool right_;
  std::thread thread_;
  std::atomic<bool> stop_{false}, streaming_{false}, mute_{false};
  std::mutex m_;
  std::array<uint8_t, 5> fingers_{0, 0, 0, 0, 0};
  std::string inject_, log_;
};

GloveConfig Dg5Config(const std::string& dev) {
  GloveConfig c;
  c.device = dev;
  c.timing.timeout_s = 0.2;
  c.timing.reconnect_s = 0.05;
  return c;
}

bool ReadOk(Glove5dtDriver& d, OperatorFrame& f, const std::function<bool(const OperatorFrame&)>& ok = {}) {
  return WaitFor(kWait, [&] { return d.Read(0, f) == DeviceStatus::kOk && (!ok || ok(f)); });
}

TEST(Glove5dt, Dg5SetupStreamsAndTheFistIsGestureZero) {
  Pty pty;
  Dg5Emulator emu(pty.Master(), true);
  emu.SetFingers({255, 255, 255, 255, 255});
  Glove5dtDriver d(Dg5Config(pty.SlavePath()), nullptr);
  d.Start();
  EXPECT_TRUE(WaitFor(kWait, [&] { return emu.Log() == "AGD"; })) << emu.Log();
  EXPECT_EQ(d.Info().substr(16, 12), "DG5 emulator");
  OperatorFrame f;
  ASSERT_TRUE(ReadOk(d, f));
  for (double g : f.glove_right) EXPECT_EQ(g, 1.0);
  for (double g : f.glove_left) EXPECT_EQ(g, 0.0);
  EXPECT_EQ(d.Gesture(), 0);  // the fist
  // index finger point: index open, the rest closed (5DT gesture 1); flat hand 15
  emu.SetFingers({255, 0, 255, 255, 255});
  ASSERT_TRUE(ReadOk(d, f, [&](const OperatorFrame&) { return d.Gesture() == 1; }));
  EXPECT_EQ(f.glove_right[1], 0.0);
  emu.SetFingers({0, 0, 0, 0, 0});
  ASSERT_TRUE(ReadOk(d, f, [&](const OperatorFrame&) { return d.Gesture() == 15; }));
  // half-bent middle finger: between the thresholds, no gesture
  emu.SetFingers({0, 0, 128, 0, 0});
  ASSERT_TRUE(ReadOk(d, f, [&](const OperatorFrame&) { return d.Gesture() == -1; }));
  EXPECT_NEAR(f.glove_right[2], 128.0 / 255, 1e-12);
}

TEST(Glove5dt, AllSixteenGestures) {
  for (int g = 0; g < 16; ++g) {
    std::array<double, 5> flex{0.5, 1, 1, 1, 1};  // the thumb does not count
    for (int f = 0; f < 4; ++f)
      if (g >> f & 1) flex[f + 1] = 0;
    EXPECT_EQ(GloveGesture(flex, 0.3, 0.7), g);
  }
}

TEST(Glove5dt, Dg5PollModeAsksForEachReport) {
  Pty pty;
  Dg5Emulator emu(pty.Master(), false);
  emu.SetFingers({10, 20, 30, 40, 50});
  GloveConfig c = Dg5Config(pty.SlavePath());
  c.right_hand = false;
  c.poll = true;
  Glove5dtDriver d(c, nullptr);
  d.Start();
  OperatorFrame f;
  ASSERT_TRUE(ReadOk(d, f));
  EXPECT_NEAR(f.glove_left[4], 50.0 / 255, 1e-12);
  EXPECT_EQ(emu.Log().substr(0, 3), "AGC");
  EXPECT_EQ(emu.Log().find('D'), std::string::npos);
}

TEST(Glove5dt, WrongHandAndSilentPortAreClearErrors) {
  {
    Pty pty;
    Dg5Emulator emu(pty.Master(), false);
    Glove5dtDriver d(Dg5Config(pty.SlavePath()), nullptr);
    try {
      d.Start();
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("left-hand glove"), std::string::npos) << e.what();
    }
  }
  Pty pty;
  GloveConfig c = Dg5Config(pty.SlavePath());
  c.reply_timeout_s = 0.1;
  Glove5dtDriver d(c, nullptr);
  try {
    d.Start();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no answer to 'A'"), std::string::npos) << e.what();
  }
}

TEST(Glove5dt, GarbageBadChecksumsSilenceAndHangup) {
  Pty pty;
  auto emu = std::make_unique<Dg5Emulator>(pty.Master(), true);
  emu->SetFingers({0, 0, 0, 0, 0});
  EventLog events;
  Glove5dtDriver d(Dg5Config(pty.SlavePath()), &events);
  d.Start();
  OperatorFrame f;
  ASSERT_TRUE(ReadOk(d, f));
  std::string bad = Dg5Report({1, 2, 3, 4, 5});
  bad[8] ^= 0x5A;  // checksum broken
  emu->Inject("\x01\x02garbage\x80\x80" + bad + Dg5Report({9, 9, 9, 9, 9}).substr(0, 5));
  ASSERT_TRUE(WaitFor(kWait, [&] { d.Read(0, f); return d.Counters().garbage_bytes >= 9 && d.Counters().samples > 20; }));
  emu->SetFingers({255, 255, 255, 255, 255});
  ASSERT_TRUE(ReadOk(d, f, [](const OperatorFrame& fr) { return fr.glove_right[0] == 1.0; }));
  EXPECT_GE(d.Counters().resyncs, 1u);
  for (double g : f.glove_right) EXPECT_EQ(g, 1.0);  // no value from the broken report leaked
  emu->Mute(true);
  ASSERT_TRUE(WaitFor(kWait, [&] { return d.Read(0, f) == DeviceStatus::kFault; }));
  EXPECT_EQ(events.Count("device_timeout"), 1u);
  emu->Mute(false);
  ASSERT_TRUE(ReadOk(d, f));
  emu.reset();
  pty.Close();
  ASSERT_TRUE(WaitFor(kWait, [&] { return d.Read(0, f) == DeviceStatus::kFault && d.Counters().disconnects >= 1; }));
  EXPECT_EQ(events.Count("device_lost"), 1u);
}

TEST(Glove5dt, Dg16PacketsThroughAPty) {
  Pty pty;
  GloveConfig c = Dg5Config(pty.SlavePath());
  c.model = GloveModel::kDataGlove16;
  Glove5dtDriver d(c, nullptr);
  d.Start();
  std::array<uint16_t, 16> v{};
  v[3] = 4095;   // index MCP closed, PIP open: the finger counts as closed
  v[6] = 2048;
  v[7] = 1024;   // middle: the larger knuckle
  std::string bad = Dg16Packet(v);
  bad[34] ^= 1;
  std::array<uint16_t, 16> over = v;
  over[0] = 5000;  // beyond 12 bits
  const std::string bytes = "xx" + bad + Dg16Packet(over) + Dg16Packet(v);
  ASSERT_TRUE(test::WriteAll(pty.Master(), bytes.data(), bytes.size()));
  OperatorFrame f;
  ASSERT_TRUE(ReadOk(d, f));
  EXPECT_EQ(f.glove_right[1], 1.0);
  EXPECT_NEAR(f.glove_right[2], 2048.0 / 4095, 1e-12);
  EXPECT_EQ(f.glove_right[0], 0.0);
  EXPECT_EQ(d.Counters().rejected, 2u);
  EXPECT_EQ(d.Counters().garbage_bytes, 2u);
}

TEST(Glove5dt, UltraHidReportsFromAFifoWithAPerUserCalibration) {
  TempDir dir;
  const std::string fifo = dir / "hidraw0";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string cal = dir / "ana-5dt-ultra-right.csv";
  // first session: calibrating (every finger opened and closed), saved at the end
  {
    GloveConfig c = Dg5Config(fifo);
    c.model = GloveModel::kUltra;
    c.calibration_file = cal;
    c.calibrate = true;
    EventLog events;
    Glove5dtDriver d(c, &events);
    d.Start();
    const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    ASSERT_GE(w, 0);
    std::array<int16_t, 16> open{}, closed{};
    for (int i = 0; i < 16; ++i) open[i] = static_cast<int16_t>(400 + i), closed[i] = static_cast<int16_t>(3600 - i);
    const std::string two = UltraReport(open) + UltraReport(closed);
    ASSERT_TRUE(test::WriteAll(w, two.data(), two.size()));
    OperatorFrame f;
    ASSERT_TRUE(WaitFor(kWait, [&] { d.Read(0, f); return d.Counters().samples == 2; }));
    EXPECT_EQ(d.Gesture(), 0);  // the last report was the closed hand
    d.End(1.0);
    EXPECT_EQ(events.Count("calibration_saved"), 1u);
    ::close(w);
  }
  const GloveCalibration c = ReadGloveCalibration(cal);
  ASSERT_EQ(c.sensors, 16);
  EXPECT_EQ(c.open[3], 403 / 4096.0);
  EXPECT_EQ(c.closed[3], 3597 / 4096.0);
  // second session: the saved calibration scales the raw values
  GloveConfig cfg = Dg5Config(fifo);
  cfg.model = GloveModel::kUltra;
  cfg.calibration_file = cal;
  Glove5dtDriver d(cfg, nullptr);
  d.Start();
  const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
  ASSERT_GE(w, 0);
  std::array<int16_t, 16> v{};
  for (int i = 0; i < 16; ++i) v[i] = static_cast<int16_t>(400 + i);
  v[3] = static_cast<int16_t>((403 + 3597) / 2);  // the index half closed
  std::array<int16_t, 16> neg = v;
  neg[5] = -7;  // not a 12-bit sensor value
  const std::string bytes = UltraReport(neg) + UltraReport(v);
  ASSERT_TRUE(test::WriteAll(w, bytes.data(), bytes.size()));
  OperatorFrame f;
  ASSERT_TRUE(ReadOk(d, f));
  EXPECT_NEAR(f.glove_right[1], 0.5, 1e-12);
  EXPECT_EQ(f.glove_right[0], 0.0);
  EXPECT_EQ(d.Counters().rejected, 1u);
  ::close(w);
  // the writer went away: end of file is a lost device
  ASSERT_TRUE(WaitFor(kWait, [&] { return d.Read(0, f) == DeviceStatus::kFault; }));
  EXPECT_GE(d.Counters().disconnects, 1u);
}

TEST(Glove5dt, CalibrationFileErrorsNameTheLine) {
  TempDir dir;
  const std::string p = dir / "bad.csv";
  std::ofstream(p) << "# teletwin glove calibration v1\nsensor,open,closed\n0,1,200\n1,nan,3\n";
  try {
    ReadGloveCalibration(p);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":4:"), std::string::npos) << e.what();
  }
  GloveConfig c = Dg5Config("/dev/null");
  c.calibration_file = dir / "missing.csv";
  EXPECT_THROW(Glove5dtDriver(c, nullptr), std::runtime_error);
}

// random bytes never crash a decoder, and every byte is accounted for
TEST(GloveDecoder, RandomBytes) {
  Rng rng(14, "glove_random_bytes");
  for (int trial = 0; trial < 300; ++trial) {
    const GloveModel m = static_cast<GloveModel>(trial % 3);
    GloveDecoder dec(m);
    DriverCounters c;
    std::string noise(rng.Below(400), '\0');
    for (char& ch : noise) ch = static_cast<char>(rng.Below(256));
    dec.Feed(reinterpret_cast<const uint8_t*>(noise.data()), noise.size(), c, [&](const GloveReport& r) {
      for (int i = 0; i < r.sensors; ++i) EXPECT_TRUE(std::isfinite(r.raw[i]));
    });
    EXPECT_LE(c.garbage_bytes, noise.size());
  }
}

}  // namespace
}  // namespace teletwin
