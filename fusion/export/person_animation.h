#pragma once
/// @file One person's animation (animated_skeleton.h) from a run's outputs, posed with the
/// body model's own forward kinematics (BodyModel::Pose), so that the exported rotations
/// are the fit's.
///
/// Per run frame of the person's track (first to last appearance):
///  - a fitted SMPL-X body (RUN/smpl/): its pose parameters;
///  - no fit but a BODY_25 skeleton (RUN/keypoints3d/; e.g. a run with --no-fit, or the
///    last frame of a cluster run, whose fit lags a frame): a body fitted here to the
///    skeleton by the run's own fitter (PersonFitter, both stages without hand and face
///    observations), warm-started from the previous frame's pose;
///  - neither (the person was absent): the nearest earlier pose held (frames before the
///    first posable one take that first pose).
/// One skeleton per file: the bone lengths are those of the person's mean shape (betas
/// averaged over the posed frames). Each frame's rotations are its own, and the root is
/// placed at the frame's own pelvis, so joints away from the pelvis differ from the fit
/// by how much the fit's shape changed over the run (millimetres for a settled fit).

#include "common/body_model/body_model.h"
#include "fusion/export/animated_skeleton.h"
#include "fusion/export/run_outputs.h"
#include "fusion/fitting/fitting_options.h"

namespace tcap::exporter {

/// How poses are made where the run has no fit.
struct PersonAnimationOptions {
  /// The fit of frames with a skeleton and no fitted body (defaults: the run's own,
  /// fitting_options.h). Its `threads` is unused: one person is fitted frame after frame.
  FittingOptions fitting;

  /// @throws std::invalid_argument naming the field (FittingOptions::Validate).
  void Validate() const;
};

/// The animation of `track` at `fps`, with the exported joints of humanoid_joints.h.
/// End sites: the model's fingertip and big-toe keypoints at rest for the last finger
/// joints and the toes; the head's continues its neck-to-head bone.
/// @throws std::invalid_argument for fps <= 0, invalid options, or a track with no fit
/// and no BODY_25 skeleton in any frame (nothing to pose; the message names the person).
AnimatedSkeleton AnimatePerson(const BodyModel& model, const PersonTrack& track, double fps,
                               const PersonAnimationOptions& options = {});

}  // namespace tcap::exporter
