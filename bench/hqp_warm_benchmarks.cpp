// HQP in a control loop (issue #13: "hqp warm, 38 variables, 4-5 levels with
// bounds, neighbouring problems"). The floating-base humanoid32 (nv = 38: the
// cascade's variables once the torques are eliminated, q'' in R^38, 32 free
// after the floating-base rows), no contact, as HQP/humanoid32/N of
// hierarch-bench; 4 Cartesian position tasks and the posture, each its own
// level (5 levels); torque limits and one-period joint-velocity limits
// (limit 0.55 rad/s, period 0.02 s, |v| <= 0.5: bounds on q'' that are active
// at the optimum), and a second case on both feet (planar contacts, friction
// cones: 50 variables [q'', w]). A third case, `unbounded`, drops the limits:
// the cascade's eliminations alone (the same states and levels, QPs without
// inequality rows), the part of `free` that no warm start of the level QPs
// can remove.
// A trajectory of 64 neighbouring states (q advanced by v dt, v by a small
// smooth change, dt 1 ms) is recorded first; each iteration takes the next
// state, updates the rows untimed and times HierarchySolver::solve alone (the
// thread's CPU time, reported as the manual time), the level QPs warm from the
// previous step, as a control loop would. The CPU column is the whole iteration.
// The stack and the states: tests/solvers/saturated_humanoid_stack.hpp (also
// hqp_warm_levels_test.cpp's). Names: HqpWarm/humanoid32/{free,feet,unbounded}. Run:
//   taskset -c 1 build/bin/hierarch-bench --benchmark_filter=HqpWarm --benchmark_repetitions=3
// HIERARCH_HQP_TRACE=FILE writes the cascade's level trace (the solver's `trace:`
// option, solvers/hqp/level_trace.hpp; it allocates: for a look, not for timing),
// summarised by sandbox/sweeps/hqp_trace_summary.py FILE --phases 0,1e9 --active.
#include <benchmark/benchmark.h>

#include <time.h>

#include <cstdlib>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "solvers/saturated_humanoid_stack.hpp"

namespace hierarch {
namespace {

// The thread's CPU time: the solve's own time, also on a machine shared with other work.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

using test::SaturatedCase;

void BM_HqpWarm(benchmark::State& st, SaturatedCase which) {
  const bool feet = which == SaturatedCase::Feet;
  const char* trace = std::getenv("HIERARCH_HQP_TRACE");
  auto controller = test::saturatedHumanoid(std::string(HIERARCH_MODELS_DIR) + "/humanoid32.urdf", which, "",
                                            trace ? std::string("{trace: ") + trace + "}" : std::string());
  Controller& ctl = *controller;
  const std::vector<RobotState> states = test::neighbouringStates(ctl, 64);
  Data data(ctl.model());
  std::vector<Task*> tasks;
  std::vector<Constraint*> constraints;
  for (int i = 0; i < ctl.numTasks(); ++i) tasks.push_back(&ctl.task(i));
  for (int i = 0; i < ctl.numConstraints(); ++i) constraints.push_back(&ctl.constraint(i));
  SolverOutput out;
  out.x = VectorX::Zero(ctl.layout().size());
  std::size_t step = 0, failures = 0;
  long iterations = 0;
  for (auto _ : st) {
    const RobotState& s = states[step % states.size()];
    computeControlQuantities(ctl.model(), data, s);
    const ControlContext ctx{ctl.model(), data, s, ctl.layout(), 0.001 * static_cast<double>(step), 0.02};
    for (Task* t : tasks) t->update(ctx);
    for (Constraint* c : constraints) c->update(ctx);
    const double start = threadCpuSeconds();
    ctl.solver().solve(ctx, tasks, constraints, out);
    st.SetIterationTime(threadCpuSeconds() - start);
    benchmark::DoNotOptimize(out.x.data());
    if (out.status != SolveStatus::Optimal) ++failures;
    iterations += out.iterations;
    ++step;
  }
  st.counters["variables"] = ctl.model().nv + (feet ? 12 : 0);
  st.counters["levels"] = 5;
  st.counters["qp_iterations_per_step"] = static_cast<double>(iterations) / static_cast<double>(std::max<std::size_t>(step, 1));
  st.counters["failures"] = static_cast<double>(failures);
}

BENCHMARK_CAPTURE(BM_HqpWarm, free, SaturatedCase::Free)->Name("HqpWarm/humanoid32/free")->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_HqpWarm, feet, SaturatedCase::Feet)->Name("HqpWarm/humanoid32/feet")->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_HqpWarm, unbounded, SaturatedCase::Unbounded)
    ->Name("HqpWarm/humanoid32/unbounded")
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hierarch
