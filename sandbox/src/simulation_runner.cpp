#include "hierarch/sandbox/simulation_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "hierarch/config/closest_name.hpp"
#include "hierarch/estimation/contact_wrench_estimator.hpp"
#include "hierarch/model/model_error.hpp"
#include "hierarch/model/urdf_model_builder.hpp"
#include "hierarch/model/center_of_mass.hpp"
#include "hierarch/model/kinematics.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/controller_config_tasks.hpp"
#include "hierarch/sandbox/force_task_feedback.hpp"
#include "hierarch/sandbox/gnuplot_plots.hpp"
#include "hierarch/sandbox/scenario_director.hpp"
#include "hierarch/sandbox/settled_rms.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch::sandbox {
namespace {


/// The controller's constraint node of a type ("" name when absent).
ConfigNode constraintOfType(const ConfigNode& controller, const std::string& type) {
  const YAML::Node list = controller.yaml()["constraints"];
  if (list.IsSequence())
    for (const YAML::Node& c : list)
      if (c.IsMap() && c["type"].IsScalar() && c["type"].as<std::string>() == type)
        return ConfigNode(c, controller.file(), "constraint");
  return ConfigNode();
}

/// Per actuated joint: the URDF value, replaced by a constraint's `limit`
/// override (a number, a list per actuated joint, or {joint: value}).
VectorX jointBounds(const Model& model, const VectorX& urdf_values, const ConfigNode& constraint) {
  const int na = model.numActuated(), off = model.actuatedOffset();
  VectorX out = urdf_values.segment(off, na);
  if (!constraint.valid() || !constraint.has("limit")) return out;
  const YAML::Node limit = constraint.yaml()["limit"];
  if (limit.IsScalar()) {
    out.setConstant(limit.as<double>());
  } else if (limit.IsSequence()) {
    for (int k = 0; k < na && k < static_cast<int>(limit.size()); ++k) out[k] = limit[k].as<double>();
  } else if (limit.IsMap()) {
    for (const auto& kv : limit) {
      const int body = model.jointBodyIndex(kv.first.as<std::string>());
      out[model.bodies[body].idx_v - off] = kv.second.as<double>();
    }
  }
  return out;
}

struct Obstacle {
  bool present = false;
  int link = -2;
  std::string frame;
  Vector3 normal = Vector3::UnitZ();
  double offset = 0.0, min_distance = 0.0;
};

}  // namespace

