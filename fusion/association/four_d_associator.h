#pragma once
/// @file Frame-by-frame 4D association: 2D candidates of all views plus the tracked 3D
/// people of the previous frame in, tracked 3D skeletons with stable ids out.

#include <map>
#include <memory>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "fusion/association/association_options.h"
#include "fusion/association/candidate_graph.h"
#include "fusion/association/person_proposals.h"
#include "fusion/association/track_assignment.h"
#include "fusion/tracking/person_track.h"

namespace tcap {

/// Per-frame statistics of FourDAssociator::Process, for logs and benchmarks.
struct AssociationStats {
  int tracked = 0;    ///< people carried in from the previous frame
  int born = 0;       ///< new ids this frame
  int reidentified = 0;
  int limbs_swapped = 0;  ///< limbs two people followed crosswise, exchanged (SwapCrossedLimbs)
  int reid_refused = 0;  ///< newborns refused someone's identity: their bones contradict that person's
  int lost = 0;       ///< people dropped from the output this frame
  int ghosts = 0;     ///< tracked "people" made of others' detections, forgotten (FindGhosts)
  double association_ms = 0;    ///< graph building, assignment, parsing, matching
  double triangulation_ms = 0;  ///< every person-joint triangulation
  double tracking_ms = 0;       ///< births, deaths, re-identification, smoothing
};

/// Multi-person 4D association and tracking (Zhang et al., CVPR 2020) over a fixed camera
/// rig and skeleton layout. Each Process() call:
///  1. builds the frame's candidate graph (rays of all 2D candidates);
///  2. gives every view's candidates to the tracked people through tracking and parsing
///     edges (AssignToTrackedPeople), exchanges limbs two people follow crosswise where the
///     PAFs say so (SwapCrossedLimbs), triangulates each person robustly, completes joints
///     a person does not predict from candidates nobody claimed (CompleteUnpredictedJoints),
///     forgets "people" made of others' detections (FindGhosts), lets parts of one person
///     drop the partner's limbs they hold too (FindDoublyHeldJoints) and merges tracks
///     that follow one person (FollowOnePerson);
///  3. parses the unclaimed candidates into 2D people, matches them across views through
///     matching edges (MatchAcrossViews) and triangulates new people;
///  4. births new ids, re-identifies people who come back near where they were lost (with
///     the body learnt for them), drops people whose evidence ran out, and smooths the
///     joints over time.
/// Not thread-safe; one instance per sequence.
class FourDAssociator {
 public:
  /// @throws std::invalid_argument on invalid options, an empty rig or a layout without limbs.
  FourDAssociator(std::vector<Camera> cameras, const SkeletonLayout& layout, AssociationOptions options = {});

  /// Processes the next frame (one ViewDetections per camera, in rig order) and returns
  /// the people seen in it. Joint confidence 0 = not estimated. `associated` (optional)
  /// receives, in the same order, the 2D candidates each person was triangulated from.
  /// @throws std::invalid_argument when the detections do not match the rig or layout.
  std::vector<Skeleton3D> Process(const FrameDetections& frame, AssociationStats* stats = nullptr,
                                  std::vector<AssociatedDetections>* associated = nullptr);

  const std::vector<Camera>& cameras() const { return cameras_; }
  const SkeletonLayout& layout() const { return layout_; }
  const AssociationOptions& options() const { return options_; }

  /// Feeds the fitted bodies back into the tracks (Zhang et al., ICCV 2021, Section 6):
  /// `joints` (3 x layout joints, world metres) replace the latest estimates of person `id`
  /// for the joints flagged in `refine` (e.g. the wrists where hands were fitted, the head
  /// where the face was), which were seen in the latest Process call. Returns how many
  /// joints were replaced (0 for an unknown id).
  int RefineJoints(int id, const Eigen::Matrix3Xd& joints, const std::vector<bool>& refine);

