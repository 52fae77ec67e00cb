// The FASTRAK driver against an emulated FASTRAK on a pseudo-terminal: the set-up sequence byte
// for byte, binary and ASCII records to SI in the tracker frame, garbage, truncated records, NaN,
// out-of-range values, a silent device, a hangup and a replug, a flood; and the decoder alone.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/random.h"
#include "devices/drivers/fastrak.h"
#include "tests/devices/device_test_support.h"
#include "tests/devices/fastrak_emulator.h"

namespace teletwin {
namespace {

using test::FastrakEmulator;
using test::kWait;
using test::Pty;
using test::TempDir;
using test::WaitFor;

constexpr double kInch = 0.0254;
constexpr double kFloatTol = 1e-6;   // float32 positions, in metres
constexpr double kAsciiTol = 0.006 * kInch;  // %7.2f: half a hundredth of an inch

FastrakConfig Config(const std::string& device, FastrakFormat format = FastrakFormat::kBinary) {
  FastrakConfig c;
  c.device = device;
  c.format = format;
  c.station_point = {static_cast<int>(Tracked::kRightHand), -1, -1, -1};
  c.reply_timeout_s = 1.0;
  c.timing.timeout_s = 0.2;
  c.timing.reconnect_s = 0.05;
  return c;
}

// reads until a frame passes `ok` (bounded)
bool ReadUntil(FastrakDriver& d, OperatorFrame& f, const std::function<bool(DeviceStatus, const OperatorFrame&)>& ok) {
  double t = 0;
  return WaitFor(kWait, [&] {
    const DeviceStatus s = d.Read(t += 0.001, f);
    return ok(s, f);
  });
}

TEST(Fastrak, SetupSequenceByteForByteThenBinaryRecordsInMetres) {
  TempDir dir;
  Pty pty;
  FastrakEmulator emu(pty.Master(), 0x3);
  emu.SetPose(1, Vec3(10, -5, 3.25), Vec3(30, 10, -20));
  emu.SetPose(2, Vec3(-12.5, 7, 1), Vec3(0, 0, 90));
  EventLog events;
  FastrakConfig c = Config(pty.SlavePath());
  c.station_point[1] = static_cast<int>(Tracked::kLeftHand);
  FastrakDriver d(c, &events);
  d.Start();
  // stop, status, station states, then units, output lists, binary, continuous
  EXPECT_EQ(d.SetupCommands(), "UO1,2,11,0\rO2,2,11,0\rfC");
  ASSERT_TRUE(WaitFor(kWait, [&] { return emu.Continuous(); }));
  EXPECT_EQ(emu.Log(), "cSl1\rl2\rUO1,2,11,0\rO2,2,11,0\rfC");
  // the 32-byte record
  EXPECT_EQ(emu.Record(1).size(), kFastrakBinaryRecordBytes);

  OperatorFrame f;
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame& fr) {
    return s == DeviceStatus::kOk && fr.Valid(Tracked::kRightHand) && fr.Valid(Tracked::kLeftHand);
  }));
  const Pose& R = f.Point(Tracked::kRightHand);
  EXPECT_NEAR(R.translation().x(), 10 * kInch, kFloatTol);
  EXPECT_NEAR(R.translation().y(), -5 * kInch, kFloatTol);
  EXPECT_NEAR(R.translation().z(), 3.25 * kInch, kFloatTol);
  const Quat q_expected = FastrakEulerToQuat(30, 10, -20);
  EXPECT_LT(Quat(R.linear()).angularDistance(q_expected), 1e-6);
  const Pose& L = f.Point(Tracked::kLeftHand);
  EXPECT_NEAR(L.translation().x(), -12.5 * kInch, kFloatTol);
  // roll 90 deg: the station's y axis along the tracker's z
  EXPECT_NEAR((L.linear() * Vec3::UnitY()).z(), 1.0, 1e-6);
  EXPECT_FALSE(f.Valid(Tracked::kHead));
  EXPECT_EQ(d.Counters().garbage_bytes, 0u);
  EXPECT_EQ(d.Counters().rejected, 0u);
  EXPECT_LT(d.SampleAgeS(), 0.2);
  std::map<std::string, double> m;
  d.ReportMetrics(m);
  EXPECT_GT(m.at("operator.samples"), 1);
  EXPECT_EQ(events.Total(), 0u);
}

