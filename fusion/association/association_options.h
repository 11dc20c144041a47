#pragma once
/// @file Every threshold and weight of 4D association and tracking, in one place.

#include "common/geometry/triangulation.h"
#include "fusion/tracking/one_euro_filter.h"

namespace tcap {

/// Options of the 4D association graph and the tracker (FourDAssociator). The graph
/// follows Zhang et al., "4D Association Graph for Realtime Multi-person Motion Capture
/// Using Multiple Video Cameras", CVPR 2020: parsing edges (PAF scores inside a view),
/// matching edges (ray-ray distance across views) and tracking edges (point-to-ray
/// distance to the previous frame's 3D joints). Distances are in metres.
struct AssociationOptions {
  // --- Tracking edges: candidate rays against the predicted 3D joints of a tracked person.
  /// A candidate whose ray passes farther than this from a person's predicted joint gets no
  /// tracking support (score 1 - d / track_distance).
  double track_distance = 0.20;
  /// Weight of the tracking term against the parsing term when a candidate is scored for
  /// a tracked person.
  double track_weight = 1.0;
  /// Weight tracking edges by the candidates' occupancy priors (Zhang et al., ICCV 2021,
  /// Eq. 6), shared among the people whose joint could be the candidate (see
  /// AssignToTrackedPeople), where the detections carry them (feedback).
  bool use_occupancy = true;

  // --- Parsing edges: PAF scores (after the loader's ^0.2) between candidates of one view.
  /// Weight of the parsing term: the mean PAF to the person's already assigned neighbours.
  double paf_weight = 1.0;
  /// Smallest PAF that counts as an edge when 2D people are parsed from free candidates.
  double min_paf = 0.3;
  /// Smallest combined score for a candidate to join a tracked person in a view.
  double min_assignment_score = 0.25;

  /// Exchange limbs that two tracked people follow crosswise, on the word of the PAFs
  /// (SwapCrossedLimbs): views where exchanging a joint's candidates gains more than
  /// min_swap_paf_gain of PAF (sum over both people's limbs to that joint's parent), at
  /// least min_swap_views of them and no view against.
  bool swap_crossed_limbs = true;
  double min_swap_paf_gain = 0.3;
  int min_swap_views = 2;

  // --- Matching edges: 2D people of different views proposed as one new person.
  /// Ray-ray distance at which a joint pair stops supporting a cross-view match
  /// (score 1 - d / match_distance).
  double match_distance = 0.15;
  /// Smallest mean matching score of a view pair to be considered the same person.
  double min_match_score = 0.4;
  /// Joints two 2D people must share to be compared across views.
  int min_common_joints = 4;
  /// Joints a parsed 2D person needs to propose anybody.
  int min_parsed_joints = 5;

