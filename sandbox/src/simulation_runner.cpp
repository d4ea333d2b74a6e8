#include "hierarch/sandbox/simulation_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "hierarch/config/closest_name.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/force_task_feedback.hpp"
#include "hierarch/sandbox/gnuplot_plots.hpp"
#include "hierarch/sandbox/probes/arm_force_probe.hpp"
#include "hierarch/sandbox/probes/balance_probe.hpp"
#include "hierarch/sandbox/probes/contact_force_probe.hpp"
#include "hierarch/sandbox/probes/end_effector_probe.hpp"
#include "hierarch/sandbox/probes/ft_sensing_probe.hpp"
#include "hierarch/sandbox/probes/hierarchy_probe.hpp"
#include "hierarch/sandbox/probes/joint_probe.hpp"
#include "hierarch/sandbox/probes/link_contact_probe.hpp"
#include "hierarch/sandbox/probes/obstacle_probe.hpp"
#include "hierarch/sandbox/probes/push_probe.hpp"
#include "hierarch/sandbox/probes/scene_contact_probe.hpp"
#include "hierarch/sandbox/probes/scene_lookup.hpp"
#include "hierarch/sandbox/probes/solver_probe.hpp"
#include "hierarch/sandbox/probes/task_frame_probe.hpp"
#include "hierarch/sandbox/replay_assets.hpp"
#include "hierarch/sandbox/replay_page.hpp"
#include "hierarch/sandbox/scene_description.hpp"
#include "hierarch/sandbox/scenario_director.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch::sandbox {

/// Scene objects and robot colliders are added before any contact link is looked up.
std::unique_ptr<SimulationWorld> buildScenarioWorld(const Scenario& scenario, const Model& model, double dt) {
  SimulationOptions options;
  options.period = dt;
  options.gravity = scenario.gravity;
  options.joint_end_stops = scenario.end_stops;
  options.substeps = scenario.physics_substeps;
  auto world = std::make_unique<SimulationWorld>(model, model.source, options);
  for (const SceneObjectSpec& spec : scenario.scene) {
    if (world->objectIndex(spec.name) >= 0)
      throw ConfigError(scenario.file + ":" + std::to_string(spec.line) + ": scene object '" + spec.name +
                        "' declared twice");
    world->addObject(spec);
  }
  for (const RobotColliderSpec& c : scenario.robot_colliders) {
    if (world->robotLink(c.frame) < -1) {
      std::vector<std::string> frames;
      for (const Frame& f : model.frames) frames.push_back(f.name);
      c.node.failAt("frame", "unknown robot frame '" + c.frame + "'" + closestNameSuffix(c.frame, frames));
    }
    world->addRobotCollider(c);
  }
  return world;
}

namespace {

/// The probes of a run, in the order of their log columns.
struct Probes {
  std::vector<std::unique_ptr<Probe>> all;
  SolverProbe* solver = nullptr;