TEST(Fastrak, AsciiRecordsWithEulerAngles) {
  Pty pty;
  FastrakEmulator emu(pty.Master(), 0x1);
  emu.SetPose(1, Vec3(1.5, -2.25, 30.5), Vec3(-45, 20, 170));
  FastrakConfig c = Config(pty.SlavePath(), FastrakFormat::kAscii);
  c.station_point = {static_cast<int>(Tracked::kHead), -1, -1, -1};
  FastrakDriver d(c, nullptr);
  d.Start();
  ASSERT_TRUE(WaitFor(kWait, [&] { return emu.Continuous(); }));
  EXPECT_EQ(emu.Log(), "cSl1\rUO1,2,4,1\rFC");
  EXPECT_EQ(emu.Record(1).size(), kFastrakAsciiRecordBytes);
  OperatorFrame f;
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame& fr) { return s == DeviceStatus::kOk && fr.Valid(Tracked::kHead); }));
  const Pose& H = f.Point(Tracked::kHead);
  EXPECT_NEAR(H.translation().x(), 1.5 * kInch, kAsciiTol);
  EXPECT_NEAR(H.translation().y(), -2.25 * kInch, kAsciiTol);
  EXPECT_NEAR(H.translation().z(), 30.5 * kInch, kAsciiTol);
  EXPECT_LT(Quat(H.linear()).angularDistance(FastrakEulerToQuat(-45, 20, 170)), 1e-9);
}

TEST(Fastrak, CentimetresWhenAsked) {
  Pty pty;
  FastrakEmulator emu(pty.Master(), 0x1);
  emu.SetPose(1, Vec3(50, 0, -20), Vec3::Zero());
  FastrakConfig c = Config(pty.SlavePath());
  c.centimetres = true;
  FastrakDriver d(c, nullptr);
  d.Start();
  OperatorFrame f;
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame& fr) { return s == DeviceStatus::kOk; }));
  EXPECT_NEAR(f.Point(Tracked::kRightHand).translation().x(), 0.50, kFloatTol);
  EXPECT_EQ(emu.Log().substr(0, 6), "cSl1\ru");
}

TEST(Fastrak, GarbageTruncatedRecordsAndNanAreSkippedAndCounted) {
  Pty pty;
  FastrakEmulator emu(pty.Master(), 0x1);
  emu.SetPose(1, Vec3(4, 5, 6), Vec3::Zero());
  FastrakDriver d(Config(pty.SlavePath()), nullptr);
  d.Start();
  OperatorFrame f;
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame&) { return s == DeviceStatus::kOk; }));
  // line noise, a record cut short, a record with NaN, a position far out of range
  emu.Inject(std::string("\xff\x13 noise 0 9\x00", 13));  // the 13 bytes, their NUL included (ASan found 15)
  emu.Inject(emu.Record(1).substr(0, 20));
  ASSERT_TRUE(WaitFor(kWait, [&] { d.Read(0, f); return d.Counters().garbage_bytes > 20; }));
  emu.NextNan(1);
  ASSERT_TRUE(WaitFor(kWait, [&] { d.Read(0, f); return d.Counters().rejected >= 1; }));
  emu.SetPose(1, Vec3(4000, 5, 6), Vec3::Zero());
  ASSERT_TRUE(WaitFor(kWait, [&] { d.Read(0, f); return d.Counters().rejected >= 3; }));
  emu.SetPose(1, Vec3(-4, 2, 1), Vec3::Zero());
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame& fr) {
    return s == DeviceStatus::kOk && std::abs(fr.Point(Tracked::kRightHand).translation().x() + 4 * kInch) < kFloatTol;
  }));
  EXPECT_GE(d.Counters().resyncs, 1u);
  EXPECT_TRUE(f.Point(Tracked::kRightHand).translation().allFinite());
  EXPECT_NEAR(f.Point(Tracked::kRightHand).translation().y(), 2 * kInch, kFloatTol);
}

TEST(Fastrak, SilentDeviceFaultsThenIsTakenUpAgain) {
  Pty pty;
  FastrakEmulator emu(pty.Master(), 0x1);
  EventLog events;
  FastrakDriver d(Config(pty.SlavePath()), &events);
  d.Start();
  OperatorFrame f;
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame&) { return s == DeviceStatus::kOk; }));
  emu.Mute(true);
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame&) { return s == DeviceStatus::kFault; }));
  EXPECT_GT(d.SampleAgeS(), 0.2);
  EXPECT_EQ(events.Count("device_timeout"), 1u);
  emu.Mute(false);
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame&) { return s == DeviceStatus::kOk; }));
  EXPECT_EQ(events.Count("device_recovered"), 1u);
  EXPECT_EQ(d.Counters().timeouts, 1u);
}

