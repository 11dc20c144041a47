#include "fusion/association/four_d_associator.h"

#include "fusion/association/bone_check.h"
#include "fusion/association/ghost_check.h"
#include "fusion/association/joint_completion.h"
#include "fusion/association/limb_swap.h"
#include "fusion/association/motion_check.h"
#include "fusion/association/shared_limbs.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "common/metrics/stopwatch.h"

namespace tcap {
namespace {

/// How far inside re-identification reach `born` is of an unseen person's track (> 0: it
/// may be them). The reach is reid_distance plus reid_speed times the time unseen (frames
/// lost plus frames missed), capped at reid_max_distance.
double ReidMargin(const PersonTrack& unseen, int frames_lost, const PersonTrack& born,
                  const AssociationOptions& options) {
  const double unseen_s = (frames_lost + unseen.missed_frames()) / options.frame_rate_hz;
  const double reach = std::min(options.reid_max_distance, options.reid_distance + options.reid_speed * unseen_s);
  return reach - (unseen.Centroid() - born.Centroid()).norm();
}

}  // namespace

FourDAssociator::FourDAssociator(std::vector<Camera> cameras, const SkeletonLayout& layout,
                                 AssociationOptions options)
    : cameras_(std::move(cameras)), layout_(layout), options_(options), limbs_(layout) {
  options_.Validate();
  layout_.Validate();
  if (cameras_.size() < 2) throw std::invalid_argument("FourDAssociator: the rig needs at least 2 cameras");
  if (layout_.limbs.empty()) throw std::invalid_argument("FourDAssociator: layout " + layout_.name + " has no limbs");
  // Parents before children, so a bone is checked against an already checked parent.
  kinematic_order_ = KinematicOrder(layout_);
}

std::vector<Skeleton3D> FourDAssociator::Process(const FrameDetections& frame, AssociationStats* stats,
                                                 std::vector<AssociatedDetections>* associated) {
  used_candidates_.clear();
  AssociationStats local;
  AssociationStats& st = stats ? *stats : local;
  st = AssociationStats{};
  auto start = std::chrono::steady_clock::now();

  const CandidateGraph graph(cameras_, layout_, frame);
  std::vector<PersonPrediction> predictions;
  for (const PersonTrack& track : tracks_) predictions.push_back(track.Predict(options_));
  st.tracked = static_cast<int>(tracks_.size());
  std::vector<ViewAssignment> assignment = AssignToTrackedPeople(graph, limbs_, predictions, options_);
  if (options_.swap_crossed_limbs)
    st.limbs_swapped = SwapCrossedLimbs(graph, limbs_, layout_.parents, kinematic_order_, options_, &assignment);
  st.association_ms += MillisecondsSince(start);

  FreeMask free(graph.view_count());
  for (int v = 0; v < graph.view_count(); ++v) {
    free[v].resize(layout_.joint_count());
    for (int j = 0; j < layout_.joint_count(); ++j) free[v][j].assign(graph.Candidates(v, j).size(), true);
  }
  start = std::chrono::steady_clock::now();
  UpdateTrackedPeople(graph, assignment, predictions, &free, &st);
  st.triangulation_ms += MillisecondsSince(start);

  BirthNewPeople(graph, free, &st);
  start = std::chrono::steady_clock::now();
  RetireLostPeople(&st);

  std::vector<Skeleton3D> output;
  for (const PersonTrack& track : tracks_)
    if (track.missed_frames() == 0) output.push_back(track.Output());
  st.tracking_ms += MillisecondsSince(start);
  if (associated) {
    associated->clear();
    for (const Skeleton3D& person : output) {
      AssociatedDetections a;
      a.id = person.id;
      a.views.assign(frame.size(), Eigen::Matrix3Xd::Zero(3, layout_.joint_count()));
      const auto it = used_candidates_.find(person.id);
      if (it != used_candidates_.end()) {
        for (size_t v = 0; v < frame.size(); ++v) {
          for (int j = 0; j < layout_.joint_count(); ++j) {
            const int c = it->second[v][j];
            if (c >= 0) a.views[v].col(j) << frame[v].candidates[j][c].pixel, frame[v].candidates[j][c].score;
          }
        }
      }
      associated->push_back(std::move(a));
    }
  }
  return output;
}

void FourDAssociator::RecordUsedCandidates(int id, const std::vector<std::vector<int>>& choice,
                                           const TriangulatedSkeleton& skeleton) {
  std::vector<std::vector<int>>& used = used_candidates_[id];
  used.assign(choice.size(), std::vector<int>(layout_.joint_count(), -1));
  for (size_t v = 0; v < choice.size(); ++v) {
    for (int j = 0; j < layout_.joint_count(); ++j) {
      if (skeleton.inlier[v][j] && choice[v][j] >= 0) used[v][j] = choice[v][j];
    }
  }
}

void FourDAssociator::UpdateTrackedPeople(const CandidateGraph& graph, const std::vector<ViewAssignment>& assignment,
                                          const std::vector<PersonPrediction>& predictions, FreeMask* free,
                                          AssociationStats* stats) {
  std::vector<std::vector<std::vector<int>>> choices(predictions.size(),
                                                     std::vector<std::vector<int>>(graph.view_count()));
  std::vector<TriangulatedSkeleton> observations(predictions.size());
  std::vector<bool> seen(predictions.size(), false);
  for (size_t a = 0; a < predictions.size(); ++a)
    for (int v = 0; v < graph.view_count(); ++v) choices[a][v] = assignment[v][a];
  FreeMask unclaimed = UnclaimedCandidates(graph, layout_.joint_count(), choices);
  for (size_t a = 0; a < predictions.size(); ++a) {
    observations[a] = ObserveTrackedPerson(graph, &choices[a], predictions[a], &tracks_[a], &unclaimed);
    seen[a] = observations[a].valid_count >= options_.min_tracked_joints;
  }
  const std::vector<bool> ghost = options_.drop_ghosts ? FindGhosts(graph, assignment, observations, seen, options_)
                                                       : std::vector<bool>(predictions.size(), false);
  // Every seen person's candidates are claimed, a ghost's too (their owners were
  // triangulated without them; free, they would give birth to the same ghost again), and
  // those of limbs released below (they are the other person's).
  for (size_t a = 0; a < predictions.size(); ++a)
    for (int v = 0; v < graph.view_count() && seen[a]; ++v)
      for (int j = 0; j < layout_.joint_count(); ++j)
        if (observations[a].inlier[v][j]) (*free)[v][j][choices[a][v][j]] = false;
  const std::vector<std::vector<bool>> released = ReleaseDoublyHeldJoints(seen, ghost, &observations);
  std::vector<bool> updated(predictions.size(), false);
  std::vector<int> ghost_ids;
  for (size_t a = 0; a < predictions.size(); ++a) {
    PersonTrack& track = tracks_[a];
    if (!seen[a]) {
      track.MarkMissed();
      continue;
    }
    const TriangulatedSkeleton& observed = observations[a];
    // A ghost is forgotten, not lost: nobody is to be re-identified as it.
    if (ghost[a]) {
      ghost_ids.push_back(track.id());
    } else {
      track.Update(observed, options_);
      for (int j = 0; j < layout_.joint_count(); ++j)
        if (released[a][j]) track.Forget(j);
      track.RecordBones(observed);
      RecordUsedCandidates(track.id(), choices[a], observed);
      updated[a] = true;
    }
  }
  MergeDuplicateTracks(observations, updated);
  std::erase_if(tracks_, [&](const PersonTrack& t) {
    return std::find(ghost_ids.begin(), ghost_ids.end(), t.id()) != ghost_ids.end();
  });
  stats->ghosts += static_cast<int>(ghost_ids.size());
}

std::vector<std::vector<bool>> FourDAssociator::ReleaseDoublyHeldJoints(
    const std::vector<bool>& seen, const std::vector<bool>& ghost, std::vector<TriangulatedSkeleton>* observations) const {
  std::vector<bool> considered(seen.size());
  for (size_t a = 0; a < seen.size(); ++a) considered[a] = seen[a] && !ghost[a];
  std::vector<std::vector<bool>> released =
      options_.release_doubly_held_joints
          ? FindDoublyHeldJoints(*observations, considered, layout_.parents, options_.duplicate_track_distance)
          : std::vector<std::vector<bool>>(seen.size(), std::vector<bool>(layout_.joint_count(), false));
  for (size_t a = 0; a < released.size(); ++a) {
    TriangulatedSkeleton& observed = (*observations)[a];
    for (int j = 0; j < layout_.joint_count(); ++j) {
      if (!released[a][j]) continue;
      DropJoint(j, &observed);
      for (auto& row : observed.inlier) row[j] = false;  // not this person's candidates
    }
  }
  return released;
}

TriangulatedSkeleton FourDAssociator::ObserveTrackedPerson(const CandidateGraph& graph,
                                                           std::vector<std::vector<int>>* choice,
                                                           const PersonPrediction& prediction, PersonTrack* track,
                                                           FreeMask* unclaimed) {
  TriangulatedSkeleton observed = TriangulateSkeleton(cameras_, graph, *choice, options_.triangulation);
  if (options_.complete_unpredicted_joints) {
    std::vector<bool> established(layout_.joint_count());
    for (int j = 0; j < layout_.joint_count(); ++j) established[j] = track->bones().Expected(j).has_value();
    CompleteUnpredictedJoints(cameras_, graph, layout_.parents, prediction, established, options_, unclaimed, choice,
                              &observed);
  }
  if (options_.single_view_update) AddSingleViewJoints(graph, *choice, prediction, *track, &observed);
  if (options_.prefer_track_views)
    PreferTrackConsistentViews(cameras_, graph, *choice, kinematic_order_, layout_.parents, prediction, *track,
                               options_, &observed);
  if (options_.enforce_bone_lengths)
    EnforceBoneLengths(cameras_, graph, *choice, kinematic_order_, layout_.parents, track, options_, &observed);
  return observed;
}

int FourDAssociator::RefineJoints(int id, const Eigen::Matrix3Xd& joints, const std::vector<bool>& refine) {
  if (joints.cols() != layout_.joint_count() || static_cast<int>(refine.size()) != layout_.joint_count()) {
    throw std::invalid_argument("FourDAssociator::RefineJoints: " + std::to_string(joints.cols()) + " joints and " +
                                std::to_string(refine.size()) + " flags for layout " + layout_.name + " of " +
                                std::to_string(layout_.joint_count()));
  }
  for (PersonTrack& track : tracks_) {
    if (track.id() != id) continue;
    int refined = 0;
    for (int j = 0; j < layout_.joint_count(); ++j) refined += refine[j] && track.Refine(j, joints.col(j));
    return refined;
  }
  return 0;
}

void FourDAssociator::MergeDuplicateTracks(const std::vector<TriangulatedSkeleton>& observed,
                                           const std::vector<bool>& updated) {
  std::vector<bool> merged(tracks_.size(), false);
  for (size_t a = 0; a < tracks_.size(); ++a) {
    for (size_t b = a + 1; b < tracks_.size(); ++b) {
      if (!updated[a] || !updated[b] || merged[a] || merged[b]) continue;
      if (!FollowOnePerson(observed[a], observed[b], options_.duplicate_track_distance)) continue;
      // The track that saw more of the person stays (the older on a tie): it takes the
      // joints only the duplicate saw, and the duplicate's candidates.
      const bool a_stays = observed[a].valid_count != observed[b].valid_count
                               ? observed[a].valid_count > observed[b].valid_count
                               : tracks_[a].id() < tracks_[b].id();
      const size_t keep = a_stays ? a : b, drop = a_stays ? b : a;
      tracks_[keep].MergeFragment(observed[drop]);
      std::vector<std::vector<int>>& kept = used_candidates_[tracks_[keep].id()];
      const std::vector<std::vector<int>>& dropped = used_candidates_[tracks_[drop].id()];
      for (size_t v = 0; v < kept.size() && v < dropped.size(); ++v)
        for (size_t j = 0; j < kept[v].size(); ++j)
          if (kept[v][j] < 0) kept[v][j] = dropped[v][j];
      used_candidates_.erase(tracks_[drop].id());
      merged[drop] = true;
    }
  }
  for (size_t k = tracks_.size(); k-- > 0;)
    if (merged[k]) tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(k));
}

