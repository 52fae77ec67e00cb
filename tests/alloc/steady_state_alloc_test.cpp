// Hot paths allocate nothing after start-up: once a trial has run a while, a thousand ticks of
// the loop (twin controller, link with delay and jitter, commander, trajectory log) make no heap
// allocation. This executable replaces the global operator new to count.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <filesystem>

#include "scenario/trial.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// an empty function a debugger can stop in (gdb: break AllocationHook, then bt)
extern "C" __attribute__((noinline)) void AllocationHook() { asm volatile(""); }

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    AllocationHook();  // break here in a debugger to see where a counted allocation comes from
  }
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace teletwin {
namespace {

long AllocationsOverTicks(Trial& trial, int ticks) {
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < ticks; ++i) trial.Loop().Step();
  g_counting = false;
  return g_allocations.load();
}

TEST(SteadyState, LoopWithLinkAndCommanderAllocatesNothing) {
  unsetenv("TELETWIN_DATA_DIR");
  // streaming and point-to-point controller, a jittery link, waypoints that keep the arm moving
  for (const char* mode : {"controller.mode=point_to_point", "controller.mode=stream"}) {
    Trial trial(LoadScenario(DataPath("scenarios/smoke_ur5.yaml"),
                             {mode, "link.delay_s=0.02", "link.jitter_s=0.005", "duration_s=60", "plugins.0.dwell_s=100"}));
    // start-up: the first second sizes every buffer
    for (int i = 0; i < 1000; ++i) trial.Loop().Step();
    EXPECT_EQ(AllocationsOverTicks(trial, 1000), 0) << mode;
  }
}

TEST(SteadyState, SeedPluginsAllocateNothingButEvents) {
  unsetenv("TELETWIN_DATA_DIR");
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "alloc_replay";
  // seed 003's VR teleoperation with its simulated operator, mid-task
  {
    Trial trial(LoadScenario(DataPath("scenarios/vr_pick_place_a.yaml")));
    for (int i = 0; i < 3000; ++i) trial.Loop().Step();
    EXPECT_EQ(AllocationsOverTicks(trial, 4000), 0) << "vr_pick_place_a";
  }
  // seed 000's VMS: the simulated human plans its reaches with containers (it stands in for a
  // person, not for control code), so the VMS runs here from its recorded operator stream
  {
    Trial human(LoadScenario(DataPath("scenarios/vms_1-4.yaml")));
    const TrialResult r = human.Run();
    ASSERT_TRUE(r.success) << r.failure;
    WriteOutputs(human, r, dir.string());
  }
  Trial trial(LoadScenario(DataPath("scenarios/vms_1-4.yaml"),
                           {"operator={model: replay, file: " + (dir / "operator.csv").string() + "}"}));
  for (int i = 0; i < 3000; ++i) trial.Loop().Step();
  // recording an event (a grasp starting, say) builds its strings: the one allowed allocation,
  // at most kind + source + detail + the list's growth per event
  const size_t events_before = trial.Events().Total();
  const long n = AllocationsOverTicks(trial, 20000);  // 7.1 s: reaches, grasps and releases
  const long events = static_cast<long>(trial.Events().Total() - events_before);
  EXPECT_GT(events, 0);  // the window saw the hands act
  EXPECT_LE(n, 4 * events) << n << " allocations for " << events << " events";
}

TEST(SteadyState, TheCounterSeesAllocations) {
  // the check above can fail: an allocation in the counted window is counted
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 1);
}

}  // namespace
}  // namespace teletwin