RunResult runScenario(const std::string& scenario_path, const RunOptions& options) {
  Scenario scenario = loadScenario(scenario_path);
  if (options.duration > 0.0) scenario.duration = options.duration;
  ControllerOverrides overrides;
  overrides.solver = options.solver;
  std::unique_ptr<Controller> controller = Controller::fromConfig(scenario.controller, overrides);
  const Model& model = controller->model();
  const double dt = controller->controlPeriod();

  SimulationOptions sim_options;
  sim_options.period = dt;
  sim_options.gravity = scenario.gravity;
  SimulationWorld world(model, model.source, sim_options);
  for (const SceneObjectSpec& spec : scenario.scene) {
    if (world.objectIndex(spec.name) >= 0)
      throw ConfigError(scenario.file + ":" + std::to_string(spec.line) + ": scene object '" + spec.name +
                        "' declared twice");
    world.addObject(spec);
  }
  // `robot_colliders:` primitives on the robot's links (before any contact link is looked up).
  for (const RobotColliderSpec& c : scenario.robot_colliders) {
    if (world.robotLink(c.frame) < -1) {
      std::vector<std::string> frames;
      for (const Frame& f : model.frames) frames.push_back(f.name);
      c.node.failAt("frame", "unknown robot frame '" + c.frame + "'" + closestNameSuffix(c.frame, frames));
    }
    world.addRobotCollider(c);
  }
  std::vector<std::string> object_names;
  for (int i = 0; i < world.numObjects(); ++i) object_names.push_back(world.object(i).name);
  auto frame_link = [&](const ConfigNode& node, const std::string& frame) {
    const int link = world.robotLink(frame);
    if (link < -1) node.failAt("frame", "unknown robot frame '" + frame + "'");
    return link;
  };
  auto contact_link = [&](const ConfigNode& node, const std::string& frame) {
    const int link = world.robotContactLink(frame);
    if (link < -1) node.failAt("frame", "unknown robot frame '" + frame + "'");
    return link;
  };
  auto object_index = [&](const ConfigNode& node, const std::string& name) {
    const int o = world.objectIndex(name);
    if (o < 0) node.failAt("object", "unknown scene object '" + name + "'" + closestNameSuffix(name, object_names));
    return o;
  };

  // Obstacle distance: the scenario's `obstacle` plane, else the controller's obstacle-plane constraint.
  Obstacle obstacle;
  if (scenario.has_obstacle) {
    obstacle.present = true;
    obstacle.frame = scenario.obstacle_frame;
    obstacle.link = frame_link(scenario.obstacle_node, obstacle.frame);
    const int o = object_index(scenario.obstacle_node, scenario.obstacle_object);
    if (world.object(o).type != SceneObjectSpec::Type::Plane)
      scenario.obstacle_node.failAt("object", "'" + scenario.obstacle_object + "' is not a plane");
    obstacle.normal = world.object(o).normal;
    obstacle.offset = world.object(o).offset;
  } else if (const ConfigNode c = constraintOfType(scenario.controller, "obstacle-plane"); c.valid()) {
    obstacle.present = true;
    obstacle.frame = c.get<std::string>("frame");
    obstacle.link = frame_link(c, obstacle.frame);
    obstacle.normal = c.vector("normal", 3).normalized();
    obstacle.offset = c.get<double>("offset", 0.0);
    obstacle.min_distance = c.get<double>("min_distance", 0.0);
  }
  int force_link = -2, force_object = -1;
  if (scenario.has_force_reference) {
    force_link = contact_link(scenario.force_reference_node, scenario.force_reference.frame);
    force_object = object_index(scenario.force_reference_node, scenario.force_reference.object);
  }
  std::string tracked = scenario.tracked_frame.empty()
                            ? (obstacle.present ? obstacle.frame : firstCartesianFrame(scenario.controller))
                            : scenario.tracked_frame;
  const int tracked_link = tracked.empty() ? -2 : world.robotLink(tracked);
  if (!scenario.tracked_frame.empty() && tracked_link < -1)
    scenario.root.failAt("ee_frame", "unknown robot frame '" + tracked + "'");

  // F/T sensors (Bullet joint feedback) and the contact-wrench estimation on their readings.
  std::vector<std::string> ft_joints = scenario.ft_sensors;
  if (scenario.has_wrench_estimation && scenario.estimation_contacts.empty() &&
      std::find(ft_joints.begin(), ft_joints.end(), scenario.estimation_sensor) == ft_joints.end())
    ft_joints.push_back(scenario.estimation_sensor);
  for (const std::string& j : ft_joints) {
    try {
      world.addFtSensor(j);
    } catch (const std::exception& e) {
      (scenario.ft_sensors_node.valid() ? scenario.ft_sensors_node : scenario.wrench_estimation_node).fail(e.what());
    }
  }
  std::unique_ptr<Model> estimation_model;
  std::unique_ptr<ContactWrenchEstimator> estimator;
  std::unique_ptr<Data> estimation_data;
  int estimation_frame = -1, estimation_object = -1;
  // The list form: every listed contact, estimated together from all sensors.
  struct EstimatedContact {
    int frame = -1, link = -2, object = -1;
    int est_col = -1, bullet_col = -1;  ///< first of 3 columns each
    SettledRms error;
  };
  std::vector<EstimatedContact> estimated;
  const bool estimation_list = !scenario.estimation_contacts.empty();
  if (estimation_list) {
    std::vector<ContactSpec> specs;
    for (const EstimationContactSpec& c : scenario.estimation_contacts) {
      EstimatedContact e{-1, -2, -1, -1, -1, SettledRms(scenario.estimation_settle)};
      e.link = contact_link(c.node, c.frame);
      e.object = object_index(c.node, c.object);
      estimated.push_back(e);
      specs.push_back({c.frame, c.type == "wrench" ? ContactType::Wrench : ContactType::Force});
    }
    try {
      UrdfModelOptions split;
      split.base = model.base == BaseType::Fixed ? UrdfModelOptions::Base::Fixed : UrdfModelOptions::Base::Floating;
      split.sensor_joints = ft_joints;
      estimation_model = std::make_unique<Model>(buildModelFromUrdfFile(model.source, split));
      estimator = std::make_unique<ContactWrenchEstimator>(*estimation_model, ft_joints, specs);
    } catch (const std::exception& e) {
      scenario.wrench_estimation_node.fail(e.what());
    }
    estimation_data = std::make_unique<Data>(*estimation_model);
    for (std::size_t i = 0; i < estimated.size(); ++i)
      estimated[i].frame = estimation_model->frameIndex(scenario.estimation_contacts[i].frame);
  } else if (scenario.has_wrench_estimation) {
    const ConfigNode& node = scenario.wrench_estimation_node;
    estimation_object = object_index(node, scenario.estimation_object);
    try {
      UrdfModelOptions split;
      split.base = model.base == BaseType::Fixed ? UrdfModelOptions::Base::Fixed : UrdfModelOptions::Base::Floating;
      split.sensor_joints = ft_joints;
      estimation_model = std::make_unique<Model>(buildModelFromUrdfFile(model.source, split));
      estimator = std::make_unique<ContactWrenchEstimator>(
          *estimation_model, ft_joints,
          std::vector<ContactSpec>{{scenario.estimation_frame,
                                    scenario.estimation_type == "wrench" ? ContactType::Wrench : ContactType::Force}});
    } catch (const std::exception& e) {
      node.fail(e.what());
    }
    estimation_data = std::make_unique<Data>(*estimation_model);
    estimation_frame = estimation_model->frameIndex(scenario.estimation_frame);
  }
  Matrix6X ft_readings(6, world.numFtSensors());
  const VectorX zero_qdd = VectorX::Zero(model.nv);
  RobotState measured;
  measured.q = VectorX::Zero(model.nq);
  measured.v = VectorX::Zero(model.nv);

  ScenarioDirector director(scenario, *controller, world);

  // --- Log columns ---------------------------------------------------------
  SimulationLog log;
  MetricsColumns mc;
  mc.time = log.addColumn("time");
  const int phase_col = log.addColumn("phase");
  std::vector<int> q_cols, v_cols, tau_cols, qdd_cols;
  for (int i = 0; i < model.nq; ++i) {
    std::string name = "q" + std::to_string(i);
    for (const Body& b : model.bodies)
      if (b.nq == 1 && b.idx_q == i) name = "q_" + b.joint_name;
    q_cols.push_back(log.addColumn(name));
  }
  for (int i = 0; i < model.nv; ++i) v_cols.push_back(log.addColumn("v_" + model.velocity_names[i]));
  for (int k = 0; k < model.numActuated(); ++k)
    tau_cols.push_back(log.addColumn("tau_" + model.velocity_names[model.actuatedOffset() + k]));
  // The commanded accelerations (the realised ones are the differences of the v_ columns).
  for (int i = 0; i < model.nv; ++i) qdd_cols.push_back(log.addColumn("qdd_" + model.velocity_names[i]));
  const std::vector<std::string> task_names = configTaskNames(scenario.controller);
  std::vector<int> err_cols;
  for (const std::string& t : task_names) {
    err_cols.push_back(log.addColumn("err_" + t));
    mc.task_errors.emplace_back(t, err_cols.back());
  }
  struct AlphaColumn {
    int i, j, col;
  };
  std::vector<AlphaColumn> alpha_cols;
  if (director.isGhc())
    for (int i = 0; i < controller->numTasks(); ++i)
      for (int j = i; j < controller->numTasks(); ++j)
        alpha_cols.push_back({i, j, log.addColumn("alpha_" + controller->task(i).name() + "_" + controller->task(j).name())});
  std::vector<int> force_cols;
  for (int o = 0; o < world.numObjects(); ++o) force_cols.push_back(log.addColumn("force_" + world.object(o).name));
  std::vector<int> table_cols;
  for (int o = 0; o < world.numObjects(); ++o)
    if (world.springTable(o)) table_cols.push_back(log.addColumn("table_height_" + world.object(o).name));
  if (obstacle.present) mc.distance = log.addColumn("obstacle_distance");
  if (scenario.has_force_reference) mc.contact_force = log.addColumn("contact_force");
  mc.force_reference = scenario.force_reference.force_above;
  mc.force_settle = scenario.force_settle;
  std::vector<int> ft_cols;
  for (const std::string& j : scenario.ft_sensors)
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) ft_cols.push_back(log.addColumn("ft_" + j + "_" + c));
  for (std::size_t i = 0; i < estimated.size(); ++i) {
    const std::string& f = scenario.estimation_contacts[i].frame;
    estimated[i].est_col = log.addColumn("estimated_force_" + f + "_x");
    log.addColumn("estimated_force_" + f + "_y");
    log.addColumn("estimated_force_" + f + "_z");
    estimated[i].bullet_col = log.addColumn("bullet_force_" + f + "_x");
    log.addColumn("bullet_force_" + f + "_y");
    log.addColumn("bullet_force_" + f + "_z");
  }
  // Arm force regulation: Bullet's normal force of each arm against its set value.
  struct ArmForce {
    int link = -2, object = -1, col = -1;
    SettledRms error;
  };
  std::vector<ArmForce> arm_forces;
  for (const ArmForceSpec& a : scenario.arm_forces) {
    ArmForce af{-2, -1, -1, SettledRms(a.settle)};
    af.link = contact_link(a.node, a.frame);
    af.object = object_index(a.node, a.object);
    af.col = log.addColumn("arm_force_" + a.frame);
    arm_forces.push_back(af);
  }
  if (estimator && !estimation_list) {
    mc.estimated_force = log.addColumn("estimated_force_x");
    log.addColumn("estimated_force_y");
    log.addColumn("estimated_force_z");
    mc.bullet_force = log.addColumn("bullet_force_x");
    log.addColumn("bullet_force_y");
    log.addColumn("bullet_force_z");
    mc.estimation_settle = scenario.estimation_settle;
  }
  ForceTaskFeedback force_tasks(scenario, *controller, world, director, log);
  const int ee_x = tracked_link >= -1 ? log.addColumn("ee_x") : -1;
  const int ee_y = tracked_link >= -1 ? log.addColumn("ee_y") : -1;
  const int ee_z = tracked_link >= -1 ? log.addColumn("ee_z") : -1;
  const int contacts_col = log.addColumn("robot_contact_points");
  const int iterations_col = log.addColumn("qp_iterations");
  const int step_col = log.addColumn("step_time_us");
  const int status_col = log.addColumn("status_ok");
  mc.jerk = log.addColumn("jerk_abs");
  mc.jerk_integral = log.addColumn("jerk_integral");
  for (int k = 0; k < model.numActuated(); ++k) {
    mc.v.push_back(v_cols[model.actuatedOffset() + k]);
    mc.tau.push_back(tau_cols[k]);
  }
  mc.torque_limit = jointBounds(model, model.effort_limit, constraintOfType(scenario.controller, "torque-limits"));
  const VectorX velocity_bound =
      jointBounds(model, model.velocity_limit, constraintOfType(scenario.controller, "joint-velocity-limits"));

  // Balancing: per foot its frame, Bullet link, contact variable and columns.
  struct FootColumns {
    int frame = -1, link = -2, wrench = -1;
    double half_x = 0.0, half_y = 0.0, center_x = 0.0, center_y = 0.0;
    int cop_x = -1, cop_y = -1, fz = -1, mx = -1, margin = -1;
    Vector3 initial = Vector3::Zero();
  };
  std::vector<FootColumns> feet;
  int com_y_col = -1, com_ref_y_col = -1, tau_norm_col = -1, com_task = -1;
  for (const FootSpec& f : scenario.feet) {
    FootColumns fc;
    fc.frame = model.frameIndex(f.frame);
    if (fc.frame < 0) f.node.failAt("frame", "unknown robot frame '" + f.frame + "'");
    fc.link = contact_link(f.node, f.frame);
    for (const ContactVariable& cv : controller->layout().contacts())
      if (cv.frame == fc.frame && cv.dimension == 6) fc.wrench = cv.offset - controller->layout().wrenchOffset();
    fc.half_x = f.size_x / 2, fc.half_y = f.size_y / 2;
    fc.center_x = f.center_x, fc.center_y = f.center_y;
    fc.cop_x = log.addColumn("cop_x_" + f.frame);
    fc.cop_y = log.addColumn("cop_y_" + f.frame);
    fc.fz = log.addColumn("fz_" + f.frame);
    fc.mx = log.addColumn("mx_" + f.frame);
    fc.margin = log.addColumn("cop_margin_" + f.frame);
    feet.push_back(fc);
  }
  Data kin(model);
  if (!feet.empty()) {
    com_task = controller->taskIndex(scenario.com_task);
    if (com_task < 0 || std::string(controller->task(com_task).type()) != "com" ||
        controller->task(com_task).dimension() != controller->task(com_task).fullDimension())
      scenario.root.failAt("com_task", "no CoM task '" + scenario.com_task + "' (type com, 3-D or horizontal, no selection)");
    com_y_col = log.addColumn("com_y");
    com_ref_y_col = log.addColumn("com_ref_y");
    tau_norm_col = log.addColumn("tau_norm");
  }
  double com_sq = 0.0, tau_sum = 0.0, base_z0 = 0.0, base_z_min = 0.0;

  const int steps = static_cast<int>(std::llround(scenario.duration / dt));
  log.reserve(steps);

  // Task error column -> index in Command::tasks, recomputed when the task set changes.
  std::vector<int> err_source(task_names.size(), -1);
  int structure_seen = -1;

  // --- The loop ------------------------------------------------------------
  RobotState state = controller->initialState();
  world.setRobotState(state);
  RunResult result;
  double step_sum = 0.0, step_max = 0.0;
  const auto wall_start = std::chrono::steady_clock::now();
  const int progress_every = std::max(1, steps / 100);
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    world.readRobotState(state);
    director.beforeUpdate(t);
    force_tasks.feed();
    const auto t0 = std::chrono::steady_clock::now();
    const Command& cmd = controller->update(state, t);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    step_sum += us;
    step_max = std::max(step_max, us);
    if (cmd.status != SolveStatus::Optimal && result.failed_steps++ == 0)
      result.first_failure = "t = " + std::to_string(t) + " s: " + toString(cmd.status) + ": " + cmd.message;
    world.setTorques(cmd.tau);
    world.step();

    if (director.structureVersion() != structure_seen) {
      structure_seen = director.structureVersion();
      for (std::size_t c = 0; c < task_names.size(); ++c) {
        err_source[c] = -1;
        for (std::size_t s = 0; s < cmd.tasks.size(); ++s)
          if (cmd.tasks[s].name == task_names[c]) err_source[c] = static_cast<int>(s);
      }
    }
    double* row = log.appendRow();
    row[mc.time] = t;
    row[phase_col] = director.currentPhase();
    for (int i = 0; i < model.nq; ++i) row[q_cols[i]] = state.q[i];
    for (int i = 0; i < model.nv; ++i) row[v_cols[i]] = state.v[i];
    for (int i = 0; i < model.numActuated(); ++i) row[tau_cols[i]] = cmd.tau[i];
    for (int i = 0; i < model.nv; ++i) row[qdd_cols[i]] = cmd.qdd[i];
    for (std::size_t c = 0; c < err_cols.size(); ++c)
      if (err_source[c] >= 0) row[err_cols[c]] = cmd.tasks[err_source[c]].error;
    for (const AlphaColumn& a : alpha_cols) row[a.col] = director.alphas().value(a.i, a.j, t);
    for (int o = 0; o < world.numObjects(); ++o) row[force_cols[o]] = world.normalContactForce(SimulationWorld::kAllLinks, o);
    for (int o = 0, n = 0; o < world.numObjects(); ++o)
      if (const SpringTable* table = world.springTable(o)) row[table_cols[n++]] = table->height();
    if (obstacle.present)
      row[mc.distance] = obstacle.normal.dot(world.linkPose(obstacle.link).translation) - obstacle.offset;
    if (scenario.has_force_reference) row[mc.contact_force] = world.normalContactForce(force_link, force_object);
    force_tasks.record(t, row);
    for (int k = 0; k < world.numFtSensors(); ++k) ft_readings.col(k) = world.ftReading(k);
    for (std::size_t c = 0; c < ft_cols.size(); ++c) row[ft_cols[c]] = ft_readings(c % 6, static_cast<int>(c / 6));
    for (std::size_t i = 0; i < arm_forces.size(); ++i) {
      ArmForce& a = arm_forces[i];
      const double fn = world.normalContactForce(a.link, a.object);
      row[a.col] = fn;
      a.error.observe(t, fn > 0.0);  // from settle s after the first contact, in contact or not
      const double e = fn - scenario.arm_forces[i].value;
      if (a.error.settled(t)) a.error.add(e * e);
    }
    if (estimator && estimation_list) {
      world.readRobotState(measured);
      estimator->estimate(measured.q, measured.v, zero_qdd, ft_readings);
      forwardKinematics(*estimation_model, *estimation_data, measured.q);
      for (std::size_t i = 0; i < estimated.size(); ++i) {
        EstimatedContact& c = estimated[i];
        const Vector3 f = estimation_data->oMf[c.frame].rotation * estimator->contactWrench(static_cast<int>(i)).head<3>();
        const Vector3 b = world.contactForce(c.link, c.object);
        for (int a = 0; a < 3; ++a) row[c.est_col + a] = f[a], row[c.bullet_col + a] = b[a];
        const bool in_contact = b.norm() > 0.0;
        c.error.observe(t, in_contact);
        if (in_contact && c.error.settled(t)) c.error.add((f - b).squaredNorm());
      }
    } else if (estimator) {
      // The state the readings belong to (after the step); static: q'' = 0.
      world.readRobotState(measured);
      estimator->estimate(measured.q, measured.v, zero_qdd, ft_readings);
      forwardKinematics(*estimation_model, *estimation_data, measured.q);
      const Vector3 f = estimation_data->oMf[estimation_frame].rotation * estimator->contactWrench(0).head<3>();
      const Vector3 b = world.contactForce(SimulationWorld::kAllLinks, estimation_object);
      for (int i = 0; i < 3; ++i) row[mc.estimated_force + i] = f[i], row[mc.bullet_force + i] = b[i];
    }
    if (ee_x >= 0) {
      const Vector3 p = world.linkPose(tracked_link).translation;
      row[ee_x] = p.x(), row[ee_y] = p.y(), row[ee_z] = p.z();
    }
    row[contacts_col] = world.robotContactPoints();
    row[iterations_col] = cmd.iterations;
    row[step_col] = us;
    row[status_col] = cmd.status == SolveStatus::Optimal ? 1.0 : 0.0;
    if (!feet.empty()) {
      forwardKinematics(model, kin, state.q);
      const Vector3& com = centerOfMass(model, kin, state.q);
      const VectorX& e = controller->task(com_task).error();
      const double tn = cmd.tau.norm();
      row[com_y_col] = com.y();
      row[com_ref_y_col] = com.y() + e[1];
      row[tau_norm_col] = tn;
      com_sq += e.squaredNorm();
      tau_sum += tn;
      RunMetrics& m = result.metrics;
      m.max_torque_norm = std::max(m.max_torque_norm, tn);
      if (k == 0) base_z0 = base_z_min = state.q[2], m.min_cop_margin = std::numeric_limits<double>::infinity();
      base_z_min = std::min(base_z_min, state.q[2]);
      for (FootColumns& f : feet) {
        const Transform& X = kin.oMf[f.frame];
        if (k == 0) f.initial = X.translation;
        m.max_foot_slip = std::max(m.max_foot_slip, (X.translation - f.initial).head<2>().norm());
        Vector3 cop = X.translation;
        const double fn = world.linkCenterOfPressure(f.link, cop);
        const Vector3 local = X.rotation.transpose() * (cop - X.translation);
        const double margin =
            std::min(f.half_x - std::abs(local.x() - f.center_x), f.half_y - std::abs(local.y() - f.center_y));
        row[f.cop_x] = fn > 0.0 ? local.x() : std::numeric_limits<double>::quiet_NaN();
        row[f.cop_y] = fn > 0.0 ? local.y() : std::numeric_limits<double>::quiet_NaN();
        row[f.margin] = fn > 0.0 ? margin : std::numeric_limits<double>::quiet_NaN();
        if (fn > 0.0) m.min_cop_margin = std::min(m.min_cop_margin, margin);
        row[f.fz] = f.wrench >= 0 ? cmd.wrenches[f.wrench + 2] : 0.0;
        row[f.mx] = f.wrench >= 0 ? cmd.wrenches[f.wrench + 3] : 0.0;
        if (f.wrench >= 0) m.max_abs_foot_moment_x = std::max(m.max_abs_foot_moment_x, std::abs(cmd.wrenches[f.wrench + 3]));
      }
    }
    if (options.progress && (k % progress_every == 0)) options.progress(t, scenario.duration);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  director.finish(steps * dt);
  if (options.progress) options.progress(steps * dt, scenario.duration);

  // --- Outputs -------------------------------------------------------------
  RunMetrics& m = result.metrics;
  m.scenario = scenario.name;
  m.solver = controller->solver().type();
  m.sim_time = steps * dt;
  m.wall_time = wall;
  m.mean_step_time_us = steps > 0 ? step_sum / steps : 0.0;
  m.max_step_time_us = step_max;
  computeRunMetrics(log, mc, director.phases(), dt, m);
  force_tasks.finish(m);
  // Per contact: (frame of specs[i], rms of channels[i].error); returns the pooled rms.
  auto perContactRms = [](const auto& specs, const auto& channels, std::vector<std::pair<std::string, double>>& out) {
    SettledRms pooled;
    for (std::size_t i = 0; i < channels.size(); ++i) {
      out.emplace_back(specs[i].frame, channels[i].error.rms());
      pooled.pool(channels[i].error);
    }
    return pooled.rms();
  };
  if (estimation_list) {
    m.has_wrench_estimation = true;
    m.wrench_estimation_rms_error = perContactRms(scenario.estimation_contacts, estimated, m.wrench_estimation_per_contact);
  }
  if (!arm_forces.empty()) {
    m.has_arm_forces = true;
    m.arm_force_rms_error = perContactRms(scenario.arm_forces, arm_forces, m.arm_force_per_contact);
  }
  if (!feet.empty()) {
    m.has_feet = true;
    m.com_rms_error = steps > 0 ? std::sqrt(com_sq / steps) : 0.0;
    m.mean_torque_norm = steps > 0 ? tau_sum / steps : 0.0;
    m.fell = base_z0 - base_z_min > 0.2;
    if (std::isinf(m.min_cop_margin)) m.min_cop_margin = std::numeric_limits<double>::quiet_NaN();
  }

  result.out_dir = options.out_dir.empty() ? (std::filesystem::path("sandbox-out") / scenario.name).string() : options.out_dir;
  std::filesystem::create_directories(result.out_dir);
  const std::filesystem::path dir(result.out_dir);
  result.log_csv = (dir / "log.csv").string();
  result.events_csv = (dir / "events.csv").string();
  result.metrics_json = (dir / "metrics.json").string();
  log.writeCsv(result.log_csv);
  {
    std::ofstream events(result.events_csv);
    events << "time,event\n";
    for (const EventRecord& e : director.events()) {
      std::string text = e.text;
      for (char& c : text)
        if (c == '"') c = '\'';
      events << e.time << ",\"" << text << "\"\n";
    }
    events << m.sim_time << ",\"end\"\n";
  }
  std::ofstream(result.metrics_json) << metricsJson(m);
  result.events = director.events();

  if (options.plots) {
    PlotRequest plot;
    plot.directory = result.out_dir;
    plot.title = scenario.name + " (" + m.solver + ")";
    plot.log = &log;
    plot.task_errors = err_cols;
    plot.ghc = director.isGhc();
    std::vector<int> varying_existence;
    for (const AlphaColumn& a : alpha_cols) {
      if (a.i != a.j) plot.alphas.push_back(a.col);
      bool varies = false;
      for (int r = 1; r < log.numRows() && !varies; ++r) varies = log.at(r, a.col) != log.at(0, a.col);
      if (varies && (force_tasks.feeds(controller->task(a.i).name()) || force_tasks.feeds(controller->task(a.j).name())))
        plot.force_alphas.push_back(a.col);
      if (varies && a.i == a.j) varying_existence.push_back(a.col);
    }
    if (plot.force_alphas.empty() && !varying_existence.empty()) {
      plot.force_alphas = varying_existence;
      plot.force_alphas_title = "alpha_ii that change (tasks inserted and deleted)";
    }
    plot.task_forces = force_tasks.forceColumns();
    plot.task_force_references = force_tasks.referenceColumns();
    plot.velocities = mc.v;
    plot.torques = mc.tau;
    plot.velocity_limit = velocity_bound;
    plot.torque_limit = mc.torque_limit;
    plot.ee_x = ee_x;
    plot.ee_z = ee_z;
    plot.ee_frame = tracked;
    plot.distance = mc.distance;
    plot.min_distance = obstacle.min_distance;
    plot.contact_force = mc.contact_force;
    plot.estimated_force = mc.estimated_force;
    plot.bullet_force = mc.bullet_force;
    plot.force_reference = mc.force_reference;
    plot.jerk_integral = mc.jerk_integral;
    plot.com_y = com_y_col, plot.com_ref_y = com_ref_y_col, plot.tau_norm = tau_norm_col;
    for (std::size_t i = 0; i < arm_forces.size(); ++i) {
      plot.arm_forces.push_back(arm_forces[i].col);
      plot.arm_force_values.push_back(scenario.arm_forces[i].value);
    }
    for (const EstimatedContact& c : estimated) {
      plot.estimated_forces.push_back(c.est_col);
      plot.bullet_forces.push_back(c.bullet_col);
    }
    for (const FootColumns& f : feet) plot.cop_y.push_back(f.cop_y), plot.moment_x.push_back(f.mx);
    const PlotResult plots = drawPlots(plot);
    result.plots = plots.files;
    result.plot_warning = plots.warning;
  }
  return result;
}

}  // namespace hierarch::sandbox
