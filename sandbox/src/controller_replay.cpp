#include "hierarch/sandbox/controller_replay.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/force_task_feedback.hpp"
#include "hierarch/sandbox/scenario_director.hpp"
#include "hierarch/sandbox/simulation_runner.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch::sandbox {
namespace {

double threadCpuMicroseconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

void checkTapeFits(const ControllerInputTape& tape, const Model& model, const std::string& scenario_path) {
  if (tape.numSteps() == 0) return;
  if (tape.nq() != model.nq || tape.nv() != model.nv)
    throw std::invalid_argument("replay of " + scenario_path + ": the tape holds states of nq = " +
                                std::to_string(tape.nq()) + ", nv = " + std::to_string(tape.nv()) +
                                ", the scenario's robot has nq = " + std::to_string(model.nq) +
                                ", nv = " + std::to_string(model.nv));
}

}  // namespace

double ReplayResult::stepTimeQuantile(double p) const {
  if (step_cpu_us.empty()) return 0.0;
  std::vector<double> sorted = step_cpu_us;
  std::sort(sorted.begin(), sorted.end());
  const double rank = std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(sorted.size()));
  const std::size_t index = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  return sorted[std::min(index, sorted.size() - 1)];
}

double ReplayResult::maxStepTime() const {
  return step_cpu_us.empty() ? 0.0 : *std::max_element(step_cpu_us.begin(), step_cpu_us.end());
}

int ReplayResult::maxIterations() const {
  return iterations.empty() ? 0 : *std::max_element(iterations.begin(), iterations.end());
}

ReplayResult replayController(const std::string& scenario_path, const ControllerInputTape& tape,
                              const ReplayOptions& options) {
  const Scenario scenario = loadScenario(scenario_path, options.overrides);
  ControllerOverrides overrides;
  overrides.solver = options.solver;
  const std::unique_ptr<Controller> controller = Controller::fromConfig(scenario.controller, overrides);
  checkTapeFits(tape, controller->model(), scenario_path);
  // The world is built (the director and the force tasks resolve their frames
  // and objects in it) but never stepped: the forces come from the tape.
  const std::unique_ptr<SimulationWorld> world =
      buildScenarioWorld(scenario, controller->model(), controller->controlPeriod());
  TapeForceSource forces(tape);
  ScenarioDirector director(scenario, *controller, *world, forces);
  SimulationLog log;
  const int time_col = log.addColumn("time");
  ForceTaskFeedback feedback(scenario, *controller, *world, forces, director, log);
  const int steps = tape.numSteps();
  log.reserve(steps);

  ReplayResult result;
  result.step_cpu_us.reserve(steps);
  result.iterations.reserve(steps);
  RobotState state = controller->initialState();
  for (int k = 0; k < steps; ++k) {
    const double t = tape.time(k);
    tape.readState(k, state);
    forces.beginStep(k);
    director.beforeUpdate(t);
    feedback.beforeUpdate(t);
    const double t0 = threadCpuMicroseconds();
    const Command& cmd = controller->update(state, t);
    const double us = threadCpuMicroseconds() - t0;
    double* row = log.appendRow();
    row[time_col] = t;
    const ProbeInstant now{k, t, &state, &cmd, us};
    feedback.recordInstant(now, row);
    feedback.recordStep(now, row);
    forces.endStep();
    result.step_cpu_us.push_back(us);
    result.iterations.push_back(cmd.iterations);
    if (!isSolved(cmd.status)) ++result.failed_steps;
    const double diff = cmd.tau.size() != tape.torques(k).size() ? std::numeric_limits<double>::infinity()
                        : cmd.tau.size() == 0                    ? 0.0
                                                                 : (cmd.tau - tape.torques(k)).cwiseAbs().maxCoeff();
    result.max_torque_difference = std::max(result.max_torque_difference, diff);
  }
  result.mismatched_steps = forces.mismatchedSteps();
  return result;
}

}  // namespace hierarch::sandbox
