#pragma once
// Spatial inertia parametrised by its moments about the frame origin: mass m,
// first moment h = m c, rotational inertia I_O about the origin. Unlike the
// (m, c, I_c) form of SpatialInertia, this one is linear in the bodies: the
// inertia of a set of bodies expressed in one frame is the plain sum of theirs,
// which makes composite inertias in the world frame (CRBA, A_G) cheap.
#include "hierarch/spatial/spatial_inertia.hpp"

namespace hierarch {

struct OriginInertia {
  double mass = 0.0;
  Vector3 first_moment = Vector3::Zero();   ///< m c.
  Matrix3 rotational = Matrix3::Zero();     ///< Rotational inertia about the origin.

  /// The inertia `body`, given in frame b, expressed in frame a (aMb).
  static OriginInertia of(const SpatialInertia& body, const Transform& a_m_b) {
    OriginInertia out;
    const Vector3 c = a_m_b.actPoint(body.com);
    out.mass = body.mass;
    out.first_moment = body.mass * c;
    out.rotational.noalias() = a_m_b.rotation * body.inertia_com * a_m_b.rotation.transpose();
    out.rotational += body.mass * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
    return out;
  }

  OriginInertia& operator+=(const OriginInertia& o) {
    mass += o.mass;
    first_moment += o.first_moment;
    rotational += o.rotational;
    return *this;
  }

  /// Momentum [m v + w x h; I_O w + h x v] of a motion [v; w] (same frame).
  Vector6 operator*(const Vector6& m) const {
    Vector6 out;
    const auto v = m.head<3>();
    const auto w = m.tail<3>();
    out.head<3>() = mass * v + w.cross(first_moment);
    out.tail<3>() = rotational * w + first_moment.cross(v);
    return out;
  }

  /// Centre of mass (the origin for a massless inertia).
  Vector3 com() const { return mass > 0.0 ? Vector3(first_moment / mass) : Vector3::Zero(); }
};

}  // namespace hierarch
