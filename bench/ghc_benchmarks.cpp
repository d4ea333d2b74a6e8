// The GHC paper's computation-time set-up (Liu, Tan & Padois, §VI.A, Fig. 16):
// the equation of motion, a posture task with a random goal and N random 3-D
// Cartesian position tasks (random frames, random goals), strict levels in a
// random order, solved by the `ghc` solver with the built-in active-set QP.
// Names: GHC/kuka_lwr4/N (fixed base, N = 0..4), GHC/humanoid32_fixed/N and
// GHC/humanoid32/N (floating base on two planar foot contacts), N = 0..6; the
// number of tasks is N + 1. The time is one Controller::update (kinematics,
// task and constraint rows, projectors, QP). Also GhcQuasiStatic/h1_table_push:
// scenario H1's controller, and Ghc/h1_table_push: H1 under the dynamic ghc
// (h1_ghc_controller.yaml) with the right palm's contact on. Run:
//   build/bin/hierarch-ghc-bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"

namespace hierarch {
namespace {

struct Setup {
  const char* name;
  const char* urdf;
  bool floating, contacts;
  std::vector<const char*> frames;
};

const Setup kSetups[] = {
    {"kuka_lwr4", "kuka_lwr4", false, false, {"lwr_ee", "lwr_elbow", "lwr_link_2", "lwr_link_4", "lwr_link_6"}},
    {"humanoid32_fixed", "humanoid32", false, false, {"l_hand", "r_hand", "head", "l_forearm", "r_forearm", "l_sole", "r_sole"}},
    {"humanoid32", "humanoid32", true, true, {"l_hand", "r_hand", "head", "l_forearm", "r_forearm", "chest_link"}},
};

std::unique_ptr<Controller> makeController(const Setup& s, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::ostringstream y;
  y << "robot: {urdf: " << HIERARCH_MODELS_DIR << "/" << s.urdf << ".urdf, base: " << (s.floating ? "floating" : "fixed")
    << "}\n";
  if (s.floating) y << "initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}\n";
  y << "tasks:\n  - {name: posture, type: posture, kp: 30, kd: 20}\n";
  std::vector<const char*> frames = s.frames;
  std::shuffle(frames.begin(), frames.end(), rng);
  for (int k = 0; k < n; ++k)
    y << "  - {name: t" << k << ", type: cartesian, frame: " << frames[k] << ", mode: position, kp: 30, kd: 20}\n";
  y << "constraints:\n  - {name: dynamics, type: equation-of-motion}\n";
  if (s.contacts)
    y << "  - {name: lf, type: contact, frame: l_sole, contact_type: planar}\n"
         "  - {name: rf, type: contact, frame: r_sole, contact_type: planar}\n";
  std::vector<std::string> names{"posture"};
  for (int k = 0; k < n; ++k) names.push_back("t" + std::to_string(k));
  std::shuffle(names.begin(), names.end(), rng);
  y << "levels: [";
  for (std::size_t k = 0; k < names.size(); ++k) y << (k ? ", [" : "[") << names[k] << "]";
  y << "]\nsolver: {type: ghc, ghc: {regularization: 1.0e-6}}\n";
  auto c = Controller::fromConfig(ConfigNode::loadString(y.str(), "bench.yaml"));
  VectorX posture(c->model().nv - (s.floating ? 6 : 0));
  for (int k = 0; k < posture.size(); ++k) posture[k] = 0.5 * u(rng);
  c->task("posture").setTarget(posture);
  Data d(c->model());
  forwardKinematics(c->model(), d, c->initialState().q);
  for (int k = 0; k < n; ++k) {
    Vector3 goal = d.oMf[c->model().frameIndex(frames[k])].translation;
    for (int a = 0; a < 3; ++a) goal[a] += 0.1 * u(rng);
    c->task("t" + std::to_string(k)).setTarget(goal);
  }
  return c;
}

void BM_Ghc(benchmark::State& state, const Setup* setup) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937 rng(1234 + n);
  // A few random problems, cycled.
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int k = 0; k < 4; ++k) controllers.push_back(makeController(*setup, n, rng));
  std::vector<RobotState> states;
  for (auto& c : controllers) {
    RobotState s = c->initialState();
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    for (int k = setup->floating ? 7 : 0; k < c->model().nq; ++k) s.q[k] += u(rng);
    for (int k = 0; k < c->model().nv; ++k) s.v[k] = u(rng);
    states.push_back(s);
    c->update(s, 0.0);
  }
  std::size_t i = 0, failures = 0;
  for (auto _ : state) {
    const Command& cmd = controllers[i % 4]->update(states[i % 4], 0.0);
    if (cmd.status != SolveStatus::Optimal) ++failures;
    benchmark::DoNotOptimize(cmd.tau.data());
    ++i;
  }
  state.counters["tasks"] = n + 1;
  state.counters["failures"] = static_cast<double>(failures);
}