 private:
  /// Triangulates and updates the tracked people; marks their inlier candidates as used.
  /// Ghosts (FindGhosts) are forgotten.
  void UpdateTrackedPeople(const CandidateGraph& graph, const std::vector<ViewAssignment>& assignment,
                           const std::vector<PersonPrediction>& predictions, FreeMask* free,
                           AssociationStats* stats);
  /// This frame's joints of a tracked person from its candidates `choice[view][joint]`:
  /// triangulated, completed from `unclaimed` candidates (which it updates, as `choice`),
  /// bridged by single views, checked against its motion and bone lengths.
  TriangulatedSkeleton ObserveTrackedPerson(const CandidateGraph& graph, std::vector<std::vector<int>>* choice,
                                            const PersonPrediction& prediction, PersonTrack* track, FreeMask* unclaimed);
  /// Lets the tracked people who hold a limb another person holds too (FindDoublyHeldJoints,
  /// with AssociationOptions::release_doubly_held_joints) drop those joints (and their
  /// inlier candidates) from this frame's `observations`. `seen` and `ghost`: per person, as
  /// UpdateTrackedPeople judged them. Returns [person][joint]: released, to be forgotten.
  std::vector<std::vector<bool>> ReleaseDoublyHeldJoints(const std::vector<bool>& seen, const std::vector<bool>& ghost,
                                                         std::vector<TriangulatedSkeleton>* observations) const;
  /// Merges tracks that follow the same person, or two parts of one (FollowOnePerson within
  /// AssociationOptions::duplicate_track_distance), given this frame's observations (indexed
  /// like tracks_; `updated`: the track took its observation): the one that saw more joints
  /// stays, the older on a tie, and takes the other's joints.
  void MergeDuplicateTracks(const std::vector<TriangulatedSkeleton>& observed, const std::vector<bool>& updated);
  /// Places joints seen in a single view on that view's ray, nearest where they are expected
  /// (ExpectedJoints: the prediction carried along by the parent's displacement this frame,
  /// so that a walking person's elbow seen by one view keeps up instead of keeping the
  /// depth of its last triangulation).
  void AddSingleViewJoints(const CandidateGraph& graph, const std::vector<std::vector<int>>& choice,
                           const PersonPrediction& prediction, const PersonTrack& track,
                           TriangulatedSkeleton* observed) const;
  /// Cuts a proposal's skeleton at bones longer than max_limb_length (no body has them: two
  /// people's parts joined by a PAF across them) and keeps its largest part; the cut
  /// joints' candidates are not claimed for the newborn. A joint whose
  /// parent is missing is measured to its nearest valid ancestor, against max_limb_length
  /// per bone between them.
  void KeepLargestPlausiblePart(TriangulatedSkeleton* skeleton) const;
  /// Valid joints of `skeleton` that some tracked person already has within track_distance
  /// (the same joint). A proposal mostly made of them is parts of people already followed,
  /// stitched together by PAFs that run across people (one person's hidden limb continued
  /// onto another's joint), not somebody new, even when it is neither person's duplicate nor
  /// fragment (BirthNewPeople).
  int JointsFollowedAlready(const TriangulatedSkeleton& skeleton) const;
  /// True when `proposal` (triangulated: `skeleton`) is denied by min_denying_views views
  /// (DenyingViews): nobody is there.
  bool IsDeniedByOtherViews(const CandidateGraph& graph, const PersonProposal& proposal,
                            const TriangulatedSkeleton& skeleton) const;
  /// True when the proposal `skeleton` is somebody already followed: a tracked person's
  /// duplicate, a fragment of one (merged into them here), or mostly their joints
  /// (JointsFollowedAlready).
  bool IsSomebodyFollowed(const TriangulatedSkeleton& skeleton);
  /// Proposes, checks and births (or re-identifies) people from the free candidates, the
  /// most complete proposals first.
  void BirthNewPeople(const CandidateGraph& graph, const FreeMask& free, AssociationStats* stats);
  /// Gives a newborn the id of the unseen person it most likely is (a track missed for a
  /// few frames, or a person lost recently, within re-identification reach) and whose
  /// learnt body `birth`, its first triangulation, does not contradict (ContradictsBody),
  /// else a new id.
  void AssignIdentity(PersonTrack* born, const TriangulatedSkeleton& birth, AssociationStats* stats);
  /// Retires people whose evidence ran out and forgets those lost too long ago.
  void RetireLostPeople(AssociationStats* stats);

  std::vector<Camera> cameras_;
  SkeletonLayout layout_;
  AssociationOptions options_;
  LimbGraph limbs_;
  std::vector<int> kinematic_order_;  ///< joints, every parent before its children
  std::vector<PersonTrack> tracks_;  ///< people currently followed (seen or briefly missed)
  struct LostPerson {
    PersonTrack track;
    int frames_lost;
  };
  std::vector<LostPerson> lost_;  ///< people dropped from the output, kept for re-identification
  /// This frame's candidate choice of each person whose joints it updated: id -> [view][joint]
  /// candidate index, -1 where unused.
  std::map<int, std::vector<std::vector<int>>> used_candidates_;
  /// Records which candidates `skeleton` (of person `id`) used.
  void RecordUsedCandidates(int id, const std::vector<std::vector<int>>& choice, const TriangulatedSkeleton& skeleton);
  int next_id_ = 0;
};

}  // namespace tcap
