// Hot paths allocate nothing after start-up: once a trial has run a while, a thousand ticks of
// the loop (twin controller, link with delay and jitter, commander, trajectory log) make no heap
// allocation. This executable counts two ways, separately:
//  - operator new (replaced here): std::string, std::vector, std::function, ...
//  - the C allocator (malloc, calloc, realloc, aligned_alloc, memalign, posix_memalign, defined
//    here and forwarding to glibc's __libc_* entry points, so every library of the process calls
//    these): Eigen's dynamic matrices (VecX, MatX and their temporaries allocate through
//    std::malloc) and MuJoCo.
// operator new allocates through __libc_malloc directly, so the two counts are disjoint.

#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "core/types.h"
#include "robots/linked_robot_port.h"
#include "scenario/trial.h"

extern "C" {
void* __libc_malloc(size_t n);
void* __libc_calloc(size_t count, size_t n);
void* __libc_realloc(void* p, size_t n);
void* __libc_memalign(size_t alignment, size_t n);
void __libc_free(void* p);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_new_allocations{0};     // operator new
std::atomic<long> g_malloc_allocations{0};  // the C allocator (Eigen, MuJoCo, C libraries)
}  // namespace

// empty functions a debugger can stop in (gdb: break AllocationHook / MallocHook, then bt)
extern "C" __attribute__((noinline)) void AllocationHook() { asm volatile(""); }
extern "C" __attribute__((noinline)) void MallocHook() { asm volatile(""); }

namespace {
inline void CountMalloc() {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_malloc_allocations.fetch_add(1, std::memory_order_relaxed);
    MallocHook();  // break here in a debugger to see where a counted malloc comes from
  }
}
}  // namespace

extern "C" {
void* malloc(size_t n) {
  CountMalloc();
  return __libc_malloc(n);
}
void* calloc(size_t count, size_t n) {
  CountMalloc();
  return __libc_calloc(count, n);
}
void* realloc(void* p, size_t n) {
  CountMalloc();
  return __libc_realloc(p, n);
}
void* aligned_alloc(size_t alignment, size_t n) {
  CountMalloc();
  return __libc_memalign(alignment, n);
}
void* memalign(size_t alignment, size_t n) {
  CountMalloc();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, size_t alignment, size_t n) {
  CountMalloc();
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_new_allocations.fetch_add(1, std::memory_order_relaxed);
    AllocationHook();  // break here in a debugger to see where a counted allocation comes from
  }
  if (void* p = __libc_malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }

namespace teletwin {
namespace {

// allocations counted over a window of ticks
struct Allocations {
  long new_calls = 0;     // operator new
  long malloc_calls = 0;  // the C allocator
};

Allocations AllocationsOverTicks(Trial& trial, int ticks, const char* what) {
  g_new_allocations = 0;
  g_malloc_allocations = 0;
  g_counting = true;
  for (int i = 0; i < ticks; ++i) trial.Loop().Step();
  g_counting = false;
  const Allocations a{g_new_allocations.load(), g_malloc_allocations.load()};
  std::printf("[ alloc ] %-40s %6d ticks: operator new %ld, malloc %ld (per 1000 ticks: %.2f, %.2f)\n", what,
              ticks, a.new_calls, a.malloc_calls, 1000.0 * a.new_calls / ticks, 1000.0 * a.malloc_calls / ticks);
  return a;
}

TEST(SteadyState, LoopWithLinkAndCommanderAllocatesNothing) {
  unsetenv("TELETWIN_DATA_DIR");
  // streaming and point-to-point controller, a jittery link, waypoints that keep the arm moving:
  // a short dwell, so the counted window sees new targets sent and carried over the link
  for (const char* mode : {"controller.mode=point_to_point", "controller.mode=stream"}) {
    Trial trial(LoadScenario(DataPath("scenarios/smoke_ur5.yaml"),
                             {mode, "link.delay_s=0.02", "link.jitter_s=0.005", "duration_s=60", "plugins.0.dwell_s=0.05"}));
    // start-up: the first second sizes every buffer
    AllocationsOverTicks(trial, 1000, (std::string("start-up of smoke_ur5 ") + mode).c_str());
    const auto* link = dynamic_cast<const LinkedRobotPort*>(&trial.Port());
    ASSERT_NE(link, nullptr) << mode;
    const size_t sent_before = link->CommandsSent();
    const Allocations a = AllocationsOverTicks(trial, 3000, (std::string("smoke_ur5 ") + mode).c_str());
    EXPECT_GE(link->CommandsSent() - sent_before, 1u) << mode;  // the window saw a new target
    EXPECT_EQ(a.new_calls, 0) << mode;
    EXPECT_EQ(a.malloc_calls, 0) << mode;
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
    // the window (3-7 s) holds the grasp, whose event builds its strings (see below)
    const size_t events_before = trial.Events().Total();
    const Allocations a = AllocationsOverTicks(trial, 4000, "vr_pick_place_a");
    const long events = static_cast<long>(trial.Events().Total() - events_before);
    EXPECT_LE(a.new_calls, 4 * events) << "vr_pick_place_a: " << a.new_calls << " allocations for " << events << " events";
    EXPECT_EQ(a.malloc_calls, 0) << "vr_pick_place_a";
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
  // at most kind + source + detail + the list's growth per event (operator new only: strings
  // never go through malloc)
  const size_t events_before = trial.Events().Total();
  const Allocations a = AllocationsOverTicks(trial, 20000, "vms_1-4 (replayed operator)");  // 7.1 s
  const long events = static_cast<long>(trial.Events().Total() - events_before);
  EXPECT_GT(events, 0);  // the window saw the hands act
  EXPECT_LE(a.new_calls, 4 * events) << a.new_calls << " allocations for " << events << " events";
  EXPECT_EQ(a.malloc_calls, 0);
}

TEST(SteadyState, TheCounterSeesAllocations) {
  // the checks above can fail: an allocation in the counted window is counted, by operator new
  // and by the C allocator (an Eigen temporary of dynamic size)
  g_new_allocations = 0;
  g_malloc_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(100);
  const VecX x = VecX::Zero(static_cast<Eigen::Index>(v->size()));
  const double sum = (x + VecX::Ones(x.size())).eval().sum();
  g_counting = false;
  delete v;
  EXPECT_EQ(sum, 100.0);
  EXPECT_GE(g_new_allocations.load(), 2);
  EXPECT_GE(g_malloc_allocations.load(), 2);
}

}  // namespace
}  // namespace teletwin