void FourDAssociator::AddSingleViewJoints(const CandidateGraph& graph, const std::vector<std::vector<int>>& choice,
                                          const PersonPrediction& prediction, const PersonTrack& track,
                                          TriangulatedSkeleton* observed) const {
  ExpectedJoints expected(prediction, layout_.parents);
  for (int j : kinematic_order_) {
    // A ray near a stale prediction must not keep a joint alive forever: single views only
    // bridge short gaps between multi-view triangulations.
    const bool bridged =
        !observed->valid[j] && prediction.known[j] && track.MultiViewAge(j) < options_.joint_hold_frames;
    if (bridged) {
      int view = -1, count = 0;
      for (int v = 0; v < graph.view_count(); ++v)
        if (choice[v][j] >= 0) view = v, ++count;
      // One ray and an expected point: the joint is where the ray passes closest to it
      // (depth from the track carried along by the parent, direction from the detection).
      if (count == 1) {
        const CandidateNode& node = graph.Candidates(view, j)[choice[view][j]];
        if (PointRayDistance(expected.At(j), node.ray) <= options_.track_distance)
          PlaceOnRay(node, view, j, expected.At(j), observed);
      }
    }
    expected.Settle(j, *observed);
  }
}

void FourDAssociator::AssignIdentity(PersonTrack* born, const TriangulatedSkeleton& birth, AssociationStats* stats) {
  // Re-identification: the nearest person missed or lost recently enough, close to where
  // they were last seen, and with the newborn's body. A track missed for a frame or two is
  // still the person: a newborn next to it (it moved fast, or its views changed) continues
  // it instead of a new id. A newborn whose bones contradict the candidate's learnt ones is
  // somebody else; taking that identity would also give them bones that reject their joints.
  bool refused = false;
  const auto may_be = [&](const PersonTrack& track) {
    const bool contradicts = ContradictsBody(track, birth, layout_.parents, options_);
    refused |= contradicts;
    return !contradicts;
  };
  int missed = -1, lost = -1;
  double missed_margin = 0, lost_margin = 0;
  for (size_t i = 0; i < tracks_.size(); ++i) {
    const double margin = tracks_[i].missed_frames() > 0 ? ReidMargin(tracks_[i], 0, *born, options_) : 0;
    if (margin > missed_margin && may_be(tracks_[i])) missed = static_cast<int>(i), missed_margin = margin;
  }
  for (size_t i = 0; i < lost_.size(); ++i) {
    const double margin = ReidMargin(lost_[i].track, lost_[i].frames_lost, *born, options_);
    if (margin > lost_margin && may_be(lost_[i].track)) lost = static_cast<int>(i), lost_margin = margin;
  }
  stats->reid_refused += refused;
  if (missed >= 0 && missed_margin >= lost_margin) {
    born->TakeIdentity(tracks_[missed]);
    tracks_.erase(tracks_.begin() + missed);
    ++stats->reidentified;
  } else if (lost >= 0) {
    born->TakeIdentity(lost_[lost].track);
    lost_.erase(lost_.begin() + lost);
    ++stats->reidentified;
  } else {
    ++next_id_;
    ++stats->born;
  }
}

