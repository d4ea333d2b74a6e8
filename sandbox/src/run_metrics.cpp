#include "hierarch/sandbox/run_metrics.hpp"

#include "hierarch/io/json_writer.hpp"

namespace hierarch::sandbox {

namespace {

/// "key": {name: value, ...}
void writeNamedValues(JsonWriter& w, const char* key, const std::vector<std::pair<std::string, double>>& values) {
  w.key(key).beginObject();
  for (const auto& [name, value] : values) w.key(name).value(value);
  w.endObject();
}

}  // namespace

std::string metricsJson(const RunMetrics& m) {
  JsonWriter w;
  w.beginObject();
  w.key("scenario").value(m.scenario);
  w.key("solver").value(m.solver);
  w.key("sim_time").value(m.sim_time);
  w.key("wall_time").value(m.wall_time);
  w.key("mean_step_time_us").value(m.mean_step_time_us);
  w.key("max_step_time_us").value(m.max_step_time_us);
  w.key("p99_step_time_us").value(m.p99_step_time_us);
  w.key("max_qp_iterations").value(m.max_qp_iterations);
  w.key("min_obstacle_distance").value(m.min_obstacle_distance);
  w.key("max_abs_joint_velocity").value(m.max_abs_joint_velocity);
  w.key("max_torque_violation").value(m.max_torque_violation);
  w.key("max_position_violation").value(m.max_position_violation);
  w.key("failed_steps").value(m.failed_steps);
  w.key("relaxed_steps").value(m.relaxed_steps);
  w.key("fallback_steps").value(m.fallback_steps);
  w.key("integrated_jerk_total").value(m.integrated_jerk_total);
  w.key("contact_force_rms_error").value(m.contact_force_rms_error);
  if (m.has_wrench_estimation) w.key("wrench_estimation_rms_error").value(m.wrench_estimation_rms_error);
  if (!m.wrench_estimation_per_contact.empty())
    writeNamedValues(w, "wrench_estimation_rms_error_per_contact", m.wrench_estimation_per_contact);
  if (m.has_arm_forces) {
    w.key("arm_force_rms_error").value(m.arm_force_rms_error);
    writeNamedValues(w, "arm_force_rms_error_per_contact", m.arm_force_per_contact);
  }
  if (m.has_force_tasks) {
    w.key("force_rms_error").value(m.force_rms_error);
    w.key("force_peak_error_after_transition").value(m.force_peak_error_after_transition);
    w.key("force_steady_time").value(m.force_steady_time);
  }
  if (m.has_pushes) {
    w.key("pushes_judged").value(m.pushes_judged);
    w.key("pushes_survived").value(m.pushes_survived);
    w.key("push_largest_survived_per_direction").beginArray();
    for (const double x : m.push_largest_survived) w.value(x);
    w.endArray();
    w.key("push_smallest_not_survived").value(m.push_smallest_failed);
  }
  if (m.has_feet) {
    w.key("com_rms_error").value(m.com_rms_error);
    w.key("min_cop_margin").value(m.min_cop_margin);
    w.key("max_foot_slip").value(m.max_foot_slip);
    w.key("fell").value(m.fell);
    w.key("mean_torque_norm").value(m.mean_torque_norm);
    w.key("max_torque_norm").value(m.max_torque_norm);
    w.key("max_abs_foot_moment_x").value(m.max_abs_foot_moment_x);
  }
  w.key("phases").beginArray();
  for (const PhaseMetrics& p : m.phases) {
    w.beginObject();
    w.key("name").value(p.phase.name);
    w.key("hierarchy").value(p.phase.hierarchy);
    w.key("t_start").value(p.phase.t_start);
    w.key("t_end").value(p.phase.t_end);
    writeNamedValues(w, "steady_state_error", p.steady_state_error);
    w.endObject();
  }
  w.endArray();
  w.endObject();
  return w.str() + "\n";
}

}  // namespace hierarch::sandbox
