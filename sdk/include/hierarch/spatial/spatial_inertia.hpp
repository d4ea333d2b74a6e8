#pragma once
// Spatial inertia of a rigid body, stored as (mass, centre of mass c in the
// body frame, rotational inertia about the centre of mass in body axes). This
// parametrisation is closed under rigid transforms and sums, so composite
// inertias stay exact and cheap.
#include "hierarch/spatial/transform.hpp"

namespace hierarch {

struct SpatialInertia {
  double mass = 0.0;
  Vector3 com = Vector3::Zero();
  Matrix3 inertia_com = Matrix3::Zero();

  SpatialInertia() = default;
  SpatialInertia(double m, const Vector3& c, const Matrix3& i) : mass(m), com(c), inertia_com(i) {}

  static SpatialInertia Zero() { return SpatialInertia(); }

  /// Momentum I * m of a body moving with motion vector m (same frame).
  /// Always inlined: the RNEA and the ABA call it twice per body.
  [[gnu::always_inline]] inline Vector6 operator*(const Vector6& m) const {
    Vector6 h;
    const auto v = m.head<3>();
    const auto w = m.tail<3>();
    h.head<3>() = mass * (v - com.cross(w));
    h.tail<3>() = inertia_com * w + com.cross(h.head<3>());
    return h;
  }

  /// Rotational inertia about the frame origin.
  Matrix3 inertiaAtOrigin() const {
    return inertia_com + mass * (com.squaredNorm() * Matrix3::Identity() - com * com.transpose());
  }

  /// The 6x6 matrix of operator*.
  Matrix6 matrix() const {
    Matrix6 m;
    const Matrix3 c = skew(com);
    m.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
    m.topRightCorner<3, 3>() = -mass * c;
    m.bottomLeftCorner<3, 3>() = mass * c;
    m.bottomRightCorner<3, 3>() = inertia_com - mass * c * c;
    return m;
  }

  /// This inertia, given in frame b, expressed in frame a (aMb).
  SpatialInertia expressedIn(const Transform& a_m_b) const {
    return SpatialInertia(mass, a_m_b.actPoint(com),
                          a_m_b.rotation * inertia_com * a_m_b.rotation.transpose());
  }

  /// Sum of two inertias given in the same frame.
  SpatialInertia& operator+=(const SpatialInertia& o) {
    const double m = mass + o.mass;
    if (m <= 0.0) {
      inertia_com += o.inertia_com;
      return *this;
    }
    const Vector3 c = (mass * com + o.mass * o.com) / m;
    const Vector3 d1 = com - c;
    const Vector3 d2 = o.com - c;
    const Matrix3 eye = Matrix3::Identity();
    inertia_com += o.inertia_com + mass * (d1.squaredNorm() * eye - d1 * d1.transpose()) +
                   o.mass * (d2.squaredNorm() * eye - d2 * d2.transpose());
    mass = m;
    com = c;
    return *this;
  }

  /// Kinetic energy 1/2 m^T I m of a motion m.
  double kineticEnergy(const Vector6& m) const { return 0.5 * m.dot((*this) * m); }
};

}  // namespace hierarch