void FourDAssociator::KeepLargestPlausiblePart(TriangulatedSkeleton* skeleton) const {
  // Joins each joint to its nearest valid ancestor's part, unless it lies farther from it
  // than max_limb_length per bone between them; joints without a valid ancestor share the
  // root's part (a missing joint is no evidence of two people). Parents come first.
  const int n = layout_.joint_count();
  const int root_part = n;
  std::vector<int> part(n, -1);
  std::vector<int> size(n + 1, 0);
  for (int j : kinematic_order_) {
    if (!skeleton->valid[j]) continue;
    int ancestor = layout_.parents[j], bones = 1;
    while (ancestor >= 0 && !skeleton->valid[ancestor]) ancestor = layout_.parents[ancestor], ++bones;
    if (ancestor < 0) {
      part[j] = root_part;
    } else {
      const double length = (skeleton->position.col(j) - skeleton->position.col(ancestor)).norm();
      part[j] = length <= bones * options_.max_limb_length ? part[ancestor] : j;
    }
    ++size[part[j]];
  }
  const int keep = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  for (int j = 0; j < n; ++j) {
    if (!skeleton->valid[j] || part[j] == keep) continue;
    DropJoint(j, skeleton);
    for (auto& row : skeleton->inlier) row[j] = false;  // the cut part's candidates are not the newborn's
  }
}

