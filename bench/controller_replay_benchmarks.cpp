// Controller replay (issue #13, docs/performance.md "Controller replay"): a
// shipped scenario is run once in the Bullet sandbox while its controller's
// inputs are recorded (ControllerInputTape), then replayed through
// Controller::update alone, with the warm starts of the run. One benchmark
// iteration is one whole replay from a fresh controller; its time is the sum
// of the updates' CPU time, and the counters give the distribution of one
// update: p50_us, p99_us, max_us, mean_us (CPU time of the thread), and the
// QP iterations per update (max_iterations, mean_iterations). A replay that
// does not reproduce its run's torques bit for bit is an error.
// Names: Replay/<scenario>/<solver>[-<variant>] (a variant runs with one
// override, e.g. ghc-uniform: the paper's uniform regularisation). Run (about
// 5 minutes; the recording runs
// of Bullet come first and are not timed):
//   taskset -c 1 build/bin/hierarch-replay-bench --benchmark_format=json > replay.json
// HIERARCH_REPLAY_DURATION=<s> shortens every scenario (a quick look).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>

#include "hierarch/sandbox/controller_replay.hpp"
#include "hierarch/sandbox/simulation_runner.hpp"

namespace hierarch::sandbox {
namespace {

std::string scenarioPath(const std::string& file) { return std::string(HIERARCH_SCENARIOS_DIR) + "/" + file; }

/// `set`: one "PATH=VALUE" override ("" = none), as `sandbox run --set`.
ScenarioOverrides overridesOf(const std::string& set) {
  ScenarioOverrides o;
  if (set.empty()) return o;
  const YamlOverride v = parseOverrideAssignment(set, "bench");
  addOverride(o, v.path, v.value, "bench");
  return o;
}

/// The recording of a scenario under a solver and an override, made at first use.
const ControllerInputTape& recording(const std::string& file, const std::string& solver, const std::string& set) {
  static std::map<std::string, std::unique_ptr<ControllerInputTape>> tapes;
  std::unique_ptr<ControllerInputTape>& tape = tapes[file + "|" + solver + "|" + set];
  if (tape) return *tape;
  tape = std::make_unique<ControllerInputTape>();
  RunOptions options;
  options.solver = solver;
  options.plots = false;
  options.replay = false;
  options.overrides = overridesOf(set);
  if (const char* d = std::getenv("HIERARCH_REPLAY_DURATION")) options.duration = std::atof(d);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("hierarch-replay-bench-" + std::to_string(getpid())) / (file + "-" + solver);
  options.out_dir = dir.string();
  options.record_inputs = tape.get();
  runScenario(scenarioPath(file), options);
  std::filesystem::remove_all(dir.parent_path());
  return *tape;
}

void replay(benchmark::State& st, const std::string& file, const std::string& solver, const std::string& set) {
  const ControllerInputTape& tape = recording(file, solver, set);
  ReplayOptions options;
  options.solver = solver;
  options.overrides = overridesOf(set);
  ReplayResult r;
  for (auto _ : st) {
    r = replayController(scenarioPath(file), tape, options);
    st.SetIterationTime(1e-6 * std::accumulate(r.step_cpu_us.begin(), r.step_cpu_us.end(), 0.0));
  }
  if (r.max_torque_difference > 0.0 || r.mismatched_steps > 0) {
    st.SkipWithError(("the replay did not reproduce its run: max |tau - tau_run| = " +
                      std::to_string(r.max_torque_difference) + ", " + std::to_string(r.mismatched_steps) +
                      " periods read other contact forces")
                         .c_str());
    return;
  }
  const double steps = static_cast<double>(r.step_cpu_us.size());
  st.counters["steps"] = steps;
  st.counters["p50_us"] = r.stepTimeQuantile(0.50);
  st.counters["p99_us"] = r.stepTimeQuantile(0.99);
  st.counters["max_us"] = r.maxStepTime();
  st.counters["mean_us"] = std::accumulate(r.step_cpu_us.begin(), r.step_cpu_us.end(), 0.0) / steps;
  st.counters["max_iterations"] = r.maxIterations();
  st.counters["mean_iterations"] = std::accumulate(r.iterations.begin(), r.iterations.end(), 0.0) / steps;
  st.counters["failed_steps"] = r.failed_steps;
}

void registerReplays() {
  struct Case {
    const char* name;
    const char* file;
    const char* solver;  // "" = the scenario's own
    const char* set = "";  // one override, "PATH=VALUE"
  };
  static const Case kCases[] = {
      {"h1_table_push/ghc", "h1_table_push_ghc_t003.yaml", ""},
      // The paper's uniform regularisation: what the filtered profile costs.
      {"h1_table_push/ghc-uniform", "h1_table_push_ghc_t003.yaml", "",
       "controller.solver.ghc.regularization_profile=uniform"},
      {"h1_table_push/ghc-quasistatic", "h1_table_push_t003.yaml", ""},
      {"h2a_com_sinusoid/tsid", "h2a_com_sinusoid.yaml", ""},
      {"h2b_arms_on_table/tsid", "h2b_arms_on_table.yaml", ""},
      {"h3_min_torque_f0/tsid", "h3_min_torque_f0.yaml", ""},
      {"k1_priority_switching/ghc", "k1_priority_switching.yaml", ""},
      // The paper's single QP: what the strict cascade costs where bounds are active.
      {"k1_priority_switching/ghc-paper", "k1_priority_switching.yaml", "",
       "controller.solver.ghc.under_active_bounds=paper"},
      {"k3_ghc_vs_hqp/ghc", "k3_ghc_vs_hqp.yaml", ""},
      {"k3_ghc_vs_hqp/hqp", "k3_ghc_vs_hqp.yaml", "hqp"},
  };
  for (const Case& c : kCases)
    benchmark::RegisterBenchmark((std::string("Replay/") + c.name).c_str(),
                                 [c](benchmark::State& st) { replay(st, c.file, c.solver, c.set); })
        ->UseManualTime()
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
}

const bool registered = (registerReplays(), true);

}  // namespace
}  // namespace hierarch::sandbox
