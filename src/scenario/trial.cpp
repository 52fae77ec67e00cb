#include "scenario/trial.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "scenario/atomic_file.h"
#include "teletwin_version.h"

namespace teletwin {
namespace fs = std::filesystem;

Registry& Registry::Instance() {
  static Registry* registry = [] {
    auto* r = new Registry;
    RegisterBuiltins(*r);
    return r;
  }();
  return *registry;
}

const PluginFactory* Registry::Plugin(const std::string& type) const {
  auto it = plugins_.find(type);
  return it == plugins_.end() ? nullptr : &it->second;
}

const OperatorFactory* Registry::Operator(const std::string& model) const {
  auto it = operators_.find(model);
  return it == operators_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::PluginTypes() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : plugins_) out.push_back(k);
  return out;
}

std::vector<std::string> Registry::OperatorModels() const {
  std::vector<std::string> out{"none"};
  for (const auto& [k, v] : operators_) out.push_back(k);
  return out;
}

namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

Trial::Trial(ScenarioConfig config) : config_(std::move(config)) {
  const ScenarioConfig& c = config_;
  model_file_ = DataPath(c.scene);
  model_ = LoadModel(model_file_);
  mjModel* m = model_.get();
  m->opt.timestep = c.timestep_s;
  data_ = MakeData(m);
  mjData* d = data_.get();

  // initial state: the home keyframe, then initial_q_deg if given
  const int home = mj_name2id(m, mjOBJ_KEY, "home");
  if (home >= 0) mj_resetDataKeyframe(m, d, home);
  RobotView view(m);
  if (!c.initial_q_deg.empty()) {
    if (static_cast<int>(c.initial_q_deg.size()) != view.Dof())
      throw ConfigError(c.file + ": key 'initial_q_deg': " + std::to_string(c.initial_q_deg.size()) +
                        " values for " + std::to_string(view.Dof()) + " joints of " + view.Info().id);
    VecX q(view.Dof());
    for (int i = 0; i < view.Dof(); ++i) q[i] = DegToRad(c.initial_q_deg[i]);
    if (const int i = view.Info().limits.FirstOutOfRange(q); i >= 0)
      throw ConfigError(c.file + ": key 'initial_q_deg': joint " + view.Info().joint_names[i] + " value " +
                        std::to_string(c.initial_q_deg[i]) + " deg is outside [" +
                        std::to_string(RadToDeg(view.Info().limits.lower_rad[i])) + ", " +
                        std::to_string(RadToDeg(view.Info().limits.upper_rad[i])) + "] deg");
    view.WriteJoints(d, q);
    view.WriteServoTargets(d, q);
  }
  mj_forward(m, d);

  TwinRobotConfig tc;
  tc.command_timeout_s = c.link.timeout_s;
  tc.streaming = c.controller_mode == "stream";
  tc.stream_period_s = c.robot_cycle_s;
  twin_ = std::make_unique<TwinRobot>(m, d, &events_, tc);
  link_ = std::make_unique<LinkedRobotPort>(twin_.get(), c.link, c.seed, c.robot_cycle_s, &events_);

  Registry& reg = Registry::Instance();
  if (c.operator_model != "none") {
    const OperatorFactory* f = reg.Operator(c.operator_model);
    if (!f)
      throw ConfigError(NodeWhere(c.operator_spec["model"], &c.source, "operator.model") + ": key 'operator.model': '" +
                        c.operator_model + "' is not one of: " + Join(reg.OperatorModels()));
    operator_ = std::make_unique<RecordingOperator>((*f)(c, m));
    // one frame per robot cycle is what the commanders read; a faster reader grows the buffer
    operator_->Reserve(static_cast<size_t>(c.duration_s / c.robot_cycle_s) + 16);
  }

  TrialContext ctx{c, m, d, events_, *twin_, *link_, operator_.get(), operator_ ? operator_->Inner() : nullptr};
  for (const PluginSpec& spec : c.plugins) {
    const PluginFactory* f = reg.Plugin(spec.type);
    if (!f)
      throw ConfigError(NodeWhere(spec.params["type"], &c.source, spec.key + ".type") + ": key '" + spec.key +
                        ".type': '" + spec.type + "' is not one of: " + Join(reg.PluginTypes()));
    plugins_.push_back((*f)(spec, ctx));
  }
  recorder_ = std::make_unique<TrajectoryRecorder>(m, c.trajectory_rate_hz, c.duration_s);

  loop_ = std::make_unique<MultiRateLoop>(m, d, &events_);
  // order within a tick: commanders, then the link delivers, then the controller interpolates
  for (size_t i = 0; i < plugins_.size(); ++i) {
    try {
      loop_->Add(plugins_[i].get());
    } catch (const std::invalid_argument& e) {
      throw ConfigError(c.file + ": " + c.plugins[i].key + ": " + e.what());
    }
  }
  loop_->Add(link_.get());
  loop_->Add(twin_.get());
  loop_->Add(recorder_.get());
}

Trial::~Trial() = default;

