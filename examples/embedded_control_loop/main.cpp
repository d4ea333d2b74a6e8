// An application's 1 kHz control loop on Hierarch, simulated by the SDK's own
// forward dynamics (no simulator): 2 s in which, through the Controller's
// run-time hierarchy,
//   t = 0.2 s  the priorities of elbow and end effector swap over 1 s (GHC alphas),
//   t = 1.3 s  the elbow task is deleted over 0.2 s,
//   t = 1.7 s  and inserted again over 0.2 s.
// It prints the task errors at the end of each phase and exits non-zero when
// a control step failed or the hierarchy did
// not act (the test that builds it against the installed SDK runs it).
#include <cstdio>
#include <cstdlib>
#include <string>

#include <hierarch/model/configuration.hpp>
#include <hierarch/model/forward_dynamics.hpp>
#include <hierarch/problem/controller.hpp>

namespace {

struct Sample {
  double t, end_effector, elbow, alpha;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string config = argc > 1 ? argv[1] : EXAMPLE_CONFIG;
  std::unique_ptr<hierarch::Controller> controller;
  try {
    controller = hierarch::Controller::fromFile(config);
  } catch (const std::exception& e) {  // ConfigError, ModelError, RegistryError: file:line: what
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  for (const std::string& w : controller->warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());

  const hierarch::Model& model = controller->model();
  hierarch::Data sim(model);  // the "robot": integrated with the SDK's forward dynamics
  hierarch::RobotState state = controller->initialState();
  hierarch::VectorX tau = hierarch::VectorX::Zero(model.nv), q_previous = state.q;
  const double dt = controller->controlPeriod();
  const int ee = controller->taskIndex("end_effector"), elbow = controller->taskIndex("elbow");

  Sample samples[4];
  int failed = 0, n = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * dt;
    // Run-time hierarchy changes, between two updates (they may allocate).
    if (k == 200) controller->setHierarchy({{"end_effector"}, {"elbow"}, {"posture"}}, t, 1.0);
    if (k == 1300) controller->deleteTask("elbow", t, 0.2);
    if (k == 1700) controller->insertTask("elbow", t, 0.2);

    const hierarch::Command& cmd = controller->update(state, t);  // never throws, no allocation
    if (!hierarch::isSolved(cmd.status)) ++failed;
    if (k == 200 || k == 1200 || k == 1600 || k == 2000)
      samples[n++] = {t, cmd.tasks[ee].error, cmd.tasks[elbow].error, controller->priority(elbow, ee)};

    // The robot: tau on the actuated joints, semi-implicit Euler.
    tau.segment(controller->layout().actuatedOffset(), controller->layout().numActuated()) = cmd.tau;
    hierarch::forwardDynamics(model, sim, state.q, state.v, tau);
    state.v += dt * sim.ddq;
    q_previous = state.q;  // same size: no allocation
    hierarch::integrate(model, q_previous, state.v, dt, state.q);
  }

  std::printf("%8s %16s %12s %12s\n", "t [s]", "end effector [m]", "elbow [m]", "alpha(elbow,ee)");
  const char* phase[] = {"2>1>3 (start)", "1>2>3 (after the swap)", "elbow deleted", "elbow re-inserted"};
  for (int i = 0; i < n; ++i)
    std::printf("%8.3f %16.3e %12.3e %12.3f   %s\n", samples[i].t, samples[i].end_effector, samples[i].elbow,
                samples[i].alpha, phase[i]);
  std::printf("failed steps: %d\n", failed);
  // What the hierarchy must have done: the end effector converges once on top,
  // the swap's alpha reached 1, the loop never failed.
  const bool ok = failed == 0 && samples[1].alpha > 0.999 && samples[1].end_effector < 0.5 * samples[0].end_effector;
  return ok ? 0 : 1;
}
