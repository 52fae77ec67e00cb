// Import speed of a six-axis arm with meshes, and the mj_step rate of the imported model next to
// the hand-written twin of the same arm (models/scenes/ur5_scene.xml), in the same run (ratio printed).
//
// The arm is models/urdf/ur5.urdf with every cylinder replaced by a generated convex mesh
// (ASCII STL in millimetres, 256 sides, URDF scale 0.001), so the import exercises mesh reading,
// unit scaling, binary STL writing and MuJoCo verification.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <unistd.h>

#include "importer/urdf_importer.h"
#include "twin/mujoco_model.h"

namespace {

namespace fs = std::filesystem;
using teletwin::importer::CollisionMode;

constexpr int kMeshSides = 256;
constexpr int kStepsPerRatioRun = 20000;

// ASCII STL of a closed cylinder along z, centred, in millimetres
std::string CylinderStlMm(double radius_mm, double length_mm) {
  std::ostringstream s;
  s << "solid cylinder\n";
  auto tri = [&](double ax, double ay, double az, double bx, double by, double bz, double cx, double cy, double cz) {
    s << " facet normal 0 0 0\n  outer loop\n   vertex " << ax << " " << ay << " " << az << "\n   vertex " << bx
      << " " << by << " " << bz << "\n   vertex " << cx << " " << cy << " " << cz << "\n  endloop\n endfacet\n";
  };
  const double h = 0.5 * length_mm;
  for (int i = 0; i < kMeshSides; ++i) {
    const double a0 = 2 * std::numbers::pi * i / kMeshSides, a1 = 2 * std::numbers::pi * (i + 1) / kMeshSides;
    const double x0 = radius_mm * std::cos(a0), y0 = radius_mm * std::sin(a0);
    const double x1 = radius_mm * std::cos(a1), y1 = radius_mm * std::sin(a1);
    tri(x0, y0, -h, x1, y1, -h, x0, y0, h);
    tri(x1, y1, -h, x1, y1, h, x0, y0, h);
    tri(0, 0, -h, x1, y1, -h, x0, y0, -h);
    tri(0, 0, h, x0, y0, h, x1, y1, h);
  }
  s << "endsolid cylinder\n";
  return s.str();
}

// a temporary folder for this run, removed at exit
const fs::path& WorkDir() {
  struct Dir {
    fs::path path = fs::temp_directory_path() / ("teletwin_bench_import_" + std::to_string(::getpid()));
    ~Dir() { fs::remove_all(path); }
  };
  static const Dir dir;
  return dir.path;
}

// the UR5 URDF with meshes, written once into the run's folder; returns its path
std::string MeshedUr5() {
  static const std::string path = [] {
    const fs::path dir = WorkDir();
    fs::create_directories(dir / "meshes");
    std::ifstream in(fs::path(TELETWIN_SOURCE_DIR_STR) / "models/urdf/ur5.urdf");
    std::stringstream text;
    text << in.rdbuf();
    std::string urdf = text.str(), out;
    const std::regex cyl(R"re(<cylinder radius="([0-9.]+)" length="([0-9.]+)"/>)re");
    std::smatch m;
    int n = 0;
    while (std::regex_search(urdf, m, cyl)) {
      const std::string file = "meshes/cyl" + std::to_string(n++) + ".stl";
      std::ofstream(dir / file) << CylinderStlMm(1000 * std::stod(m[1]), 1000 * std::stod(m[2]));
      out += m.prefix().str() + "<mesh filename=\"" + file + "\" scale=\"0.001 0.001 0.001\"/>";
      urdf = m.suffix().str();
    }
    out += urdf;
    std::ofstream(dir / "ur5_meshes.urdf") << out;
    return (dir / "ur5_meshes.urdf").string();
  }();
  return path;
}

std::string Imported(CollisionMode mode) {
  const fs::path dir = fs::path(MeshedUr5()).parent_path() / (mode == CollisionMode::kHull ? "hull" : "prim");
  teletwin::importer::ImportOptions o;
  o.urdf_path = MeshedUr5();
  o.out_path = (dir / "robots" / "ur5m.xml").string();
  o.collision = mode;
  return teletwin::importer::ImportUrdf(o).scene_path;
}

// the same arm written by hand: the project's own UR5 twin (models/robots/ur5.xml, with its
// gripper) in its scene with a floor, like the imported scene
std::string HandWrittenUr5() { return std::string(TELETWIN_SOURCE_DIR_STR) + "/models/scenes/ur5_scene.xml"; }

// servo targets: upper arm raised, everything else at zero; the arm touches nothing there
void SetTargets(const mjModel* m, mjData* d) {
  for (int i = 0; i < m->nu; ++i) d->ctrl[i] = i == 1 ? -std::numbers::pi / 2 : 0.0;
}

// steps a model with the servos driving it to the targets; returns steps per second
double StepRate(const mjModel* m, int steps) {
  teletwin::DataPtr d = teletwin::MakeData(m);
  SetTargets(m, d.get());
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) mj_step(m, d.get());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return steps / s;
}

void BM_ImportUr5WithMeshes(benchmark::State& state) {
  const CollisionMode mode = state.range(0) ? CollisionMode::kPrimitives : CollisionMode::kHull;
  for (auto _ : state) benchmark::DoNotOptimize(Imported(mode));
  state.SetLabel(mode == CollisionMode::kHull ? "collision=hull" : "collision=primitives");
}
BENCHMARK(BM_ImportUr5WithMeshes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Step(benchmark::State& state) {
  teletwin::ModelPtr m = state.range(0) == 0   ? teletwin::LoadModel(HandWrittenUr5())
                         : state.range(0) == 1 ? teletwin::LoadModel(Imported(CollisionMode::kHull))
                                               : teletwin::LoadModel(Imported(CollisionMode::kPrimitives));
  teletwin::DataPtr d = teletwin::MakeData(m.get());
  SetTargets(m.get(), d.get());
  for (auto _ : state) mj_step(m.get(), d.get());
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(state.range(0) == 0 ? "hand-written twin (models/robots/ur5.xml)" : state.range(0) == 1 ? "imported, mesh hulls" : "imported, fitted primitives");
}
BENCHMARK(BM_Step)->Arg(0)->Arg(1)->Arg(2);

// the ratio against the hand-written baseline, both measured back to back in this benchmark
void BM_StepRatioImportedOverHandWritten(benchmark::State& state) {
  teletwin::ModelPtr hand = teletwin::LoadModel(HandWrittenUr5());
  teletwin::ModelPtr hull = teletwin::LoadModel(Imported(CollisionMode::kHull));
  teletwin::ModelPtr prim = teletwin::LoadModel(Imported(CollisionMode::kPrimitives));
  double r_hull = 0, r_prim = 0, base = 0;
  for (auto _ : state) {
    base = StepRate(hand.get(), kStepsPerRatioRun);
    r_hull = StepRate(hull.get(), kStepsPerRatioRun);
    r_prim = StepRate(prim.get(), kStepsPerRatioRun);
  }
  state.counters["hand_steps_per_s"] = base;
  state.counters["hull_steps_per_s"] = r_hull;
  state.counters["prim_steps_per_s"] = r_prim;
  state.counters["hull_over_hand"] = r_hull / base;
  state.counters["prim_over_hand"] = r_prim / base;
}
BENCHMARK(BM_StepRatioImportedOverHandWritten)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
