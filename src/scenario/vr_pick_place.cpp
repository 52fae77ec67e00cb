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

// config/seed003.yaml's mapping, filter and movel table as the defaults of vr_teleop. The file is
// read strictly: a wrong type or an unknown key is an error naming the file, line and key (the
// descriptive keys that only document the seed are consumed by name).
void Seed003Defaults(VrTeleopConfig& c) {
  const std::string path = DataPath("config/seed003.yaml");
  YamlSource src{path, {}};
  const YAML::Node y = LoadYamlFile(path);
  YamlMap root(y, &src, "");
  auto consume = [](YamlMap& m, std::initializer_list<const char*> keys) {
    for (const char* k : keys) m.Raw(k);
  };
  if (auto op = root.Map("operator")) {
    consume(*op, {"device", "tracking_rate_hz", "right_controller", "left_controller", "clutch"});
    if (auto t = op->Map("gripper_trigger")) {
      t->Number("close_threshold", c.mapping.trigger_close_threshold, 0, 1);
      t->Number("open_threshold", c.mapping.trigger_open_threshold, 0, 1);
      t->Finish();
    }
    op->Finish();
  }
  if (auto mp = root.Map("mapping")) {
    consume(*mp, {"alpha_values", "euler_convention"});
    mp->Number("alpha", c.mapping.alpha, 0.01, 100);
    mp->Bool("scale_rotation", c.mapping.scale_rotation);
    std::string mode = "compose";
    mp->Choice("orientation_mode", mode, {"compose", "seed_euler_add"});
    c.mapping.orientation_mode = mode == "seed_euler_add" ? vr::OrientationMode::kSeedEulerAdd : vr::OrientationMode::kCompose;
    const YAML::Node R = mp->Raw("R_hr");
    if (R.IsDefined()) {
      if (!R.IsSequence() || R.size() != 3) mp->Fail("R_hr", "expected 3 rows of 3 numbers, got '" + NodeText(R) + "'");
      for (int i = 0; i < 3; ++i) {
        YAML::Node holder;
        holder["row"] = R[i];
        YamlMap row(holder, &src, "mapping.R_hr." + std::to_string(i));
        std::vector<double> v;
        row.Numbers("row", v, 3, -1, 1);
        for (int j = 0; j < 3; ++j) c.mapping.R_RobotVr(i, j) = v[j];
      }
      if (!(c.mapping.R_RobotVr * c.mapping.R_RobotVr.transpose()).isIdentity(1e-9) || c.mapping.R_RobotVr.determinant() < 0)
        mp->Fail("R_hr", "is not a rotation matrix (orthonormal, determinant +1)");
    }
    mp->Finish();
  }
  if (auto f = root.Map("filter")) {
    consume(*f, {"kind"});
    long long window = c.mapping.filter.window, trim = c.mapping.filter.trim;
    f->Integer("window", window, 1, 101);
    f->Integer("trim", trim, 0, 50);
    if (window % 2 == 0) f->Fail("window", "must be odd, got " + std::to_string(window));
    if (2 * trim >= window) f->Fail("trim", "must leave at least one sample of the window, got " + std::to_string(trim));
    c.mapping.filter.window = static_cast<int>(window);
    c.mapping.filter.trim = static_cast<int>(trim);
    f->Finish();
  }
  if (auto r = root.Map("robot")) {
    consume(*r, {"model", "pose_format", "command", "control_period_ms", "joint_speed_limit_deg_s", "joint_range_deg", "dh"});
    if (auto mv = r->Map("movel")) {
      double w = RadToDeg(c.ur.movel.tool_angular_speed_rad_s), wa = RadToDeg(c.ur.movel.tool_angular_accel_rad_s2);
      mv->Number("tool_speed_m_s", c.ur.movel.tool_speed_m_s, 1e-4, 3);
      mv->Number("tool_accel_m_s2", c.ur.movel.tool_accel_m_s2, 1e-4, 100);
      mv->Number("tool_angular_speed_deg_s", w, 1e-3, 3600);
      mv->Number("tool_angular_accel_deg_s2", wa, 1e-3, 36000);
      mv->Number("blend_radius_m", c.ur.movel.blend_radius_m, 0, 1);
      c.ur.movel.tool_angular_speed_rad_s = DegToRad(w);
      c.ur.movel.tool_angular_accel_rad_s2 = DegToRad(wa);
      mv->Finish();
    }
    r->Finish();
  }
  consume(root, {"cameras", "experiment"});
  root.Finish();
}

std::unique_ptr<Plugin> MakeVrTeleop(const PluginSpec& spec, TrialContext& ctx) {
  YamlMap p = PluginParams(ctx.scenario, spec);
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
