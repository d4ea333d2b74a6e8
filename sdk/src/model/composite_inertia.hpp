#pragma once
// Internal: composite (subtree) inertias in the world frame, the common first
// pass of the CRBA and of the centroidal map. Each body's inertia is expressed
// at the world origin (OriginInertia) and added into its parent's: a plain
// sum, no parallel-axis shift per edge.
#include "body_placements.hpp"

namespace hierarch::detail {

/// Body poses (liMi, oMi), world motion subspaces (data.J) and composite
/// inertias (data.composite_world) of q. Separate loops: fusing them into one
/// pass from the root measured slower (hierarch-bench CRBA, CentroidalMap).
inline void updateWorldCompositeInertias(const Model& model, Data& data, ConstVectorRef q) {
  updateBodiesAndMotionSubspaces(model, data, q);
  for (int i = 0; i < model.numBodies(); ++i)
    data.composite_world[i] = OriginInertia::of(model.bodies[i].inertia, data.oMi[i]);
  for (int i = model.numBodies() - 1; i > 0; --i)
    data.composite_world[model.bodies[i].parent] += data.composite_world[i];
}

}  // namespace hierarch::detail