  template <typename P>
  P* add(std::unique_ptr<P> probe) {
    P* raw = probe.get();
    if (raw != nullptr) all.push_back(std::move(probe));
    return raw;
  }
};

/// Every probe the scenario asks for (each checks its own section's names).
Probes makeProbes(const Scenario& scenario, Controller& controller, SimulationWorld& world,
                  const NormalForceSource& forces, const ScenarioDirector& director, int time_col, SimulationLog& log) {
  const SceneLookup scene(world);
  Probes p;
  p.add(std::make_unique<JointProbe>(controller, controller.controlPeriod(), log));
  auto force_tasks = std::make_unique<ForceTaskFeedback>(scenario, controller, world, forces, director, log);
  const ForceTaskFeedback* feedback = force_tasks.get();
  p.add(std::make_unique<HierarchyProbe>(
      controller, director, time_col,
      [feedback](const std::string& task) { return feedback->feeds(task); }, log));
  p.add(std::make_unique<SceneContactProbe>(world, log));
  const ObstacleProbe* obstacle = p.add(ObstacleProbe::create(scenario, controller, scene, log));
  if (scenario.has_force_reference) p.add(std::make_unique<ContactForceProbe>(scenario, scene, log));
  p.add(FtSensingProbe::create(scenario, controller.model(), world, log));
  if (!scenario.arm_forces.empty()) p.add(std::make_unique<ArmForceProbe>(scenario.arm_forces, scene, log));
  p.add(std::move(force_tasks));
  p.add(EndEffectorProbe::create(scenario, controller, obstacle ? obstacle->frame() : std::string(), world, log));
  p.solver = p.add(std::make_unique<SolverProbe>(log));
  p.add(PushProbe::create(scenario, controller, world, scene, log));
  if (!scenario.feet.empty()) p.add(std::make_unique<BalanceProbe>(scenario, controller, scene, log));
  p.add(std::make_unique<LinkContactProbe>(world, log));
  p.add(std::make_unique<TaskFrameProbe>(controller, world, log));
  return p;
}

void writeEvents(const std::string& path, const std::vector<EventRecord>& events, double end) {
  std::ofstream out(path);
  out << "time,event\n";
  for (const EventRecord& e : events) {
    std::string text = e.text;
    for (char& c : text)
      if (c == '"') c = '\'';
    out << e.time << ",\"" << text << "\"\n";
  }
  out << end << ",\"end\"\n";
}

/// DIR/log.csv, events.csv, metrics.json.
void writeOutputs(const SimulationLog& log, const ScenarioDirector& director, const Probes& probes, RunResult& result) {
  std::filesystem::create_directories(result.out_dir);
  const std::filesystem::path dir(result.out_dir);
  result.log_csv = (dir / "log.csv").string();
  result.events_csv = (dir / "events.csv").string();
  result.metrics_json = (dir / "metrics.json").string();
  log.writeCsv(result.log_csv);
  result.events = director.events();
  for (const auto& probe : probes.all)
    if (const std::vector<EventRecord>* more = probe->events()) result.events.insert(result.events.end(), more->begin(), more->end());
  std::stable_sort(result.events.begin(), result.events.end(),
                   [](const EventRecord& a, const EventRecord& b) { return a.time < b.time; });
  writeEvents(result.events_csv, result.events, result.metrics.sim_time);
  std::ofstream(result.metrics_json) << metricsJson(result.metrics);
}

/// DIR/scene.json, what the replay page draws beside the log.
void writeSceneDescription(const Scenario& scenario, const Controller& controller, const ScenarioDirector& director,
                           const Probes& probes, RunResult& result) {
  SceneDescription scene;
  scene.scenario = &scenario;
  scene.model = &controller.model();
  scene.solver = result.metrics.solver;
  scene.control_period = controller.controlPeriod();
  scene.sim_time = result.metrics.sim_time;
  scene.phases = director.phases();
  for (const auto& probe : probes.all) probe->describeReplay(scene.channels);
  result.scene_json = (std::filesystem::path(result.out_dir) / "scene.json").string();
  std::ofstream(result.scene_json) << sceneDescriptionJson(scene);
}

/// DIR/replay.html when the build has the replay assets (a warning otherwise).
void writeReplay(const SimulationLog& log, RunResult& result) {
  const std::string assets = replayAssetsDirectory();
  if (assets.empty()) {
    result.replay_warning = "no replay.html: this build has no replay page assets (npm was not available, docs/replay.md)";
    return;
  }
  try {
    ReplayPageOptions options;
    options.assets_dir = assets;
    result.replay_html = writeReplayPage(result.out_dir, log, options).path;
  } catch (const ReplayError& e) {
    result.replay_warning = std::string("no replay.html: ") + e.what();
  }
}

void drawProbePlots(const Scenario& scenario, const SimulationLog& log, const Probes& probes, RunResult& result) {
  PlotRequest plot;
  plot.directory = result.out_dir;
  plot.title = scenario.name + " (" + result.metrics.solver + ")";
  plot.log = &log;
  plot.force_reference = scenario.force_reference.force_above;
  for (const auto& probe : probes.all) probe->addPlots(plot);
  const PlotResult plots = drawPlots(plot);
  result.plots = plots.files;
  result.plot_warning = plots.warning;
}

/// The closed loop, one control period at a time (docs/sandbox.md, "The loop").
class ClosedLoop {
 public:
  ClosedLoop(Controller& controller, SimulationWorld& world, ScenarioDirector& director, const Probes& probes,
             SimulationLog& log, int time_col, ControllerInputTape* tape)
      : controller_(controller), world_(world), director_(director), probes_(probes), log_(log), time_col_(time_col),
        tape_(tape), state_(controller.initialState()) {
    world.setRobotState(state_);
  }

