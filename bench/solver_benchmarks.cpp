// Hierarchy solvers on the GHC paper's Fig. 16 set-up: the equation of motion,
// a posture task with a random goal and N random 3-D Cartesian tasks on random
// frames, each task its own level (posture lowest). Only the solver's solve()
// is timed: the tasks and constraints are updated once, beforehand.
// Names: Solver/robot/N, robot one of kuka_lwr4 (fixed, N = 0..4),
// humanoid32 (floating base, no contact, N = 0..6), humanoid32_fixed (N = 0..6).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <sstream>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"

namespace hierarch {
namespace {

struct SolverCase {
  std::unique_ptr<Controller> controller;
  std::unique_ptr<Data> data;
  RobotState state;
  std::vector<Task*> tasks;
  std::vector<Constraint*> constraints;
  SolverOutput out;
};

std::unique_ptr<SolverCase> makeCase(const std::string& solver, const std::string& robot, int n) {
  const bool humanoid = robot != "kuka_lwr4";
  const bool floating = robot == "humanoid32";
  const std::string urdf = std::string(HIERARCH_MODELS_DIR) + (humanoid ? "/humanoid32.urdf" : "/kuka_lwr4.urdf");
  const Model model = buildModelFromUrdfFile(urdf);
  std::mt19937 rng(1234 + n);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  std::vector<std::string> frames;
  for (const Frame& f : model.frames)
    if (f.name.find("root") == std::string::npos && f.name != "world" && f.name.find("base") == std::string::npos)
      frames.push_back(f.name);
  std::ostringstream y;
  y << "robot: {urdf: " << urdf << ", base: " << (floating ? "floating" : "fixed") << "}\ntasks:\n";
  std::string levels;
  for (int i = 0; i < n; ++i) {
    y << "  - {name: c" << i << ", type: cartesian, frame: " << frames[rng() % frames.size()] << ", target: [" << U(-0.5, 0.5)
      << ", " << U(-0.5, 0.5) << ", " << U(0.1, 1.0) << "], kp: " << U(10, 100) << "}\n";
    levels += "[c" + std::to_string(i) + "], ";
  }
  y << "  - {name: posture, type: posture, kp: " << U(5, 50) << "}\n"
    << "constraints:\n  - {name: dynamics, type: equation-of-motion}\n"
    << "levels: [" << levels << "[posture]]\n"
    << "solver: {type: " << solver << (solver == "tsid" ? "" : ", " + solver + ": {regularization: 1.0e-8}") << "}\n";
  auto c = std::make_unique<SolverCase>();
  c->controller = Controller::fromConfig(ConfigNode::loadString(y.str(), "bench.yaml"));
  Controller& ctl = *c->controller;
  c->data = std::make_unique<Data>(ctl.model());
  c->state = ctl.initialState();
  const int first = floating ? 7 : 0;
  for (int k = first; k < ctl.model().nq; ++k) c->state.q[k] += U(-0.4, 0.4);
  for (int k = 0; k < ctl.model().nv; ++k) c->state.v[k] = U(-0.5, 0.5);
  VectorX target = ctl.task("posture").target();
  for (int k = 0; k < target.size(); ++k) target[k] += U(-0.5, 0.5);
  ctl.task("posture").setTarget(target);
  computeControlQuantities(ctl.model(), *c->data, c->state);
  const ControlContext ctx{ctl.model(), *c->data, c->state, ctl.layout(), 0.0, 0.001};
  for (int i = 0; i < ctl.numTasks(); ++i) c->tasks.push_back(&ctl.task(i)), c->tasks.back()->update(ctx);
  c->constraints.push_back(&ctl.constraint("dynamics"));
  c->constraints.back()->update(ctx);
  c->out.x = VectorX::Zero(ctl.layout().size());
  return c;
}

void runSolver(benchmark::State& st, const std::string& solver, const std::string& robot, int n) {
  auto c = makeCase(solver, robot, n);
  Controller& ctl = *c->controller;
  const ControlContext ctx{ctl.model(), *c->data, c->state, ctl.layout(), 0.0, 0.001};
  for (auto _ : st) {
    ctl.solver().solve(ctx, c->tasks, c->constraints, c->out);
    benchmark::DoNotOptimize(c->out.x.data());
  }
  if (c->out.status != SolveStatus::Optimal) st.SkipWithError(toString(c->out.status));
  st.counters["qp_iterations"] = c->out.iterations;
}

const bool registered = [] {
  const std::pair<const char*, const char*> solvers[] = {{"HQP", "hqp"}, {"TSID", "tsid"}, {"Weighted", "weighted"}};
  const std::pair<const char*, int> robots[] = {{"kuka_lwr4", 4}, {"humanoid32", 6}, {"humanoid32_fixed", 6}};
  for (const auto& s : solvers)
    for (const auto& r : robots)
      for (int n = 0; n <= r.second; ++n) {
        const std::string name = std::string(s.first) + "/" + r.first + "/" + std::to_string(n);
        const std::string solver = s.second, robot = r.first;
        benchmark::RegisterBenchmark(name.c_str(), [solver, robot, n](benchmark::State& st) { runSolver(st, solver, robot, n); })
            ->Unit(benchmark::kMicrosecond);
      }
  return true;
}();

}  // namespace
}  // namespace hierarch
