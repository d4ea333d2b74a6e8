#include "hierarch/sandbox/probes/link_contact_probe.hpp"

#include <algorithm>
#include <limits>

namespace hierarch::sandbox {

LinkContactProbe::LinkContactProbe(const SimulationWorld& world, SimulationLog& log)
    : world_(world), per_link_(world.numRobotLinks()), taken_(world.numRobotLinks(), 0) {
  static const char* const kComponents[] = {"fx", "fy", "fz", "px", "py", "pz"};
  for (int o = 0; o < world.numObjects(); ++o) {
    if (!world.object(o).collision) continue;
    ObjectColumns columns{o, world.object(o).name, -1};
    for (int k = 0; k < kSlots; ++k)
      for (const char* c : kComponents) {
        const int col = log.addColumn("contact_" + columns.name + "_" + std::to_string(k) + "_" + c);
        if (columns.first_col < 0) columns.first_col = col;
      }
    objects_.push_back(columns);
  }
}

void LinkContactProbe::recordStep(const ProbeInstant&, double* row) {
  for (const ObjectColumns& o : objects_) {
    world_.linkContacts(o.object, per_link_);
    writeSlots(o, row);
  }
}

void LinkContactProbe::writeSlots(const ObjectColumns& o, double* row) {
  std::fill(taken_.begin(), taken_.end(), 0);
  for (int k = 0; k < kSlots; ++k) {
    int best = -1;
    double best_norm = 0.0;
    for (int l = 0; l < static_cast<int>(per_link_.size()); ++l) {
      const double norm = per_link_[l].force.norm();
      if (!taken_[l] && per_link_[l].normal_impulse > 0.0 && norm > best_norm) best = l, best_norm = norm;
    }
    double* slot = row + o.first_col + 6 * k;  // the columns of one object are consecutive
    if (best < 0) {
      std::fill(slot, slot + 6, std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    taken_[best] = 1;
    const SimulationWorld::LinkContact& c = per_link_[best];
    for (int i = 0; i < 3; ++i) slot[i] = c.force[i], slot[3 + i] = c.point[i];
  }
}

void LinkContactProbe::describeReplay(ReplayChannels& channels) const {
  channels.contact_slots = kSlots;
  for (const ObjectColumns& o : objects_) channels.contact_objects.push_back(o.name);
}

}  // namespace hierarch::sandbox