  /// Reads the state, fires the events, solves, records the instant t, steps, records the step.
  void period(int k, double t) {
    world_.readRobotState(state_);
    if (tape_ != nullptr) tape_->beginStep(t, state_);
    director_.beforeUpdate(t);
    for (const auto& probe : probes_.all) probe->beforeUpdate(t);
    const auto t0 = std::chrono::steady_clock::now();
    const Command& cmd = controller_.update(state_, t);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    const ProbeInstant now{k, t, &state_, &cmd, us};
    double* row = log_.appendRow();
    row[time_col_] = t;
    for (const auto& probe : probes_.all) probe->recordInstant(now, row);
    world_.setTorques(cmd.tau);
    world_.step();
    for (const auto& probe : probes_.all) probe->recordStep(now, row);
    if (tape_ != nullptr) tape_->endStep(cmd);
  }

 private:
  Controller& controller_;
  SimulationWorld& world_;
  ScenarioDirector& director_;
  const Probes& probes_;
  SimulationLog& log_;
  int time_col_;
  ControllerInputTape* tape_;
  RobotState state_;
};

}  // namespace

RunResult runScenario(const std::string& scenario_path, const RunOptions& options) {
  Scenario scenario = loadScenario(scenario_path, options.overrides);
  if (options.duration > 0.0) scenario.duration = options.duration;
  ControllerOverrides overrides;
  overrides.solver = options.solver;
  std::unique_ptr<Controller> controller = Controller::fromConfig(scenario.controller, overrides);
  const double dt = controller->controlPeriod();
  const std::unique_ptr<SimulationWorld> world = buildScenarioWorld(scenario, controller->model(), dt);
  const int steps = static_cast<int>(std::llround(scenario.duration / dt));
  std::unique_ptr<RecordingForceSource> recorder;
  if (options.record_inputs != nullptr) {
    const Model& model = controller->model();
    options.record_inputs->reserve(steps, model.nq, model.nv, model.numActuated());
    recorder = std::make_unique<RecordingForceSource>(*world, *options.record_inputs);
  }
  const NormalForceSource& forces = recorder ? static_cast<const NormalForceSource&>(*recorder) : *world;
  ScenarioDirector director(scenario, *controller, *world, forces);

  SimulationLog log;
  const int time_col = log.addColumn("time");
  Probes probes = makeProbes(scenario, *controller, *world, forces, director, time_col, log);
  log.reserve(steps);

  ClosedLoop loop(*controller, *world, director, probes, log, time_col, options.record_inputs);
  const auto wall_start = std::chrono::steady_clock::now();
  const int progress_every = std::max(1, steps / 100);
  for (int k = 0; k < steps; ++k) {
    loop.period(k, k * dt);
    if (options.progress && (k % progress_every == 0)) options.progress(k * dt, scenario.duration);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  director.finish(steps * dt);
  if (options.progress) options.progress(steps * dt, scenario.duration);

  RunResult result;
  RunMetrics& m = result.metrics;
  m.scenario = scenario.name;
  m.solver = controller->solver().type();
  m.sim_time = steps * dt;
  m.wall_time = wall;
  for (const auto& probe : probes.all) probe->finish(log, m);
  result.failed_steps = probes.solver->failedSteps();
  result.first_failure = probes.solver->firstFailure();
  result.out_dir =
      options.out_dir.empty() ? (std::filesystem::path("sandbox-out") / scenario.name).string() : options.out_dir;
  writeOutputs(log, director, probes, result);
  writeSceneDescription(scenario, *controller, director, probes, result);
  if (options.replay) writeReplay(log, result);
  if (options.plots) drawProbePlots(scenario, log, probes, result);
  return result;
}

}  // namespace hierarch::sandbox