  // --- Births, deaths and re-identification.
  /// Views a new person must be matched in.
  int min_birth_views = 2;
  /// Triangulated joints a new person needs.
  int min_birth_joints = 8;
  /// A new person is not born when this many views deny it (DenyingViews): views it does
  /// not use that see where min_parsed_joints or more of its joints are and detect none of
  /// them within triangulation.outlier_threshold_px. Two views' 2D people of different
  /// persons can meet at a ghost in between, which the other views show empty; one denying
  /// view is a real person hidden there. 0: none is refused.
  int min_denying_views = 2;
  /// A new proposal whose mean joint distance to an existing person is below this is the
  /// same person (its evidence was simply not claimed) and is not born.
  double duplicate_distance = 0.30;
  /// Two tracked people most of whose joints triangulated this frame in common coincide
  /// (within this, metres: FollowOnePerson) follow one person, from split views (each took
  /// some views' candidates) or two parts of it (an upper and a lower body meeting at the
  /// hip): they are merged.
  /// Tighter than duplicate_distance: two people hugging keep their legs 0.2-0.4 m apart.
  double duplicate_track_distance = 0.08;
  /// A proposal sharing fewer than min_common_joints joints with a person, but joined to
  /// them by limbs all shorter than this, is a fragment of that person (metres; the
  /// longest body limb, neck to mid-hip, is about 0.55 m).
  double max_limb_length = 0.7;
  /// Triangulated joints a tracked person needs in a frame to count as seen.
  int min_tracked_joints = 4;
  /// Complete a tracked person's unpredicted joints that its own candidates could not
  /// triangulate from candidates nobody claimed (CompleteUnpredictedJoints): a foot whose
  /// toes the views that missed its ankle saw. Without one of the person's own (PAF-placed)
  /// candidates, min_completion_views views must agree. The candidates must reproject
  /// within completion_threshold_px of the point they triangulate to: tighter than
  /// triangulation.outlier_threshold_px, since neither a PAF nor a prediction vouches for
  /// most of them (two people's feet in a hug lie 20-40 px apart).
  bool complete_unpredicted_joints = true;
  /// A tracked person lets go of a limb (a joint and its bone) that another, more complete
  /// person holds at the same place (within duplicate_track_distance; FindDoublyHeldJoints)
  /// where that joins it to a third track as two parts of one person: a birth in close
  /// contact from mixed 2D parses cut a person in two, each part holding a partner's limb.
  bool release_doubly_held_joints = true;
  int min_completion_views = 3;
  double completion_threshold_px = 15.0;
  /// Drop a tracked person whose evidence is other people's detections (FindGhosts): at
  /// least ghost_fraction of the candidates it was triangulated from lie on rays that pass
  /// within ghost_ray_distance (metres) of another person's same joint. Such a ghost sits
  /// where rays of different people cross; it is forgotten, not kept for re-identification.
  bool drop_ghosts = true;
  double ghost_fraction = 0.8;
  double ghost_ray_distance = 0.1;
  /// Frames a person may go unseen before being dropped from the output (kept for re-id).
  int max_missed_frames = 10;
  /// Frames a lost person is remembered for re-identification.
  int reid_frames = 250;
  /// A new person whose centroid is within reid_distance + reid_speed * (time unseen) of
  /// where a lost person was last seen takes over that person's id (metres, m/s: a
  /// brisk walk, so someone who walked on while hidden is still recognised).
  double reid_distance = 0.6;
  double reid_speed = 1.5;
  /// Cap of that radius: past it, position alone cannot tell a returning person from a
  /// newcomer, and a newcomer gets a new id (metres).
  double reid_max_distance = 1.5;

  /// A tracked joint seen in only one view is placed on that view's ray at the point
  /// nearest its prediction (keeps wrists and elbows through occlusion by another person).
  bool single_view_update = true;
  /// A tracked joint that jumps farther than track_distance from its prediction on the word
  /// of some views is re-solved from the views that agree with the prediction when those
  /// carry more detector evidence (PreferTrackConsistentViews): weak candidates of two
  /// views must not carry a wrist onto the person next to it.
  bool prefer_track_views = true;

  // --- Bone-length consistency of tracked people.
  /// Check each triangulated joint against the person's learnt bone length (joint to
  /// kinematic parent); a joint that stretches its bone too far is re-triangulated without
  /// one of its views, or dropped for the frame.
  bool enforce_bone_lengths = true;
  /// Allowed deviation: max(bone_tolerance_min, bone_tolerance_fraction * learnt length).
  double bone_tolerance_fraction = 0.3;
  double bone_tolerance_min = 0.08;
  /// Measurements before a bone length is trusted, and how many recent ones are kept.
  int bone_min_samples = 5;
  int bone_window = 50;
  /// Multi-view measurements in a row, agreeing with each other within the tolerance, that
  /// replace a learnt length they all contradict: that length was learnt from a wrong
  /// association (the person's first frames parsed with someone else's joints), and it
  /// would otherwise reject every right measurement for good. 10 frames = 0.4 s at 25 Hz.
  int bone_relearn_frames = 10;

  // --- Joints a tracked person keeps when a frame has no evidence for them.
  /// Frames a joint's last estimate is carried forward (output with halved confidence).
  int joint_hold_frames = 5;

  // --- Temporal smoothing of the output skeletons.
  /// Frame rate of the sequence (Hz): sets the filter's time step and the prediction.
  double frame_rate_hz = 25.0;
  /// Smooth every joint over time with a 1-euro filter (false: raw triangulations).
  bool smoothing = true;
  OneEuroOptions smoothing_filter;

  /// Triangulation of every person joint.
  TriangulationOptions triangulation;

  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

}  // namespace tcap