int FourDAssociator::JointsFollowedAlready(const TriangulatedSkeleton& skeleton) const {
  int followed = 0;
  for (int j = 0; j < layout_.joint_count(); ++j) {
    if (!skeleton.valid[j]) continue;
    followed += std::any_of(tracks_.begin(), tracks_.end(), [&](const PersonTrack& track) {
      return track.Knows(j) && (track.Position(j) - skeleton.position.col(j)).norm() < options_.track_distance;
    });
  }
  return followed;
}

void FourDAssociator::BirthNewPeople(const CandidateGraph& graph, const FreeMask& free, AssociationStats* stats) {
  auto start = std::chrono::steady_clock::now();
  std::vector<ParsedPerson> parsed;
  for (int v = 0; v < graph.view_count(); ++v) {
    std::vector<ParsedPerson> view_people = ParseFreeCandidates(graph, limbs_, v, free, options_);
    parsed.insert(parsed.end(), view_people.begin(), view_people.end());
  }
  const std::vector<PersonProposal> proposals = MatchAcrossViews(graph, parsed, options_);
  stats->association_ms += MillisecondsSince(start);

  start = std::chrono::steady_clock::now();
  std::vector<TriangulatedSkeleton> skeletons;
  for (const PersonProposal& proposal : proposals) {
    skeletons.push_back(TriangulateSkeleton(cameras_, graph, proposal.candidate, options_.triangulation));
    KeepLargestPlausiblePart(&skeletons.back());
  }
  stats->triangulation_ms += MillisecondsSince(start);
  // The most complete proposals are born first: a partial one of the same person (from other
  // views' parses) then meets that person as a duplicate or a fragment instead of being born too.
  std::vector<size_t> order(proposals.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return skeletons[a].valid_count > skeletons[b].valid_count; });
  for (size_t i : order) {
    start = std::chrono::steady_clock::now();
    const TriangulatedSkeleton& skeleton = skeletons[i];
    if (skeleton.valid_count < options_.min_birth_joints || IsDeniedByOtherViews(graph, proposals[i], skeleton) ||
        IsSomebodyFollowed(skeleton))
      continue;
    PersonTrack born(next_id_, layout_, options_);
    born.Update(skeleton, options_);
    born.RecordBones(skeleton);
    AssignIdentity(&born, skeleton, stats);
    RecordUsedCandidates(born.id(), proposals[i].candidate, skeleton);
    tracks_.push_back(std::move(born));
    stats->tracking_ms += MillisecondsSince(start);
  }
}

