#pragma once
// The contact forces of the step as arrows: per scene object with contact,
// the robot links that touch it, the strongest `kSlots` first, each as the
// total force on the link (normal and friction, world axes, N) and the
// normal-impulse-weighted mean of its contact points (world):
// contact_<object>_<k>_{fx,fy,fz,px,py,pz}, NaN in the slots left empty. For
// the replay page's arrows; no metrics.
#include <string>
#include <vector>

#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/simulation_world.hpp"

namespace hierarch::sandbox {

class LinkContactProbe : public Probe {
 public:
  static constexpr int kSlots = 4;
  LinkContactProbe(const SimulationWorld& world, SimulationLog& log);
  void recordStep(const ProbeInstant& now, double* row) override;
  void describeReplay(ReplayChannels& channels) const override;

 private:
  struct ObjectColumns {
    int object = -1;
    std::string name;
    int first_col = -1;  ///< slot k, component c (fx fy fz px py pz): first_col + 6 k + c
  };
  /// Writes the strongest contacts of per_link_ into the object's slots.
  void writeSlots(const ObjectColumns& o, double* row);
  const SimulationWorld& world_;
  std::vector<ObjectColumns> objects_;
  std::vector<SimulationWorld::LinkContact> per_link_;
  std::vector<char> taken_;  ///< per link: already in a slot of this row
};

}  // namespace hierarch::sandbox
