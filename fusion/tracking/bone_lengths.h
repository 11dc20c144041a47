#pragma once
/// @file A tracked person's bone lengths, learnt online.

#include <deque>
#include <optional>
#include <vector>

namespace tcap {

/// The length of every bone (joint to kinematic parent) of one person: the median of the
/// most recent accepted measurements. People do not change size, so a triangulated joint
/// that stretches a bone far from its learnt length is an association error (a wrist given
/// to the wrong person, an elbow from a left/right confusion).
class BoneLengths {
 public:
  /// `min_samples` measurements are needed before Expected() answers; `window` recent
  /// ones are kept.
  BoneLengths(int joint_count, int min_samples, int window);
  /// The learnt length of the bone ending at `joint`, once known.
  std::optional<double> Expected(int joint) const;
  /// Adds a measurement of the bone ending at `joint` (metres).
  void Record(int joint, double length);

 private:
  int min_samples_;
  int window_;
  std::vector<std::deque<double>> samples_;
};

}  // namespace tcap