bool FourDAssociator::IsDeniedByOtherViews(const CandidateGraph& graph, const PersonProposal& proposal,
                                           const TriangulatedSkeleton& skeleton) const {
  return options_.min_denying_views > 0 &&
         DenyingViews(cameras_, graph, proposal, skeleton, options_.min_parsed_joints,
                      options_.triangulation.outlier_threshold_px) >= options_.min_denying_views;
}

bool FourDAssociator::IsSomebodyFollowed(const TriangulatedSkeleton& skeleton) {
  // A duplicate (shares joints, same place) is dropped; a fragment (the other part of a
  // split 2D parse) completes that person.
  for (PersonTrack& track : tracks_) {
    if (track.SharedJoints(skeleton) >= options_.min_common_joints) {
      if (track.MeanDistance(skeleton) < options_.duplicate_distance) return true;
    } else if (track.Adjoins(skeleton, layout_.limbs, options_.max_limb_length)) {
      track.MergeFragment(skeleton);
      return true;
    }
  }
  return JointsFollowedAlready(skeleton) * 2 > skeleton.valid_count;
}

void FourDAssociator::RetireLostPeople(AssociationStats* stats) {
  for (auto& lost : lost_) ++lost.frames_lost;
  std::erase_if(lost_, [&](const LostPerson& p) { return p.frames_lost > options_.reid_frames; });
  for (size_t k = 0; k < tracks_.size();) {
    if (tracks_[k].missed_frames() > options_.max_missed_frames) {
      lost_.push_back({std::move(tracks_[k]), 0});
      tracks_.erase(tracks_.begin() + k);
      ++stats->lost;
    } else {
      ++k;
    }
  }
}

}  // namespace tcap