TEST(Fastrak, HangupIsAFaultAndTheRepluggedDeviceIsSetUpAgain) {
  TempDir dir;
  const std::string link = dir / "fastrak";
  auto pty = std::make_unique<Pty>();
  pty->LinkAs(link);
  auto emu = std::make_unique<FastrakEmulator>(pty->Master(), 0x1);
  emu->SetPose(1, Vec3(1, 1, 1), Vec3::Zero());
  EventLog events;
  FastrakDriver d(Config(link), &events);
  d.Start();
  OperatorFrame f;
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame&) { return s == DeviceStatus::kOk; }));
  // unplugged: the master side goes away
  emu->Stop();
  pty->Close();
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame&) { return s == DeviceStatus::kFault; }));
  EXPECT_EQ(d.Counters().disconnects, 1u);
  EXPECT_EQ(events.Count("device_lost"), 1u);
  // plugged in again (a new pty behind the same name): the driver reopens it and sends the
  // set-up without waiting for replies
  Pty pty2;
  pty2.LinkAs(link);
  FastrakEmulator emu2(pty2.Master(), 0x1);
  emu2.SetPose(1, Vec3(2, 3, 4), Vec3::Zero());
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame& fr) {
    return s == DeviceStatus::kOk && std::abs(fr.Point(Tracked::kRightHand).translation().x() - 2 * kInch) < kFloatTol;
  }));
  EXPECT_EQ(d.Counters().reconnects, 1u);
  EXPECT_EQ(emu2.Log(), "UO1,2,11,0\rfC");
  EXPECT_EQ(events.Count("device_reconnected"), 1u);
}

TEST(Fastrak, AStationThatStopsIsInvalidWhileTheOthersReport) {
  Pty pty;
  FastrakEmulator emu(pty.Master(), 0x3);
  FastrakConfig c = Config(pty.SlavePath());
  c.station_point[1] = static_cast<int>(Tracked::kLeftHand);
  EventLog events;
  FastrakDriver d(c, &events);
  d.Start();
  OperatorFrame f;
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame& fr) { return s == DeviceStatus::kOk && fr.Valid(Tracked::kLeftHand); }));
  emu.MuteStation(2, true);
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame& fr) { return s == DeviceStatus::kOk && !fr.Valid(Tracked::kLeftHand); }));
  EXPECT_TRUE(f.Valid(Tracked::kRightHand));
  EXPECT_EQ(events.Count("station_lost"), 1u);
  emu.MuteStation(2, false);
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame& fr) { return s == DeviceStatus::kOk && fr.Valid(Tracked::kLeftHand); }));
  EXPECT_EQ(d.Counters().timeouts, 0u);
  EXPECT_EQ(events.Count("station_tracked"), 1u);
}

TEST(Fastrak, FloodIsDrainedInBoundedReadsKeepingTheLatest) {
  Pty pty;
  FastrakEmulator emu(pty.Master(), 0x1, 5000);
  FastrakConfig c = Config(pty.SlavePath());
  c.timing.max_bytes_per_read = 2048;
  FastrakDriver d(c, nullptr);
  d.Start();
  OperatorFrame f;
  ASSERT_TRUE(ReadUntil(d, f, [](DeviceStatus s, const OperatorFrame&) { return s == DeviceStatus::kOk; }));
  // let a backlog of several read bounds build up (waiting for the emulator's bytes, not for a
  // fixed time, so a loaded machine only makes it slower), then one Read takes at most the bound
  const uint64_t sent_at_ok = emu.BytesSent();
  ASSERT_TRUE(WaitFor(5.0, [&] { return emu.BytesSent() - sent_at_ok >= 4 * 2048u; }))
      << "the emulator wrote " << emu.BytesSent() - sent_at_ok << " bytes in 5 s";
  const uint64_t before = d.Counters().bytes;
  d.Read(1, f);
  EXPECT_LE(d.Counters().bytes - before, 2048u + 4096u);
  EXPECT_GE(d.Counters().read_limit_hits, 1u);
  EXPECT_EQ(d.Counters().garbage_bytes, 0u);
}

