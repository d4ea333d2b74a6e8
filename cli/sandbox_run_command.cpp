#include <cstdio>
#include <cstdlib>

#include "command_line.hpp"
#include "commands.hpp"
#include "controller_overrides.hpp"
#include "plugin_warnings.hpp"
#include "progress_bar.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/simulation_runner.hpp"
#include "hierarch/sandbox/yaml_overrides.hpp"

namespace hierarch::cli {

const char* const kSandboxRunUsage =
    "hierarch sandbox run SCENARIO.yaml [--solver NAME] [--out DIR] [--duration S] [--set PATH=VALUE]...\n"
    "                     [--no-plots] [--no-replay]\n"
    "  Runs SCENARIO in closed loop in the Bullet sandbox (docs/sandbox.md): the controller of the\n"
    "  scenario drives the simulated robot by torques each control period, the timeline and state\n"
    "  machine change targets and priorities. Writes DIR/log.csv, DIR/events.csv, DIR/metrics.json,\n"
    "  DIR/scene.json, PNG plots (gnuplot, when installed) and DIR/replay.html, the browser replay\n"
    "  (docs/replay.md; --no-replay: none). DIR defaults to sandbox-out/<scenario name>.\n"
    "  --set PATH=VALUE (repeatable) replaces a value of the scenario (PATH scenario.<keys>) or of its\n"
    "  controller (controller.<keys>) before the run; keys and list indices separated by '.', VALUE\n"
    "  in YAML, e.g. --set controller.solver.ghc.regularization=1e-6 (docs/sandbox.md, \"Sweeps\").\n"
    "  Exit code 0 when every control step was solved, 1 otherwise, 2 on bad input.\n";

int runSandboxRun(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {"--no-plots", "--no-replay"}, {"--solver", "--out", "--duration", "--set"});
  if (cl.positional.size() != 1) throw UsageError("expects exactly one scenario file");
  sandbox::RunOptions options;
  options.solver = cl.option("--solver", "");
  const PluginRegistry& registry = pluginRegistry();
  if (!options.solver.empty()) checkRegisteredType("--solver", "solver", options.solver, registry.solverTypes());
  options.out_dir = cl.option("--out", "");
  if (cl.options.count("--duration")) {
    char* end = nullptr;
    const std::string text = cl.option("--duration", "");
    options.duration = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !(options.duration > 0.0) || !(options.duration <= sandbox::kMaxScenarioDuration))
      throw UsageError("--duration expects a positive number of seconds up to " +
                       std::to_string(static_cast<int>(sandbox::kMaxScenarioDuration)) + ", got '" + text + "'");
  }
  for (const std::string& assignment : cl.values("--set")) {
    const sandbox::YamlOverride o = sandbox::parseOverrideAssignment(assignment, "--set");
    sandbox::addOverride(options.overrides, o.path, o.value, o.origin);
  }
  options.plots = !cl.has("--no-plots");
  options.replay = !cl.has("--no-replay");
  ProgressBar bar;
  options.progress = [&bar](double t, double total) { bar.update(t, total); };
  const sandbox::RunResult r = sandbox::runScenario(cl.positional[0], options);
  bar.finish();

  const sandbox::RunMetrics& m = r.metrics;
  std::printf("scenario %s, solver %s: %.3f s simulated in %.2f s wall, controller %.1f us mean / %.1f us p99 / "
              "%.1f us max, at most %d QP iterations\n",
              m.scenario.c_str(), m.solver.c_str(), m.sim_time, m.wall_time, m.mean_step_time_us, m.p99_step_time_us,
              m.max_step_time_us, m.max_qp_iterations);
  for (const sandbox::EventRecord& e : r.events) std::printf("  t = %7.3f  %s\n", e.time, e.text.c_str());
  std::printf("min obstacle distance %.5f m, max |qdot| %.5f rad/s, max torque violation %.3g, "
              "max position violation %.3g, integrated jerk %.4g\n",
              m.min_obstacle_distance, m.max_abs_joint_velocity, m.max_torque_violation, m.max_position_violation,
              m.integrated_jerk_total);
  if (r.failed_steps > 0)
    std::printf("%d control steps were not solved as posed (%d relaxed, %d with the fallback command); first at %s\n",
                r.failed_steps, m.relaxed_steps, m.fallback_steps, r.first_failure.c_str());
  for (const sandbox::PhaseMetrics& p : m.phases) {
    std::printf("phase '%s' %s [%.2f, %.2f] s, steady-state errors:", p.phase.name.c_str(), p.phase.hierarchy.c_str(),
                p.phase.t_start, p.phase.t_end);
    for (const auto& [task, e] : p.steady_state_error) std::printf(" %s %.4f", task.c_str(), e);
    std::printf("\n");
  }
  if (!r.plot_warning.empty()) std::fprintf(stderr, "warning: %s\n", r.plot_warning.c_str());
  if (!r.replay_warning.empty()) std::fprintf(stderr, "note: %s\n", r.replay_warning.c_str());
  std::printf("outputs in %s: log.csv, events.csv, metrics.json, scene.json%s%s\n", r.out_dir.c_str(),
              r.replay_html.empty() ? "" : ", replay.html", r.plots.empty() ? "" : ", plots *.png");
  return r.failed_steps == 0 ? 0 : 1;
}

}  // namespace hierarch::cli