// One of scenario H1's controllers, its joints perturbed by +-0.02 rad (seed
// 7), `prepare` setting it up as in the right hand's contact: the time of one
// Controller::update.
template <typename Prepare>
void timeTablePushController(benchmark::State& state, const std::string& file, Prepare prepare) {
  auto c = Controller::fromFile(std::string(HIERARCH_MODELS_DIR) + "/../scenarios/" + file);
  RobotState s = c->initialState();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (int k = 7; k < c->model().nq; ++k) s.q[k] += u(rng);
  prepare(*c);
  c->update(s, 0.0);
  std::size_t failures = 0;
  for (auto _ : state) {
    const Command& cmd = c->update(s, 0.0);
    if (cmd.status != SolveStatus::Optimal) ++failures;
    benchmark::DoNotOptimize(cmd.tau.data());
  }
  state.counters["tasks"] = c->numTasks();
  state.counters["failures"] = static_cast<double>(failures);
}

// Scenario H1's controller (docs/results.md): the quasi-static GHC on the
// humanoid standing on two feet with 11 tasks (CoM, hands' positions, forces
// and orientations, head, posture, two sole-moment wrench tasks), the force
// tasks inserted and raised above the position tasks as in contact.
void BM_GhcQuasiStaticTablePush(benchmark::State& state) {
  timeTablePushController(state, "h1_controller.yaml", [](Controller& c) {
    c.solver().setPriority(c.taskIndex("rh_force"), c.taskIndex("rh_pos"), 0.0);
    c.task("rh_force").setMeasurement(VectorX::Constant(1, 25.0));
  });
}
BENCHMARK(BM_GhcQuasiStaticTablePush)->Name("GhcQuasiStatic/h1_table_push")->Unit(benchmark::kMillisecond);

// H1 under the dynamic ghc (docs/results.md): 7 motion tasks (CoM, hands'
// positions and orientations, head, posture), the palms' wrench set-points,
// as in the right palm's contact: its point contact enabled, its position task
// deleted, its set-point at 30 N.
void BM_GhcTablePush(benchmark::State& state) {
  timeTablePushController(state, "h1_ghc_controller.yaml", [](Controller& c) {
    c.setConstraintEnabled("rh_contact", true);
    const int position = c.taskIndex("rh_pos");
    c.solver().setPriority(position, position, 1.0);
    c.task("rh_push").setTarget(Vector3(0.0, 0.0, 30.0));
  });
}
BENCHMARK(BM_GhcTablePush)->Name("Ghc/h1_table_push")->Unit(benchmark::kMillisecond);

int registerAll() {
  for (const Setup& s : kSetups) {
    const int max_n = std::string(s.name) == "kuka_lwr4" ? 4 : 6;
    auto* b = benchmark::RegisterBenchmark((std::string("GHC/") + s.name).c_str(), BM_Ghc, &s);
    b->DenseRange(0, max_n)->Unit(benchmark::kMillisecond);
  }
  return 0;
}
const int kRegistered = registerAll();

}  // namespace
}  // namespace hierarch
