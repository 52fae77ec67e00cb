#pragma once
// A trial composed from a ScenarioConfig: the model and its data, the twin robot, the link in
// front of it, the operator device, the plugins, the trajectory log, all on one MultiRateLoop.
// Run() gives a TrialResult; WriteOutputs() writes result.json and trajectory.csv atomically.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "devices/operator_device.h"
#include "devices/operator_recording.h"
#include "robots/linked_robot_port.h"
#include "robots/twin_robot.h"
#include "scenario/scenario.h"
#include "scenario/trajectory_log.h"
#include "scenario/video_capture.h"
#include "twin/mujoco_model.h"
#include "twin/multi_rate_loop.h"

namespace teletwin {

class Trial;

// what a plugin or operator factory gets to build from
struct TrialContext {
  const ScenarioConfig& scenario;
  const mjModel* m;
  mjData* d;
  EventLog& events;
  TwinRobot& twin;          // the robot end itself
  RobotPort& port;          // the robot as the operator side sees it (through the link)
  OperatorDevice* operator_device;  // what plugins read (records every frame); nullptr for "none"
  OperatorDevice* operator_model;   // the operator model itself, for factories that configure it
};

using PluginFactory = std::function<std::unique_ptr<Plugin>(const PluginSpec&, TrialContext&)>;
using OperatorFactory = std::function<std::unique_ptr<OperatorDevice>(const ScenarioConfig&, const mjModel*)>;

// the plugin types and operator models scenarios can name
class Registry {
 public:
  static Registry& Instance();  // with the built-in types registered
  void AddPlugin(const std::string& type, PluginFactory f) { plugins_[type] = std::move(f); }
  void AddOperator(const std::string& model, OperatorFactory f) { operators_[model] = std::move(f); }
  const PluginFactory* Plugin(const std::string& type) const;
  const OperatorFactory* Operator(const std::string& model) const;
  std::vector<std::string> PluginTypes() const;
  std::vector<std::string> OperatorModels() const;

 private:
  std::map<std::string, PluginFactory> plugins_;
  std::map<std::string, OperatorFactory> operators_;
};

// registers teletwin's own plugin types and operator models (scenario/builtin_plugins.cpp)
void RegisterBuiltins(Registry& registry);

struct CheckResult {
  std::string metric;
  MetricCheck bounds;
  std::optional<double> value;  // nullopt: the metric was not produced (a failure)
  bool passed = false;
};

struct TrialResult {
  std::string scenario, scenario_file;
  uint64_t seed = 0;
  LoopOutcome outcome;
  bool success = false;
  std::string failure;  // why success is false
  std::map<std::string, double> metrics;
  std::vector<CheckResult> checks;
  std::vector<Event> events;
  size_t events_dropped = 0;
  std::map<std::string, std::string> info;  // versions, etc.
  nlohmann::json render;                     // videos and stills: files, GL renderer, encoder (null without)
};

class Trial {
 public:
  // builds everything; throws ConfigError / MujocoError with an actionable message
  explicit Trial(ScenarioConfig config);
  ~Trial();
  TrialResult Run();
  const mjModel* Model() const { return model_.get(); }
  mjData* Data() { return data_.get(); }
  MultiRateLoop& Loop() { return *loop_; }
  TwinRobot& Twin() { return *twin_; }
  const ScenarioConfig& Config() const { return config_; }
  const TrajectoryRecorder& Recorder() const { return *recorder_; }
  EventLog& Events() { return events_; }
  // the operator input the plugins saw (empty without an operator)
  const RecordingOperator* Operator() const { return operator_.get(); }
  // adds an observer plugin before Run()
  void AddObserver(Plugin* p) { loop_->Add(p); }
  // renders the trial with the scenario's video settings: a video to video_path (may be empty)
  // and stills; call before Run(). Throws ConfigError for a bad camera or size.
  void EnableVideo(const std::string& video_path, std::vector<StillRequest> stills = {});
  const VideoCapture* Video() const { return video_.get(); }
  // the scenario's plugins, in order
  std::vector<Plugin*> Plugins() const {
    std::vector<Plugin*> out;
    for (const auto& p : plugins_) out.push_back(p.get());
    return out;
  }

 private:
  ScenarioConfig config_;
  std::string model_file_;
  ModelPtr model_;
  DataPtr data_;
  EventLog events_;
  std::unique_ptr<TwinRobot> twin_;
  std::unique_ptr<LinkedRobotPort> link_;
  std::unique_ptr<RecordingOperator> operator_;
  std::vector<std::unique_ptr<teletwin::Plugin>> plugins_;
  std::unique_ptr<TrajectoryRecorder> recorder_;
  std::unique_ptr<MultiRateLoop> loop_;
  std::unique_ptr<VideoCapture> video_;
};

// result.json text (keys sorted, numbers round-trip exact, no wall-clock time)
std::string ResultJson(const TrialResult& r);
// writes DIR/result.json, DIR/trajectory.csv, (with an operator) DIR/operator.csv and (with a
// video) DIR/overlays.jsonl atomically; returns the result path
std::string WriteOutputs(const Trial& trial, const TrialResult& r, const std::string& dir);

}  // namespace teletwin
