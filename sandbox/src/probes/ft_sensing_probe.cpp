#include "hierarch/sandbox/probes/ft_sensing_probe.hpp"

#include <algorithm>

#include "hierarch/model/kinematics.hpp"
#include "hierarch/model/urdf_model_builder.hpp"

namespace hierarch::sandbox {

std::unique_ptr<FtSensingProbe> FtSensingProbe::create(const Scenario& scenario, const Model& model,
                                                       SimulationWorld& world, SimulationLog& log) {
  if (scenario.ft_sensors.empty() && !scenario.has_wrench_estimation && scenario.estimation_contacts.empty())
    return nullptr;
  return std::unique_ptr<FtSensingProbe>(new FtSensingProbe(scenario, model, world, log));
}

FtSensingProbe::FtSensingProbe(const Scenario& scenario, const Model& model, SimulationWorld& world,
                               SimulationLog& log)
    : world_(world), list_form_(!scenario.estimation_contacts.empty()), zero_qdd_(VectorX::Zero(model.nv)) {
  addSensors(scenario, world);
  readings_.resize(6, world.numFtSensors());
  measured_.q = VectorX::Zero(model.nq);
  measured_.v = VectorX::Zero(model.nv);
  for (const std::string& j : scenario.ft_sensors)
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) ft_cols_.push_back(log.addColumn("ft_" + j + "_" + c));
  if (!list_form_ && !scenario.has_wrench_estimation) return;
  addContacts(scenario, SceneLookup(world), log);
  std::vector<ContactSpec> specs;
  if (list_form_)
    for (const EstimationContactSpec& c : scenario.estimation_contacts)
      specs.push_back({c.frame, c.type == "wrench" ? ContactType::Wrench : ContactType::Force});
  else
    specs.push_back({scenario.estimation_frame,
                     scenario.estimation_type == "wrench" ? ContactType::Wrench : ContactType::Force});
  buildEstimator(scenario, model, specs);
  for (std::size_t i = 0; i < contacts_.size(); ++i) contacts_[i].frame = estimation_model_->frameIndex(specs[i].frame);
}

void FtSensingProbe::addSensors(const Scenario& scenario, SimulationWorld& world) {
  sensor_joints_ = scenario.ft_sensors;
  if (scenario.has_wrench_estimation && scenario.estimation_contacts.empty() &&
      std::find(sensor_joints_.begin(), sensor_joints_.end(), scenario.estimation_sensor) == sensor_joints_.end())
    sensor_joints_.push_back(scenario.estimation_sensor);
  for (const std::string& j : sensor_joints_) {
    try {
      world.addFtSensor(j);
    } catch (const std::exception& e) {
      (scenario.ft_sensors_node.valid() ? scenario.ft_sensors_node : scenario.wrench_estimation_node).fail(e.what());
    }
  }
}

void FtSensingProbe::addContacts(const Scenario& scenario, const SceneLookup& scene, SimulationLog& log) {
  auto add = [&](const std::string& name, int link, int object) {
    Contact c{name, -1, link, object, -1, -1, SettledRms(scenario.estimation_settle)};
    const std::string suffix = name.empty() ? "" : name + "_";
    c.est_col = log.addColumn("estimated_force_" + suffix + "x");
    log.addColumn("estimated_force_" + suffix + "y");
    log.addColumn("estimated_force_" + suffix + "z");
    c.bullet_col = log.addColumn("bullet_force_" + suffix + "x");
    log.addColumn("bullet_force_" + suffix + "y");
    log.addColumn("bullet_force_" + suffix + "z");
    contacts_.push_back(c);
  };
  if (!list_form_) {
    add("", SimulationWorld::kAllLinks, scene.object(scenario.wrench_estimation_node, scenario.estimation_object));
    return;
  }
  for (const EstimationContactSpec& c : scenario.estimation_contacts) {
    const int link = scene.contactLink(c.node, c.frame);
    add(c.frame, link, scene.object(c.node, c.object));
  }
}

void FtSensingProbe::buildEstimator(const Scenario& scenario, const Model& model,
                                    const std::vector<ContactSpec>& contacts) {
  try {
    UrdfModelOptions split;
    split.base = model.base == BaseType::Fixed ? UrdfModelOptions::Base::Fixed : UrdfModelOptions::Base::Floating;
    split.sensor_joints = sensor_joints_;
    estimation_model_ = std::make_unique<Model>(buildModelFromUrdfFile(model.source, split));
    estimator_ = std::make_unique<ContactWrenchEstimator>(*estimation_model_, sensor_joints_, contacts);
  } catch (const std::exception& e) {
    scenario.wrench_estimation_node.fail(e.what());
  }
  estimation_data_ = std::make_unique<Data>(*estimation_model_);
}

void FtSensingProbe::recordStep(const ProbeInstant& now, double* row) {
  for (int k = 0; k < world_.numFtSensors(); ++k) readings_.col(k) = world_.ftReading(k);
  for (std::size_t c = 0; c < ft_cols_.size(); ++c) row[ft_cols_[c]] = readings_(c % 6, static_cast<int>(c / 6));
  if (!estimator_) return;
  // The state the readings belong to (after the step); static: q'' = 0.
  world_.readRobotState(measured_);
  estimator_->estimate(measured_.q, measured_.v, zero_qdd_, readings_);
  forwardKinematics(*estimation_model_, *estimation_data_, measured_.q);
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    Contact& c = contacts_[i];
    const Vector3 f = estimation_data_->oMf[c.frame].rotation * estimator_->contactWrench(static_cast<int>(i)).head<3>();
    const Vector3 b = world_.contactForce(c.link, c.object);
    for (int a = 0; a < 3; ++a) row[c.est_col + a] = f[a], row[c.bullet_col + a] = b[a];
    const bool in_contact = b.norm() > 0.0;
    c.error.observe(now.t, in_contact);
    if (in_contact && c.error.settled(now.t)) c.error.add((f - b).squaredNorm());
  }
}

void FtSensingProbe::finish(SimulationLog&, RunMetrics& m) {
  if (!estimator_) return;
  m.has_wrench_estimation = true;
  if (!list_form_) {
    m.wrench_estimation_rms_error = contacts_[0].error.rms();
    return;
  }
  SettledRms pooled;
  for (const Contact& c : contacts_) {
    m.wrench_estimation_per_contact.emplace_back(c.name, c.error.rms());
    pooled.pool(c.error);
  }
  m.wrench_estimation_rms_error = pooled.rms();
}

void FtSensingProbe::addPlots(PlotRequest& plot) const {
  if (!estimator_) return;
  if (!list_form_) {
    plot.estimated_force = contacts_[0].est_col;
    plot.bullet_force = contacts_[0].bullet_col;
    return;
  }
  for (const Contact& c : contacts_) {
    plot.estimated_forces.push_back(c.est_col);
    plot.bullet_forces.push_back(c.bullet_col);
  }
}

}  // namespace hierarch::sandbox
