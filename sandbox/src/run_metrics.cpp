#include "hierarch/sandbox/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hierarch/io/json_writer.hpp"
#include "hierarch/sandbox/settled_rms.hpp"

namespace hierarch::sandbox {

void computeRunMetrics(SimulationLog& log, const MetricsColumns& c, const std::vector<PhaseRecord>& phases, double dt,
                       RunMetrics& m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int rows = log.numRows();
  m.min_obstacle_distance = c.distance >= 0 ? std::numeric_limits<double>::infinity() : nan;
  m.max_abs_joint_velocity = 0.0;
  m.max_torque_violation = 0.0;
  SettledRms force(c.force_settle);
  for (int r = 0; r < rows; ++r) {
    for (const int col : c.v) m.max_abs_joint_velocity = std::max(m.max_abs_joint_velocity, std::abs(log.at(r, col)));
    for (std::size_t k = 0; k < c.tau.size(); ++k) {
      const double excess = std::abs(log.at(r, c.tau[k])) - c.torque_limit[static_cast<int>(k)];
      if (excess > m.max_torque_violation) m.max_torque_violation = excess;
    }
    if (c.distance >= 0) m.min_obstacle_distance = std::min(m.min_obstacle_distance, log.at(r, c.distance));
    if (c.contact_force >= 0) {
      const double f = log.at(r, c.contact_force), t = log.at(r, c.time);
      force.observe(t, f > 0.0);
      if (f > 0.0 && force.settled(t)) force.add((f - c.force_reference) * (f - c.force_reference));
    }
  }
  m.contact_force_rms_error = c.contact_force < 0 ? nan : force.rms();
  m.has_wrench_estimation = c.estimated_force >= 0;
  if (m.has_wrench_estimation) {
    SettledRms estimation(c.estimation_settle);
    for (int r = 0; r < rows; ++r) {
      Vector3 e, b;
      for (int k = 0; k < 3; ++k) e[k] = log.at(r, c.estimated_force + k), b[k] = log.at(r, c.bullet_force + k);
      const bool in_contact = b.norm() > 0.0;
      estimation.observe(log.at(r, c.time), in_contact);
      if (in_contact && estimation.settled(log.at(r, c.time))) estimation.add((e - b).squaredNorm());
    }
    m.wrench_estimation_rms_error = estimation.rms();
  }

  // Jerk by second differences of the measured joint velocities:
  // dddq_k = (v_k - 2 v_{k-1} + v_{k-2}) / dt^2, integrated as sum |dddq| dt.
  double total = 0.0;
  for (int r = 0; r < rows; ++r) {
    double j = 0.0;
    if (r >= 2)
      for (const int col : c.v) j += std::abs(log.at(r, col) - 2 * log.at(r - 1, col) + log.at(r - 2, col)) / (dt * dt);
    total += j * dt;
    if (c.jerk >= 0) log.at(r, c.jerk) = j;
    if (c.jerk_integral >= 0) log.at(r, c.jerk_integral) = total;
  }
  m.integrated_jerk_total = total;

  m.phases.clear();
  for (const PhaseRecord& p : phases) {
    PhaseMetrics pm;
    pm.phase = p;
    const double from = p.t_end - 0.1 * (p.t_end - p.t_start);
    for (const auto& [task, col] : c.task_errors) {
      double sum = 0.0;
      int n = 0;
      for (int r = 0; r < rows; ++r) {
        const double t = log.at(r, c.time);
        const double e = log.at(r, col);
        if (t >= from - 1e-12 && t <= p.t_end + 1e-12 && std::isfinite(e)) sum += e, ++n;
      }
      if (n == 0)  // a phase shorter than ten periods: its last logged value
        for (int r = rows - 1; r >= 0; --r)
          if (log.at(r, c.time) <= p.t_end + 1e-12 && std::isfinite(log.at(r, col))) {
            sum = log.at(r, col), n = 1;
            break;
          }
      pm.steady_state_error.emplace_back(task, n > 0 ? sum / n : nan);
    }
    m.phases.push_back(pm);
  }
}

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
  w.key("min_obstacle_distance").value(m.min_obstacle_distance);
  w.key("max_abs_joint_velocity").value(m.max_abs_joint_velocity);
  w.key("max_torque_violation").value(m.max_torque_violation);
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
