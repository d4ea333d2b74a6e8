#pragma once
// Builds a Bullet btMultiBody (double precision) straight from a URDF file,
// independently of hierarch::Model: every URDF link becomes a Bullet link
// (fixed joints as Bullet fixed links, nothing merged), each with its frame at
// the link's centre of mass along its principal axes, as Bullet requires.
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hierarch/spatial/transform.hpp"

namespace hierarch::sandbox {

struct BulletMultiBody {
  std::unique_ptr<btMultiBody> multibody;
  bool fixed_base = true;
  std::string base_link;
  /// Bullet link index -> URDF link name.
  std::vector<std::string> link_names;
  /// URDF joint name of each movable joint -> Bullet link index.
  std::map<std::string, int> joint_links;
  /// URDF joint name of each fixed joint -> Bullet link index (its child link).
  std::map<std::string, int> fixed_joint_links;
  /// Per Bullet link (index + 1, 0 = base): the Bullet link frame (centre of
  /// mass, principal axes) in the URDF link frame.
  std::vector<Transform> urdf_M_bullet;
  /// Per Bullet link (index + 1, 0 = base): mass.
  std::vector<double> masses;
};

/// Throws hierarch::ModelError with the file and link on failure.
BulletMultiBody buildBulletMultiBody(const std::string& urdf_path, bool fixed_base);

}  // namespace hierarch::sandbox
