#pragma once
/// @file Parsing and matching edges for people not yet tracked: free candidates parsed
/// into 2D people per view, then 2D people matched across views into new 3D people.

#include <vector>

#include "common/geometry/camera.h"
#include "fusion/association/association_options.h"
#include "fusion/association/candidate_graph.h"
#include "fusion/association/skeleton_triangulation.h"

namespace tcap {

/// A 2D person parsed in one view: candidate index per joint (-1 = none).
struct ParsedPerson {
  int view = 0;
  std::vector<int> candidate;
  int joint_count = 0;
};

/// `free[v][j][c]` is true for candidates no tracked person claimed.
using FreeMask = std::vector<std::vector<std::vector<bool>>>;

/// Groups a view's free candidates into 2D people through parsing edges: limb edges with
/// PAF >= min_paf are taken strongest first; an edge joins or merges groups as long as no
/// group gets two candidates of one joint (the greedy bottom-up parse of OpenPose, Cao et
/// al., CVPR 2017, over the layout's limb graph). People with fewer than
/// min_parsed_joints joints are dropped.
std::vector<ParsedPerson> ParseFreeCandidates(const CandidateGraph& graph, const LimbGraph& limbs, int view,
                                              const FreeMask& free, const AssociationOptions& options);

/// A new person proposed by matching: `candidate[v][j]`, -1 where absent.
struct PersonProposal {
  std::vector<std::vector<int>> candidate;
  int view_count = 0;
};

/// Matches 2D people across views through matching edges. Two 2D people of different
/// views score the mean over shared joints of max(0, 1 - d_ray_ray / match_distance)
/// (needs min_common_joints shared joints, and scores >= min_match_score). View pairs are
/// merged best first into proposals holding at most one 2D person per view, and only when
/// every comparable pair inside the merged proposal matches (a clique, as the 4D association graph's
/// cross-view cliques). Proposals spanning fewer than min_birth_views are dropped.
std::vector<PersonProposal> MatchAcrossViews(const CandidateGraph& graph, const std::vector<ParsedPerson>& parsed,
                                             const AssociationOptions& options);

/// How many views deny `skeleton`, the triangulation of `proposal`: views the proposal has
/// no candidate in, where at least `min_joints` of its joints project inside the image and
/// none of those has a candidate of its joint within `radius_px`. A real person is detected
/// where views see them, or hidden in a view or two; a ghost met by two views' rays of two
/// other people is seen nowhere else.
int DenyingViews(const std::vector<Camera>& cameras, const CandidateGraph& graph, const PersonProposal& proposal,
                 const TriangulatedSkeleton& skeleton, int min_joints, double radius_px);

}  // namespace tcap
