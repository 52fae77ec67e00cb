// Factories of seed 003's plugins and operator model (strict YAML, defaults from
// config/seed003.yaml where the seed table has them) and the vr-pick-place experiment.

#include "scenario/vr_pick_place.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/random.h"
#include "devices/vr/vr_operator_model.h"
#include "plugins/vr/pick_place_monitor.h"
#include "plugins/vr/pick_place_scene.h"
#include "plugins/vr/vr_teleop.h"
#include "scenario/experiment.h"

namespace teletwin {
namespace {

// config/seed003.yaml's mapping, filter and movel table as the defaults of vr_teleop
void Seed003Defaults(VrTeleopConfig& c) {
  const std::string path = DataPath("config/seed003.yaml");
  if (!std::filesystem::exists(path)) return;
  const YAML::Node y = LoadYamlFile(path);
  const YAML::Node mp = y["mapping"], f = y["filter"], r = y["robot"], op = y["operator"];
  if (mp["alpha"]) c.mapping.alpha = mp["alpha"].as<double>();
  if (mp["scale_rotation"]) c.mapping.scale_rotation = mp["scale_rotation"].as<bool>();
  if (mp["orientation_mode"])
    c.mapping.orientation_mode = mp["orientation_mode"].as<std::string>() == "seed_euler_add" ? vr::OrientationMode::kSeedEulerAdd
                                                                                               : vr::OrientationMode::kCompose;
  if (mp["R_hr"] && mp["R_hr"].size() == 3)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c.mapping.R_RobotVr(i, j) = mp["R_hr"][i][j].as<double>();
  if (f["window"]) c.mapping.filter.window = f["window"].as<int>();
  if (f["trim"]) c.mapping.filter.trim = f["trim"].as<int>();
  if (op["gripper_trigger"]) {
    c.mapping.trigger_close_threshold = op["gripper_trigger"]["close_threshold"].as<double>();
    c.mapping.trigger_open_threshold = op["gripper_trigger"]["open_threshold"].as<double>();
  }
  if (const YAML::Node mv = r["movel"]) {
    c.ur.movel.tool_speed_m_s = mv["tool_speed_m_s"].as<double>();
    c.ur.movel.tool_accel_m_s2 = mv["tool_accel_m_s2"].as<double>();
    c.ur.movel.tool_angular_speed_rad_s = DegToRad(mv["tool_angular_speed_deg_s"].as<double>());
    c.ur.movel.tool_angular_accel_rad_s2 = DegToRad(mv["tool_angular_accel_deg_s2"].as<double>());
  }
}

std::unique_ptr<Plugin> MakeVrTeleop(const PluginSpec& spec, TrialContext& ctx) {
  YamlMap p = PluginParams(ctx.scenario, spec);
  std::string ignored;
  p.String("type", ignored);
  p.String("name", ignored);
  VrTeleopConfig c;
  Seed003Defaults(c);
  c.ur.movel.period_s = ctx.scenario.robot_cycle_s;
  p.Number("period_s", c.ur.movel.period_s, 1e-4, 1);
  p.Number("alpha", c.mapping.alpha, 0.01, 100);
  p.Bool("scale_rotation", c.mapping.scale_rotation);
  std::string mode = c.mapping.orientation_mode == vr::OrientationMode::kCompose ? "compose" : "seed_euler_add";
  p.Choice("orientation_mode", mode, {"compose", "seed_euler_add"});
  c.mapping.orientation_mode = mode == "compose" ? vr::OrientationMode::kCompose : vr::OrientationMode::kSeedEulerAdd;
  std::vector<double> R;
  p.Numbers("R_hr", R, 9, -1, 1);
  if (!R.empty()) {
    for (int i = 0; i < 9; ++i) c.mapping.R_RobotVr(i / 3, i % 3) = R[i];
    if (!(c.mapping.R_RobotVr * c.mapping.R_RobotVr.transpose()).isApprox(Mat3::Identity(), 1e-6) ||
        c.mapping.R_RobotVr.determinant() < 0)
      p.Fail("R_hr", "expected a rotation matrix (9 numbers, row by row, orthonormal, det +1)");
  }
  long long window = c.mapping.filter.window, trim = c.mapping.filter.trim;
  p.Integer("filter_window", window, 1, vr::kMaxMedianWindow);
  p.Integer("filter_trim", trim, 0, vr::kMaxMedianWindow);
  if (window % 2 == 0) p.Fail("filter_window", "must be odd, got " + std::to_string(window));
  if (trim > (window - 1) / 2) p.Fail("filter_trim", "must be <= (filter_window - 1) / 2, got " + std::to_string(trim));
  c.mapping.filter.window = static_cast<int>(window);
  c.mapping.filter.trim = static_cast<int>(trim);
  p.Number("tool_speed_m_s", c.ur.movel.tool_speed_m_s, 1e-3, 3);
  p.Number("tool_accel_m_s2", c.ur.movel.tool_accel_m_s2, 1e-3, 30);
  p.Finish();
  if (!ctx.operator_device)
    throw ConfigError(ctx.scenario.file + ": " + spec.key + ": vr_teleop needs an operator (operator.model)");
  c.gripper_open_m = ctx.twin.Info().gripper_open_m;
  c.path_capacity = static_cast<size_t>(ctx.scenario.duration_s / c.ur.movel.period_s) + 2;
  std::shared_ptr<VrTaskObserver> observer;
  // the operator model's eyes (the cameras) and its practice with the mapping
  if (auto* model = dynamic_cast<VrOperatorModel*>(ctx.operator_model)) {
    observer = std::make_shared<MujocoTaskObserver>(ctx.m, ctx.d);
    model->Attach(observer.get(), VrMappingKnowledge{c.mapping.alpha, c.mapping.scale_rotation, c.mapping.R_RobotVr});
  }
  try {
    return std::make_unique<VrTeleop>(spec.name, c, ctx.operator_device, &ctx.port, &ctx.events, observer);
  } catch (const std::exception& e) {
    throw ConfigError(ctx.scenario.file + ": " + spec.key + ": " + e.what());
  }
}

std::unique_ptr<Plugin> MakePickPlaceMonitor(const PluginSpec& spec, TrialContext& ctx) {
  YamlMap p = PluginParams(ctx.scenario, spec);
  std::string ignored;
  p.String("type", ignored);
  p.String("name", ignored);
  PickPlaceMonitorConfig c;
  std::string task = "a";
  p.Choice("task", task, {"a", "b", "c"});
  c.task = task == "a" ? PickPlaceTask::kBox : task == "b" ? PickPlaceTask::kObstacles : PickPlaceTask::kStack;
  c.timeout_s = ctx.scenario.duration_s;
  p.Number("timeout_s", c.timeout_s, 0.01, 3600);
  p.Number("rest_time_s", c.rest_time_s, 0, 10);
  p.Number("rest_speed_m_s", c.rest_speed_m_s, 1e-5, 1);
  p.Number("stack_tolerance_xy_m", c.stack_tol_xy_m, 1e-4, 0.1);
  double yaw_deg = RadToDeg(c.stack_tol_yaw_rad);
  p.Number("stack_tolerance_yaw_deg", yaw_deg, 0.1, 45);
  c.stack_tol_yaw_rad = DegToRad(yaw_deg);
  p.Finish();
  try {
    return std::make_unique<PickPlaceMonitor>(spec.name, c, ctx.m);
  } catch (const std::exception& e) {
    throw ConfigError(ctx.scenario.file + ": " + spec.key + ": " + e.what());
  }
}

std::unique_ptr<OperatorDevice> MakeVrOperator(const ScenarioConfig& s, const mjModel*) {
  YamlMap op(s.operator_spec, &s.source, "operator");
  std::string model;
  op.String("model", model);
  VrOperatorConfig c;
  long long subject = 0;
  op.Integer("subject", subject, 0, 100000);
  c.subject = static_cast<int>(subject);
  c.subject_seed = s.seed;
  op.Unsigned("subject_seed", c.subject_seed);
  c.trial_seed = s.seed;
  c.subject_params = DrawSubject(c.subject_seed, c.subject);
  // any subject parameter given overrides the drawn one
  VrSubjectParams& sp = c.subject_params;
  op.Number("fitts_a_s", sp.fitts_a_s, 0, 5);
  op.Number("fitts_b_s_per_bit", sp.fitts_b_s_per_bit, 1e-3, 5);
  op.Number("reaction_s", sp.reaction_s, 0, 5);
  op.Number("grip_delay_s", sp.grip_delay_s, 0, 5);
  op.Number("tremor_hz", sp.tremor_hz, 0.1, 50);
  op.Number("tremor_amplitude_m", sp.tremor_amplitude_m, 0, 0.05);
  op.Number("perception_sigma_m", sp.perception_sigma_m, 0, 0.05);
  op.Number("reach_radius_m", sp.reach_radius_m, 0.05, 2);
  c.draw_subject = false;
  std::vector<double> start;
  op.Numbers("hand_start_m", start, 3, -10, 10);
  if (!start.empty()) c.p_Vr_hand_start_m = Vec3(start[0], start[1], start[2]);
  op.Number("start_delay_s", c.start_delay_s, 0, 60);
  op.Number("tracker_noise_m", c.tracker_noise_m, 0, 0.05);
  op.Number("approach_height_m", c.approach_height_m, 0.01, 0.5);
  op.Number("clearance_m", c.clearance_m, 0, 0.5);
  op.Number("place_gap_m", c.place_gap_m, 0, 0.1);
  op.Number("transport_height_m", c.transport_height_m, -1, 2);
  op.Number("release_at_fraction", c.release_at_fraction, -1, 1);
  op.Finish();
  try {
    return std::make_unique<VrOperatorModel>(c);
  } catch (const std::exception& e) {
    throw ConfigError(s.file + ": operator: " + e.what());
  }
}

std::vector<TrialRecord> RunVrPickPlace(const ExperimentOptions& o) {
  std::vector<TrialRecord> records;
  for (const std::string task : {"a", "b", "c"}) {
    const std::string file = DataPath("scenarios/vr_pick_place_" + task + ".yaml");
    for (int s = 0; s < o.subjects; ++s) {
      // a subject keeps its parameters over its trials and the tasks
      const uint64_t subject_seed = Mix64(o.seed ^ HashName("vr-pick-place.subject")) + static_cast<uint64_t>(s);
      for (int t = 0; t < o.trials; ++t) {
        TrialRecord r;
        r.case_id = task;
        r.subject = s;
        r.subject_profile = "subject" + std::to_string(s + 1);
        r.trial = t;
        r.seed = TrialSeed(o.seed, task, s, t);
        std::vector<std::string> sets = o.overrides;
        sets.push_back("seed=" + std::to_string(r.seed));
        sets.push_back("operator.subject=" + std::to_string(s));
        sets.push_back("operator.subject_seed=" + std::to_string(subject_seed));
        Trial trial(LoadScenario(file, sets));
        const TrialResult res = trial.Run();
        r.success = res.success;
        r.failure = res.failure;
        auto metric = [&](const std::string& k) {
          auto it = res.metrics.find(k);
          return it == res.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
        };
        r.time_s = metric("task.task_time_s");
        for (const char* k : {"teleop.tracking_rms_m", "teleop.tracking_max_m", "teleop.clutches", "task.grasps",
                              "task.final_xy_error_m", "robot.max_speed_ratio"})
          r.metrics[k] = metric(k);
        if (!o.quiet)
          std::fprintf(stderr, "task %s subject %d trial %d: %s, %.2f s\n", task.c_str(), s + 1, t + 1,
                       r.success ? "success" : r.failure.c_str(), r.time_s);
        records.push_back(std::move(r));
      }
    }
  }
  return records;
}

}  // namespace

void RegisterVrPickPlace(Registry& registry) {
  registry.AddPlugin("vr_teleop", MakeVrTeleop);
  registry.AddPlugin("pick_place_monitor", MakePickPlaceMonitor);
  registry.AddOperator("vr_operator", MakeVrOperator);
}

void RegisterVrPickPlaceExperiment() {
  RegisterExperiment({"vr-pick-place", "seed 003: VR teleoperation of the UR5, pick and place tasks a, b, c",
                      RunVrPickPlace});
}

}  // namespace teletwin
