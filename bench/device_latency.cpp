// Latency from a device sample arriving at the driver's descriptor to the frame being available
// to a plugin (Read returns it), and on to the robot command leaving the commander side (the
// `*ToCommand` benchmarks, below), per device kind, as percentiles over kSamples samples: FASTRAK
// binary records through a pty, Data Glove 5 reports through a pty, Ultra HID reports through a
// pipe, evdev input_event records through a pipe, keyboard keys through a pty. The loop polls
// Read as fast as it can (an unpaced loop). The baseline measured in the same run is the bare
// transit of the same bytes through the same kind of descriptor (write, then read() until they
// are there); `x_transit` is the driver's median over the baseline's median.
#include <benchmark/benchmark.h>
#include <linux/input.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include <atomic>
#include <fstream>

#include "core/random.h"
#include "devices/drivers/evdev_joystick.h"
#include "robots/linked_robot_port.h"
#include "scenario/registry.h"
#include "scenario/trial.h"
#include "devices/drivers/fastrak.h"
#include "devices/drivers/glove_5dt.h"
#include "devices/drivers/keyboard.h"
#include "tests/devices/device_test_support.h"
#include "tests/devices/fastrak_emulator.h"

using namespace teletwin;

namespace {

constexpr int kSamples = 2000;
using Clock = std::chrono::steady_clock;

struct Percentiles {
  double p50, p90, p99, max;
};
Percentiles Of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[static_cast<size_t>(q * (v.size() - 1))]; };
  return {at(0.5), at(0.9), at(0.99), v.back()};
}
void Report(benchmark::State& state, const Percentiles& p, double baseline_p50) {
  state.counters["p50_us"] = p.p50 * 1e6;
  state.counters["p90_us"] = p.p90 * 1e6;
  state.counters["p99_us"] = p.p99 * 1e6;
  state.counters["max_us"] = p.max * 1e6;
  if (baseline_p50 > 0) state.counters["x_transit"] = p.p50 / baseline_p50;
}

