#include "hierarch/sandbox/force_task_feedback.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hierarch/config/closest_name.hpp"
#include "hierarch/sandbox/controller_queries.hpp"

namespace hierarch::sandbox {

ForceTaskFeedback::ForceTaskFeedback(const Scenario& scenario, Controller& controller, const SimulationWorld& world,
                                     const NormalForceSource& forces,
                                     const ScenarioDirector& director, SimulationLog& log)
    : controller_(controller), forces_(forces), director_(director), dt_(controller.controlPeriod()) {
  std::vector<std::string> objects;
  for (int o = 0; o < world.numObjects(); ++o) objects.push_back(world.object(o).name);
  std::vector<std::string> names;
  for (int k = 0; k < controller.numTasks(); ++k) names.push_back(controller.task(k).name());
  for (const ForceTaskSpec& spec : scenario.force_tasks) {
    const int index = controller.taskIndex(spec.task);
    if (index < 0)
      spec.node.failAt("task", "unknown task '" + spec.task + "'" + closestNameSuffix(spec.task, names));
    Channel c;
    c.task = spec.task;
    const std::string frame = spec.frame.empty() ? taskKey(controller, spec.task, "frame") : spec.frame;
    if (frame.empty()) spec.node.failAt("frame", "missing: the task has no frame to take");
    c.link = world.robotContactLink(frame);
    if (c.link < -1) spec.node.failAt("frame", "unknown robot frame '" + frame + "'");
    c.object = world.objectIndex(spec.object);
    if (c.object < 0)
      spec.node.failAt("object", "unknown scene object '" + spec.object + "'" + closestNameSuffix(spec.object, objects));
    c.wrench = controller.task(index).isWrenchTask();
    if (!c.wrench && controller.task(index).measurementSize() != 1)
      spec.node.failAt("task", "task '" + spec.task + "' (type " + controller.task(index).type() +
                                   ") takes no force measurement; use a task of type force or wrench");
    c.settle = spec.settle;
    // First-order low-pass y += a (x - y), a = dt / (tau + dt): Bullet's contact
    // impulses jump by tens of N for single steps when contact points change.
    c.smoothing = spec.filter > 0.0 ? dt_ / (spec.filter + dt_) : 1.0;
    for (const std::string& name : spec.states)
      for (std::size_t k = 0; k < scenario.states.size(); ++k)
        if (scenario.states[k].name == name) c.states.push_back(static_cast<int>(k));
    c.col_force = log.addColumn("force_" + spec.task);
    c.col_ref = log.addColumn("force_ref_" + spec.task);
    c.col_state = log.addColumn("force_state_" + spec.task);
    channels_.push_back(c);
  }
}

std::vector<int> ForceTaskFeedback::forceColumns() const {
  std::vector<int> out;
  for (const Channel& c : channels_) out.push_back(c.col_force);
  return out;
}

std::vector<int> ForceTaskFeedback::referenceColumns() const {
  std::vector<int> out;
  for (const Channel& c : channels_) out.push_back(c.col_ref);
  return out;
}

bool ForceTaskFeedback::feeds(const std::string& task) const {
  return std::any_of(channels_.begin(), channels_.end(), [&](const Channel& c) { return c.task == task; });
}

void ForceTaskFeedback::beforeUpdate(double) {
  for (Channel& c : channels_) {
    const int index = controller_.taskIndex(c.task);
    if (index >= 0 && !c.wrench) controller_.task(index).setMeasurement(c.measured);
    c.fed = c.measured[0];
  }
}

void ForceTaskFeedback::recordStep(const ProbeInstant& now, double* row) {
  const double t = now.t;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (Channel& c : channels_) {
    c.measured[0] += c.smoothing * (forces_.normalContactForce(c.link, c.object) - c.measured[0]);
    const int index = controller_.taskIndex(c.task);
    // Under GHC a deleted task is present (alpha_ii = 1; the state below says
    // whether it counts); under the other solvers it acts no more.
    const bool present = index >= 0 && (director_.isGhc() || !controller_.isDeleted(index));
    if (present && !c.present) c.added_at = t;
    c.present = present;
    // The reference of this period without Task::target() (which allocates):
    // the force task's error is F_ref - (the measurement fed before the update).
    double ref = nan;
    if (present && c.wrench) {
      const VectorX& b = controller_.task(index).vector();
      ref = b.head(std::min<Eigen::Index>(3, b.size())).norm();
    } else if (present) {
      ref = c.fed + controller_.task(index).error()[0];
    }
    int state = 0;
    const bool counted =
        c.states.empty() || std::find(c.states.begin(), c.states.end(), director_.currentState()) != c.states.end();
    if (counted && !c.in_states) c.entered_states = t;
    c.in_states = counted;
    if (present && counted) {
      if (c.wrench) {
        state = t < c.entered_states + c.settle ? 1 : 2;
      } else if (director_.isGhc()) {
        const AlphaView a = director_.alphas();
        if (a.target(index, index) == 0.0 && a.value(index, index, t) == 0.0)
          state = t < a.lastChange(index) + c.settle ? 1 : 2;
      } else {
        state = t < c.added_at + c.settle ? 1 : 2;
      }
    }
    const double e = c.measured[0] - ref;
    if (state == 2) steady_sq_ += e * e, ++steady_n_;
    if (state == 1) peak_ = std::max(peak_, std::abs(e)), ++settling_n_;
    row[c.col_force] = c.measured[0];
    row[c.col_ref] = ref;
    row[c.col_state] = state;
  }
}

void ForceTaskFeedback::finish(SimulationLog&, RunMetrics& m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.has_force_tasks = !channels_.empty();
  m.force_rms_error = steady_n_ > 0 ? std::sqrt(steady_sq_ / steady_n_) : nan;
  m.force_peak_error_after_transition = settling_n_ > 0 ? peak_ : nan;
  m.force_steady_time = steady_n_ * dt_;
}

void ForceTaskFeedback::addPlots(PlotRequest& plot) const {
  plot.task_forces = forceColumns();
  plot.task_force_references = referenceColumns();
}

}  // namespace hierarch::sandbox
