#pragma once
// The rms of an error over the samples taken from `settle` s after a first
// contact: contact_force_rms_error, wrench_estimation_rms_error (one contact or
// each of a list), arm_force_rms_error. Allocation-free.
#include <cmath>
#include <limits>

namespace hierarch::sandbox {

class SettledRms {
 public:
  explicit SettledRms(double settle = 0.0) : settle_(settle) {}

  /// Starts the settle clock at the first sample in contact.
  void observe(double t, bool in_contact) {
    if (in_contact && std::isinf(first_contact_)) first_contact_ = t;
  }
  /// From `settle` s after the first contact (1e-9 s of slack for the rounding of the periods).
  bool settled(double t) const { return t >= first_contact_ + settle_ - 1e-9; }
  void add(double squared_error) { sum_ += squared_error, ++count_; }
  /// Adds another's samples (a pooled rms over several contacts).
  void pool(const SettledRms& other) { sum_ += other.sum_, count_ += other.count_; }
  /// NaN without samples.
  double rms() const { return count_ > 0 ? std::sqrt(sum_ / count_) : std::numeric_limits<double>::quiet_NaN(); }

 private:
  double settle_;
  double first_contact_ = std::numeric_limits<double>::infinity();
  double sum_ = 0.0;
  int count_ = 0;
};

}  // namespace hierarch::sandbox