// writes `bytes(i)` to `fd` and polls `arrived(i)` until it is true; the time between, per sample
template <typename Bytes, typename Arrived>
std::vector<double> Measure(int fd, Bytes bytes, Arrived arrived) {
  std::vector<double> out;
  out.reserve(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const std::string b = bytes(i);
    const auto t0 = Clock::now();
    test::WriteAll(fd, b.data(), b.size());
    const auto limit = t0 + std::chrono::seconds(1);
    while (!arrived(i) && Clock::now() < limit) {
    }
    out.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return out;
}

// the bare transit through a pty or a pipe: write, read() until the bytes are there
double Transit(bool pty, size_t record_bytes) {
  int w = -1, r = -1;
  test::Pty p;
  int pipefd[2] = {-1, -1};
  if (pty) {
    w = p.Master();
    r = ::open(p.SlavePath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  } else {
    ::pipe(pipefd);
    r = pipefd[0], w = pipefd[1];
    ::fcntl(r, F_SETFL, O_NONBLOCK);
  }
  const std::string rec(record_bytes, 'x');
  char buf[4096];
  size_t got = 0;
  const auto v = Measure(w, [&](int) { return rec; }, [&](int i) {
    const ssize_t n = ::read(r, buf, sizeof(buf));
    if (n > 0) got += static_cast<size_t>(n);
    return got >= (static_cast<size_t>(i) + 1) * record_bytes;
  });
  ::close(r);
  if (!pty) ::close(w);
  return Of(v).p50;
}

double g_pty_transit = 0, g_pipe_transit = 0;

void BM_TransitPty(benchmark::State& state) {
  for (auto _ : state) g_pty_transit = Transit(true, 32);
  state.counters["p50_us"] = g_pty_transit * 1e6;
}
BENCHMARK(BM_TransitPty)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_TransitPipe(benchmark::State& state) {
  for (auto _ : state) g_pipe_transit = Transit(false, 64);
  state.counters["p50_us"] = g_pipe_transit * 1e6;
}
BENCHMARK(BM_TransitPipe)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_Fastrak(benchmark::State& state) {
  for (auto _ : state) {
    test::Pty pty;
    test::FastrakEmulator emu(pty.Master(), 0x1);
    FastrakConfig c;
    c.device = pty.SlavePath();
    c.station_point = {static_cast<int>(Tracked::kRightHand), -1, -1, -1};
    c.timing.timeout_s = 5;
    FastrakDriver d(c, nullptr);
    d.Start();
    emu.Mute(true);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    OperatorFrame f;
    d.Read(0, f);
    const auto v = Measure(pty.Master(), [&](int i) {
      std::string r = "01 ";
      const float x[7] = {static_cast<float>(i % 150 + 1), 0, 0, 1, 0, 0, 0};  // within the 200 in range
      r.append(reinterpret_cast<const char*>(x), sizeof(x));
      return r + " ";
    }, [&](int i) {
      d.Read(0, f);
      return std::abs(f.Point(Tracked::kRightHand).translation().x() - (i % 150 + 1) * 0.0254) < 1e-6;
    });
    Report(state, Of(v), g_pty_transit);
  }
}
BENCHMARK(BM_Fastrak)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_DataGlove5(benchmark::State& state) {
  for (auto _ : state) {
    test::Pty pty;
    // answers the set-up: A -> 0x55, G -> 32 bytes (right hand)
    std::thread setup([&] {
      std::string got;
      test::WaitFor(3, [&] {
        char c;
        while (::read(pty.Master(), &c, 1) == 1) {
          got += c;
          if (c == 'A') test::WriteAll(pty.Master(), "\x55", 1);
          if (c == 'G') {
            std::string info(32, '\0');
            info[4] = 1;
            test::WriteAll(pty.Master(), info.data(), info.size());
          }
        }
        return got.find('D') != std::string::npos;
      });
    });
    GloveConfig c;
    c.device = pty.SlavePath();
    c.timing.timeout_s = 5;
    Glove5dtDriver d(c, nullptr);
    d.Start();
    setup.join();
    OperatorFrame f;
    const auto v = Measure(pty.Master(), [&](int i) {
      uint8_t r[9] = {0x80, static_cast<uint8_t>(i % 256), 0, 0, 0, 0, 0, 0, 0};
      r[8] = Dg5Checksum(r);
      return std::string(reinterpret_cast<char*>(r), 9);
    }, [&](int i) {
      const uint64_t n = d.Counters().samples;
      d.Read(0, f);
      return d.Counters().samples > n || d.Counters().samples >= static_cast<uint64_t>(i + 1);
    });
    Report(state, Of(v), g_pty_transit);
  }
}
BENCHMARK(BM_DataGlove5)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_UltraHid(benchmark::State& state) {
  for (auto _ : state) {
    test::TempDir dir;
    const std::string fifo = dir / "hidraw";
    mkfifo(fifo.c_str(), 0600);
    GloveConfig c;
    c.model = GloveModel::kUltra;
    c.device = fifo;
    c.timing.timeout_s = 5;
    Glove5dtDriver d(c, nullptr);
    d.Start();
    const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    OperatorFrame f;
    const auto v = Measure(w, [&](int i) {
      std::string r(64, '\0');
      r[1] = static_cast<char>(i % 256);
      return r;
    }, [&](int i) {
      d.Read(0, f);
      return d.Counters().samples >= static_cast<uint64_t>(i + 1);
    });
    ::close(w);
    Report(state, Of(v), g_pipe_transit);
  }
}
BENCHMARK(BM_UltraHid)->Iterations(1)->Unit(benchmark::kMillisecond);

class FixedAbs : public AbsInfoSource {
 public:
  std::optional<AbsRange> Range(int, uint16_t code) override {
    if (code > 1) return std::nullopt;
    return AbsRange{0, -32768, 32767, 0, 0, 0};
  }
};

void BM_Evdev(benchmark::State& state) {
  for (auto _ : state) {
    test::TempDir dir;
    const std::string fifo = dir / "event";
    mkfifo(fifo.c_str(), 0600);
    EvdevConfig c;
    c.device = fifo;
    EvdevJoystick d(c, std::make_unique<FixedAbs>(), nullptr);
    d.Start();
    const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    OperatorFrame f;
    const auto v = Measure(w, [&](int i) {
      input_event e[2]{};
      e[0].type = EV_ABS, e[0].code = ABS_X, e[0].value = (i % 2) ? 32767 : -32768;
      e[1].type = EV_SYN, e[1].code = SYN_REPORT;
      return std::string(reinterpret_cast<const char*>(e), sizeof(e));
    }, [&](int i) {
      d.Read(0, f);
      return d.Counters().samples >= static_cast<uint64_t>(i + 1);
    });
    ::close(w);
    Report(state, Of(v), g_pipe_transit);
  }
}
BENCHMARK(BM_Evdev)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_Keyboard(benchmark::State& state) {
  for (auto _ : state) {
    test::Pty pty;
    KeyboardConfig c;
    c.device = pty.SlavePath();
    c.toggle = true;
    KeyboardDriver d(c, nullptr);
    d.Start();
    OperatorFrame f;
    const auto v = Measure(pty.Master(), [&](int i) { return std::string(1, 'd'); }, [&](int i) {
      d.Read(0, f);
      // toggle: odd presses hold X+, even ones release it
      return ((f.buttons & kButtonJogXPlus) != 0) == (i % 2 == 0);
    });
    Report(state, Of(v), g_pty_transit);
  }
}
BENCHMARK(BM_Keyboard)->Iterations(1)->Unit(benchmark::kMillisecond);

// ---- to the robot command leaving
//
// A whole trial built from a scenario through the registry, as `teletwin run` builds it: the
// device's driver, the scenario's commanding plugin, the robot port, the loop paced by the clock
// at the robot cycle (a device driver implies --realtime), on this thread. A writer thread puts a
// sample into the device's descriptor at a random phase of the robot cycle (after a quiet spell
// of 3 cycles in which the plugin sent nothing) and `CommandProbe`, a plugin at the robot end's
// stage (it runs right after the port's Write, every tick), stamps the first command that then
// leaves through the commanders' port (LinkedRobotPort: the command goes onto the link there; a
// real robot's driver writes it to its socket in the same Write). The figure is what a person's
// hand waits for: the bytes' transit, the wait for the next robot cycle's operator Read, the
// plugin, the port. A command counts when it differs from the one before (another kind, another
// joint target): a plugin that streams its hold position every cycle (vms_jog) is measured at
// the first target the sample moved.

constexpr int kCommandSamples = 300;

class CommandProbe : public Plugin {
 public:
  explicit CommandProbe(const LinkedRobotPort* port) : port_(port) {}
  std::string Name() const override { return "command_probe"; }
  double PeriodS() const override { return 0; }
  PluginStatus Update(TickContext&) override {
    const size_t sent = port_->CommandsSent();
    if (sent != last_) {
      last_ = sent;
      const bool changed = Changed(port_->LastSent());
      prev_ = port_->LastSent();
      if (!changed) return stop_.load() ? PluginStatus::kStopped : PluginStatus::kContinue;
      sends_.fetch_add(1);
      const int64_t t0 = pending_ns_.exchange(0);
      if (t0 != 0) {
        const int64_t now = Clock::now().time_since_epoch().count();
        latency_ns_.store(now - t0);
      }
    }
    return stop_.load() ? PluginStatus::kStopped : PluginStatus::kContinue;
  }
  // the writer's side
  void Arm(Clock::time_point written) { pending_ns_.store(written.time_since_epoch().count()); }
  int64_t TakeLatencyNs() { return latency_ns_.exchange(-1); }
  uint64_t Sends() const { return sends_.load(); }
  void Stop() { stop_ = true; }

 private:
  bool Changed(const RobotCommand& c) const {
    const RobotCommand& p = prev_.Get();
    if (c.index() != p.index()) return true;
    if (const auto* j = std::get_if<JointServo>(&c)) return (j->q_rad - std::get<JointServo>(p).q_rad).cwiseAbs().maxCoeff() > 1e-12;
    if (const auto* j = std::get_if<JointMove>(&c)) return (j->q_rad - std::get<JointMove>(p).q_rad).cwiseAbs().maxCoeff() > 1e-12;
    return false;
  }
  const LinkedRobotPort* port_;
  RobotCommandSlot prev_;
  size_t last_ = 0;
  std::atomic<int64_t> pending_ns_{0}, latency_ns_{-1};
  std::atomic<uint64_t> sends_{0};
  std::atomic<bool> stop_{false};
};

// runs `trial` paced on this thread while the writer measures; fills `out` with latencies [s] and
// returns "" or why it could not measure
template <typename WriteRest, typename WriteActive>
std::string MeasureToCommand(Trial& trial, WriteRest rest, WriteActive active, std::vector<double>* out) {
  auto* link = dynamic_cast<LinkedRobotPort*>(&trial.Port());
  if (!link) return "the trial's port is not a LinkedRobotPort";
  CommandProbe probe(link);
  trial.Loop().Add(&probe, Stage::kRobotEnd);
  const double cycle_s = trial.Config().robot_cycle_s;
  std::string error;
  std::thread writer([&] {
    Rng rng(14, "device_latency");
    const auto cycles = [&](double n) { return std::chrono::duration<double>(n * cycle_s); };
    for (int i = 0; i < kCommandSamples && error.empty(); ++i) {
      rest();
      std::this_thread::sleep_for(cycles(3));
      // quiet: nothing left during the last cycle (the plugin sends on a change, not every cycle)
      const uint64_t before = probe.Sends();
      std::this_thread::sleep_for(cycles(1));
      if (probe.Sends() != before) {
        error = "the plugin's commands change every cycle at rest: no single command follows a sample";
        break;
      }
      std::this_thread::sleep_for(cycles(rng.Uniform(0, 1)));
      probe.TakeLatencyNs();
      const auto t0 = Clock::now();
      probe.Arm(t0);
      active(i);  // alternating directions, so the arm stays where it is on average
      int64_t ns = -1;
      for (const auto limit = t0 + std::chrono::seconds(1); ns < 0 && Clock::now() < limit;) {
        ns = probe.TakeLatencyNs();
        if (ns < 0) std::this_thread::sleep_for(std::chrono::microseconds(50));
      }
      if (ns < 0) error = "no command left within 1 s of sample " + std::to_string(i);
      else out->push_back(static_cast<double>(ns) * 1e-9);
    }
    probe.Stop();
  });
  while (trial.Loop().Step()) {
  }
  writer.join();
  return error;
}

std::string WriteScenario(const test::TempDir& dir, const std::string& text) {
  const std::string p = dir / "scenario.yaml";
  std::ofstream(p) << text;
  return p;
}

// a FIFO answers no EVIOCGABS: the benchmark's evdev driver takes its ranges from FixedAbs
void RegisterBenchEvdev() {
  static const bool once = [] {
    Registry::Instance().AddOperatorDriver("evdev_fifo", [](const OperatorDriverContext& oc) -> std::unique_ptr<OperatorDevice> {
      YamlMap op = OperatorParams(oc.scenario);
      EvdevConfig c;
      op.String("device", c.device);
      auto d = std::make_unique<EvdevJoystick>(c, std::make_unique<FixedAbs>(), &oc.events);
      d->Start();
      return d;
    }, "bench/device_latency.cpp");
    return true;
  }();
  (void)once;
}

void ReportCommand(benchmark::State& state, const std::vector<double>& v, double transit_p50, double cycle_s) {
  const Percentiles p = Of(v);
  Report(state, p, transit_p50);
  state.counters["cycle_ms"] = cycle_s * 1e3;
  state.counters["samples"] = static_cast<double>(v.size());
}

// evdev joystick (a pipe) -> cartesian_velocity -> UR5 (8 ms cycle): a full x deflection after rest
void BM_EvdevToCommand(benchmark::State& state) {
  RegisterBenchEvdev();
  for (auto _ : state) {
    test::TempDir dir;
    const std::string fifo = dir / "event";
    mkfifo(fifo.c_str(), 0600);
    const int keep = ::open(fifo.c_str(), O_RDWR | O_NONBLOCK);  // the FIFO has a writer from the start
    Trial trial(LoadScenario(WriteScenario(dir, "robot: ur5\nduration_s: 600\nexpect_termination: any\n"
                                                 "initial_q_deg: [0, -90, 90, -90, -90, 0]\n"
                                                 "operator: {driver: evdev_fifo, device: " + fifo + "}\n"
                                                 "plugins:\n  - type: cartesian_velocity\n")));
    const auto event = [&](int value) {
      input_event e[2]{};
      e[0].type = EV_ABS, e[0].code = ABS_X, e[0].value = value;
      e[1].type = EV_SYN, e[1].code = SYN_REPORT;
      test::WriteAll(keep, reinterpret_cast<const char*>(e), sizeof(e));
    };
    std::vector<double> v;
    const std::string why = MeasureToCommand(trial, [&] { event(0); }, [&](int i) { event(i % 2 ? -32768 : 32767); }, &v);
    ::close(keep);
    if (!why.empty()) {
      state.SkipWithError(why.c_str());
      return;
    }
    ReportCommand(state, v, g_pipe_transit, trial.Config().robot_cycle_s);
  }
}
BENCHMARK(BM_EvdevToCommand)->Iterations(1)->Unit(benchmark::kMillisecond);

// keyboard (a pty) -> vms_jog (seed 000's keyboard jog, case 1-5) -> RV-2A (7.1 ms cycle): a jog
// key toggled on after rest
void BM_KeyboardToCommand(benchmark::State& state) {
  for (auto _ : state) {
    test::Pty pty;
    Trial trial(LoadScenario(DataPath("scenarios/vms_1-5.yaml"),
                             {"duration_s=600", "expect_termination=any", "operator.driver=keyboard",
                              "operator.device=" + pty.SlavePath(), "operator.keys=toggle"}));
    std::vector<double> v;
    // toggle mode: 'd' holds X+ ('a' X-) until the next press; space releases everything
    const std::string why = MeasureToCommand(trial, [&] { test::WriteAll(pty.Master(), " ", 1); },
                                             [&](int i) { test::WriteAll(pty.Master(), i % 2 ? "a" : "d", 1); }, &v);
    if (!why.empty()) {
      state.SkipWithError(why.c_str());
      return;
    }
    ReportCommand(state, v, g_pty_transit, trial.Config().robot_cycle_s);
  }
}
BENCHMARK(BM_KeyboardToCommand)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
