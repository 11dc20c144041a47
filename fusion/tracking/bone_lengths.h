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
///
/// The first measurements can be the error instead: a person's first frames parsed with
/// someone else's joints teach a wrong length, which then rejects every right measurement.
/// So measurements that contradict the learnt length are kept too, and `relearn_after` of
/// them in a row (no accepted one between) that agree with each other replace it.
class BoneLengths {
 public:
  /// `min_samples` measurements are needed before Expected() answers; `window` recent
  /// ones are kept; `relearn_after` (>= 1) contradictions in a row relearn a bone.
  BoneLengths(int joint_count, int min_samples, int window, int relearn_after);
  /// The learnt length of the bone ending at `joint`, once known.
  std::optional<double> Expected(int joint) const;
  /// Adds an accepted measurement of the bone ending at `joint` (metres).
  void Record(int joint, double length);
  /// Adds a multi-view measurement that deviates from Expected(joint) by more than the
  /// caller's `tolerance` (metres). Once `relearn_after` of them in a row lie within
  /// `tolerance` of their median, they become the learnt samples; returns true then.
  bool Contradict(int joint, double length, double tolerance);

 private:
  int min_samples_;
  int window_;
  int relearn_after_;
  std::vector<std::deque<double>> samples_;
  std::vector<std::deque<double>> contradictions_;  ///< since the last accepted sample
};

}  // namespace tcap