TEST(Fastrak, SetupErrorsNameTheDeviceAndTheProblem) {
  // no such port
  {
    FastrakDriver d(Config("/nonexistent/ttyUSB9"), nullptr);
    try {
      d.Start();
      FAIL() << "opened a missing port";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("/nonexistent/ttyUSB9"), std::string::npos) << e.what();
    }
  }
  // a port with nothing behind it
  {
    Pty pty;
    FastrakConfig c = Config(pty.SlavePath());
    c.reply_timeout_s = 0.2;
    FastrakDriver d(c, nullptr);
    try {
      d.Start();
      FAIL() << "set up a silent port";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("no answer to the status request"), std::string::npos) << e.what();
    }
  }
  // station 2 mapped but not plugged in
  {
    Pty pty;
    FastrakEmulator emu(pty.Master(), 0x1);
    FastrakConfig c = Config(pty.SlavePath());
    c.station_point[1] = static_cast<int>(Tracked::kLeftHand);
    FastrakDriver d(c, nullptr);
    try {
      d.Start();
      FAIL() << "accepted an inactive station";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("station 2 is not active"), std::string::npos) << e.what();
    }
  }
  // bad configuration
  EXPECT_THROW(FastrakDriver(Config(""), nullptr), std::invalid_argument);
  FastrakConfig c = Config("/dev/null");
  c.baud = 12345;
  EXPECT_THROW(FastrakDriver(c, nullptr), std::invalid_argument);
}

// the decoder alone: records split at every byte boundary decode the same; random bytes never
// crash it and every byte is accounted for
TEST(FastrakDecoder, SplitRecordsAndRandomBytes) {
  Pty pty;
  FastrakEmulator emu(pty.Master(), 0x3);
  emu.Stop();
  emu.SetPose(2, Vec3(1, 2, 3), Vec3(10, 20, 30));
  const std::string rec = [&] {
    // the emulator's record layout needs an output list: build one by hand (2,11,0)
    std::string r = "02 ";
    const Quat q = FastrakEulerToQuat(10, 20, 30);
    const float v[7] = {1, 2, 3, static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())};
    r.append(reinterpret_cast<const char*>(v), sizeof(v));
    return r + " ";
  }();
  ASSERT_EQ(rec.size(), kFastrakBinaryRecordBytes);
  for (size_t cut = 0; cut <= rec.size(); ++cut) {
    FastrakDecoder dec(FastrakFormat::kBinary, 0x3);
    DriverCounters c;
    int got = 0;
    const std::string two = rec + rec;
    dec.Feed(reinterpret_cast<const uint8_t*>(two.data()), cut, c, [&](const FastrakRecord&) { ++got; });
    dec.Feed(reinterpret_cast<const uint8_t*>(two.data()) + cut, two.size() - cut, c, [&](const FastrakRecord& r) {
      ++got;
      EXPECT_EQ(r.station, 2);
      EXPECT_NEAR(r.p_Tracker_units.z(), 3.0, 1e-6);
    });
    EXPECT_EQ(got, 2) << "cut at " << cut;
    EXPECT_EQ(c.garbage_bytes, 0u);
  }
  // seeded random bytes, then a good record: the good record is still found
  Rng rng(14, "fastrak_random_bytes");
  for (int trial = 0; trial < 200; ++trial) {
    FastrakDecoder dec(trial % 2 ? FastrakFormat::kBinary : FastrakFormat::kAscii, 0xF);
    DriverCounters c;
    std::string noise(static_cast<size_t>(rng.Below(301)), '\0');
    for (char& ch : noise) ch = static_cast<char>(rng.Below(256));
    int got = 0;
    dec.Feed(reinterpret_cast<const uint8_t*>(noise.data()), noise.size(), c, [&](const FastrakRecord& r) {
      ++got;
      EXPECT_TRUE(r.p_Tracker_units.allFinite());
    });
    EXPECT_LE(c.garbage_bytes, noise.size());
    if (trial % 2) {
      // after the noise, records come through again (at most one more is lost to the framing)
      const std::string three = rec + rec + rec;
      int good = 0;
      dec.Feed(reinterpret_cast<const uint8_t*>(three.data()), three.size(), c, [&](const FastrakRecord& r) {
        if (r.station == 2 && std::abs(r.p_Tracker_units.x() - 1) < 1e-6) ++good;
      });
      EXPECT_GE(good, 2) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace teletwin