void Trial::EnableVideo(const std::string& video_path, std::vector<StillRequest> stills) {
  const std::vector<Plugin*> plugins = Plugins();
  video_ = std::make_unique<VideoCapture>(model_.get(), config_.video, video_path, std::move(stills), OverlaySources(plugins),
                                          FirstViewpointSource(plugins), recorder_.get(), config_.name, &events_);
  loop_->Add(video_.get());
}

TrialResult Trial::Run() {
  const ScenarioConfig& c = config_;
  TrialResult r;
  r.scenario = c.name;
  r.scenario_file = c.file;
  r.seed = c.seed;
  r.outcome = loop_->Run(c.duration_s);

  for (const auto& p : plugins_) p->ReportMetrics(r.metrics);
  recorder_->ReportMetrics(r.metrics);
  r.metrics["robot.max_speed_ratio"] = twin_->MaxSpeedRatio();
  r.metrics["robot.commands_refused"] = static_cast<double>(events_.Count("command_refused"));
  r.metrics["robot.safety_stops"] = static_cast<double>(events_.Count("safety_stop"));
  r.metrics["link.commands_sent"] = static_cast<double>(link_->CommandsSent());
  r.metrics["link.commands_lost"] = static_cast<double>(link_->CommandsLost());
  r.metrics["sim.time_s"] = r.outcome.time_s;
  r.metrics["sim.ticks"] = static_cast<double>(r.outcome.ticks);

  // success: the expected termination, then every check
  const std::string& reason = r.outcome.reason;
  const bool bad_end = reason.rfind("failed:", 0) == 0 || reason.rfind("safety_stop:", 0) == 0 || reason == "unstable";
  if (c.expect_termination == "done") r.success = reason.rfind("done:", 0) == 0;
  else if (c.expect_termination == "duration") r.success = reason == "duration";
  else r.success = !bad_end;
  if (!r.success) r.failure = "termination '" + reason + "'" + (r.outcome.detail.empty() ? "" : " (" + r.outcome.detail + ")") +
                              ", expected " + c.expect_termination;
  for (const auto& [metric, bounds] : c.checks) {
    CheckResult cr{metric, bounds, std::nullopt, false};
    if (auto it = r.metrics.find(metric); it != r.metrics.end()) {
      cr.value = it->second;
      cr.passed = (!bounds.min || it->second >= *bounds.min) && (!bounds.max || it->second <= *bounds.max);
    }
    if (!cr.passed && r.success) {
      r.success = false;
      r.failure = cr.value ? "check " + metric + " failed" : "metric " + metric + " was not produced";
    }
    r.checks.push_back(cr);
  }
  r.events = events_.Events();
  r.events_dropped = events_.Dropped();
  r.info["teletwin_version"] = TELETWIN_VERSION;
  r.info["mujoco_version"] = MujocoVersion();
  if (video_) r.render = video_->Info();
  return r;
}

std::string ResultJson(const TrialResult& r) {
  using nlohmann::json;
  json j;
  j["format"] = "teletwin result v1";
  j["scenario"] = r.scenario;
  j["scenario_file"] = r.scenario_file;
  j["seed"] = r.seed;
  j["termination"] = {{"reason", r.outcome.reason}, {"detail", r.outcome.detail},
                      {"time_s", r.outcome.time_s}, {"ticks", r.outcome.ticks}};
  j["success"] = r.success;
  j["failure"] = r.failure;
  j["metrics"] = json::object();
  for (const auto& [k, v] : r.metrics) j["metrics"][k] = v;
  j["checks"] = json::array();
  for (const auto& c : r.checks) {
    json cj{{"metric", c.metric}, {"passed", c.passed}};
    cj["value"] = c.value ? json(*c.value) : json(nullptr);
    if (c.bounds.min) cj["min"] = *c.bounds.min;
    if (c.bounds.max) cj["max"] = *c.bounds.max;
    j["checks"].push_back(cj);
  }
  j["events"] = json::array();
  for (const auto& e : r.events)
    j["events"].push_back({{"time_s", e.time_s}, {"kind", e.kind}, {"source", e.source}, {"detail", e.detail}});
  j["events_dropped"] = r.events_dropped;
  for (const auto& [k, v] : r.info) j[k] = v;
  j["trajectory_log"] = "trajectory.csv";
  if (!r.render.is_null()) j["render"] = r.render;
  return j.dump(2) + "\n";
}

std::string WriteOutputs(const Trial& trial, const TrialResult& r, const std::string& dir) {
  fs::create_directories(dir);
  // the trajectory first: a result.json always points at a complete log
  WriteFileAtomically((fs::path(dir) / "trajectory.csv").string(),
                      trial.Recorder().ToCsv(trial.Config().scene, trial.Config().name));
  if (trial.Video())
    WriteFileAtomically((fs::path(dir) / "overlays.jsonl").string(), trial.Video()->OverlayLog());
  if (trial.Operator() && !trial.Operator()->Frames().empty())
    WriteFileAtomically((fs::path(dir) / "operator.csv").string(), OperatorFramesToCsv(trial.Operator()->Frames()));
  const std::string path = (fs::path(dir) / "result.json").string();
  WriteFileAtomically(path, ResultJson(r));
  return path;
}

}  // namespace teletwin
