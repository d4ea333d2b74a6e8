#include <cstdio>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "controller_overrides.hpp"
#include "hierarch/io/json_writer.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/problem/robot_state_reader.hpp"
#include "plugin_warnings.hpp"

namespace hierarch::cli {

const char* const kSolveUsage =
    "hierarch solve CONFIG.yaml [--state STATE.yaml] [--solver NAME] [--qp NAME] [--json]\n"
    "  Builds the controller of CONFIG, solves one control instant at STATE (default: the\n"
    "  config's initial_state) and prints tau, qdd, contact wrenches, each task's residual and\n"
    "  level, the solver status, QP iterations and the solve time.\n"
    "  Solvers: weighted, hqp, ghc, ghc-quasistatic, tsid. QP backends: active-set, ipopt, nlopt.\n"
    "  Exit code 0 when the status is optimal or limit-violated (solved, a limit the solver does\n"
    "  not enforce exceeded), 1 otherwise (the message and, in --json, \"cause\" name the\n"
    "  constraint row that makes the step infeasible), 2 on bad input.\n";

namespace {

void printVector(const char* label, const VectorX& x) {
  std::printf("%-10s", label);
  for (int i = 0; i < x.size(); ++i) std::printf("%s%10.4f", i > 0 && i % 8 == 0 ? "\n          " : "", x[i]);
  std::printf("\n");
}

}  // namespace

int runSolve(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {"--json"}, {"--state", "--solver", "--qp"});
  if (cl.positional.size() != 1) throw UsageError("expects exactly one configuration file");
  const ControllerOverrides overrides = controllerOverrides(cl);
  std::unique_ptr<Controller> controller = Controller::fromFile(cl.positional[0], overrides, pluginRegistry());
  RobotState state = controller->initialState();
  if (cl.options.count("--state"))
    state = readRobotState(controller->model(), ConfigNode::loadFile(cl.option("--state", "")));
  const Command& command = controller->update(state, 0.0);
  for (const std::string& w : controller->warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());

  if (cl.has("--json")) {
    JsonWriter w;
    w.beginObject();
    w.key("tau").array(command.tau).key("qdd").array(command.qdd).key("wrenches").array(command.wrenches);
    w.key("tasks").beginArray();
    for (const TaskReport& t : command.tasks)
      w.beginObject()
          .key("name").value(t.name)
          .key("residual").value(t.residual)
          .key("objective_residual").value(t.objective_residual)
          .key("error").value(t.error)
          .key("level").value(t.level)
          .endObject();
    w.endArray();
    w.key("status").value(toString(command.status));
    w.key("warnings").beginArray();
    for (const std::string& text : controller->warnings()) w.value(text);
    w.endArray();
    if (!command.message.empty()) w.key("message").value(command.message);
    if (command.cause.constraint >= 0) {
      const Constraint& k = controller->constraint(command.cause.constraint);
      char where[96];
      k.describeInequality(command.cause.row, where, sizeof where);
      w.key("cause").beginObject()
          .key("constraint").value(k.name())
          .key("type").value(k.type())
          .key("row").value(command.cause.row)
          .key("where").value(where)
          .key("side").value(command.cause.lower ? "lower" : "upper")
          .key("by").value(command.cause.by)
          .key("level").value(command.cause.level)
          .endObject();
    }
    w.key("iterations").value(command.iterations).key("solve_time_us").value(command.solve_time_us);
    w.endObject();
    std::cout << w.str();
  } else {
    std::printf("solver %s, status %s%s%s, %d QP iterations, %.1f us\n", controller->solver().type(),
                toString(command.status), command.message.empty() ? "" : ": ", command.message.c_str(),
                command.iterations, command.solve_time_us);
    printVector("tau", command.tau);
    printVector("qdd", command.qdd);
    if (command.wrenches.size() > 0) printVector("wrenches", command.wrenches);
    std::printf("%-24s %6s %14s %14s %14s\n", "task", "level", "residual", "objective", "error");
    for (const TaskReport& t : command.tasks)
      std::printf("%-24s %6d %14.6e %14.6e %14.6e\n", t.name.c_str(), t.level, t.residual, t.objective_residual,
                  t.error);
  }
  return isSolved(command.status) ? 0 : 1;
}

}  // namespace hierarch::cli
