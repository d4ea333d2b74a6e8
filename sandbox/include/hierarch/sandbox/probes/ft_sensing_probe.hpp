#pragma once
// F/T sensing and contact-wrench estimation (`ft_sensors:`,
// `wrench_estimation:`; docs/sandbox.md, docs/estimation.md). It adds the
// sensors to the world; after each step it logs their readings
// (ft_<joint>_{fx..mz}) and runs the ContactWrenchEstimator on them at the
// state the readings belong to (after the step; static, q'' = 0), beside
// Bullet's contact force of the step, in world axes:
//   single form  estimated_force_{x,y,z}, bullet_force_{x,y,z} (one contact, one sensor)
//   list form    estimated_force_<frame>_{x,y,z}, bullet_force_<frame>_{x,y,z}
//                (every listed contact, estimated together from all sensors).
// Metrics: wrench_estimation_rms_error (the list form pools its contacts and
// writes wrench_estimation_rms_error_per_contact), the rms of |estimated -
// Bullet| over the periods in contact from `settle` s after the first contact.
#include <memory>
#include <string>
#include <vector>

#include "hierarch/estimation/contact_wrench_estimator.hpp"
#include "hierarch/model/data.hpp"
#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/probes/scene_lookup.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/settled_rms.hpp"

namespace hierarch::sandbox {

class FtSensingProbe : public Probe {
 public:
  /// nullptr when the scenario has neither sensors nor an estimation.
  static std::unique_ptr<FtSensingProbe> create(const Scenario& scenario, const Model& model, SimulationWorld& world,
                                                SimulationLog& log);
  void recordStep(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  void addPlots(PlotRequest& plot) const override;

 private:
  struct Contact {
    std::string name;  ///< the contact frame (list form) or "" (single form)
    int frame = -1;    ///< in the estimation model
    int link = SimulationWorld::kAllLinks, object = -1;  ///< Bullet's side
    int est_col = -1, bullet_col = -1;  ///< first of 3 columns each
    SettledRms error;
  };
  FtSensingProbe(const Scenario& scenario, const Model& model, SimulationWorld& world, SimulationLog& log);
  /// Adds every sensor to the world (the estimation's sensor too).
  void addSensors(const Scenario& scenario, SimulationWorld& world);
  void addContacts(const Scenario& scenario, const SceneLookup& scene, SimulationLog& log);
  /// The estimator on the model split at the sensor joints.
  void buildEstimator(const Scenario& scenario, const Model& model, const std::vector<ContactSpec>& contacts);

  const SimulationWorld& world_;
  std::vector<std::string> sensor_joints_;
  std::vector<int> ft_cols_;
  Matrix6X readings_;
  std::unique_ptr<Model> estimation_model_;
  std::unique_ptr<Data> estimation_data_;
  std::unique_ptr<ContactWrenchEstimator> estimator_;
  std::vector<Contact> contacts_;
  bool list_form_ = false;
  RobotState measured_;
  VectorX zero_qdd_;
};

}  // namespace hierarch::sandbox
