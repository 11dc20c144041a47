#include "calibration/extrinsics/person_matching.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <optional>
#include <random>

#include "fusion/association/person_proposals.h"

namespace tcap {
namespace {

/// A parsed 2D person: per joint, the measured pixel and its normalised, undistorted
/// coordinates (absent joints unset).
struct Person2D {
  std::vector<std::optional<Eigen::Vector2d>> pixel, normalized;
};

/// people[f]: the 2D people of one camera's frame f.
using CameraPeople = std::vector<std::vector<Person2D>>;

CameraPeople ParsePeople(const Camera& camera, const std::vector<ViewDetections>& stream, size_t frames,
                         double min_score) {
  const SkeletonLayout& layout = Body25Layout();
  const LimbGraph limbs(layout);
  AssociationOptions parse;
  parse.min_parsed_joints = 4;
  CameraPeople out(frames);
  const std::vector<Camera> one = {camera};
  for (size_t f = 0; f < frames; ++f) {
    const FrameDetections frame = {stream[f]};  // the graph refers into it: it must outlive the graph
    const ViewDetections& view = frame[0];
    if (view.candidates.size() != static_cast<size_t>(layout.joint_count())) continue;
    const CandidateGraph graph(one, layout, frame);
    // Weak keypoints are left out of the parse as if another person had claimed them.
    FreeMask free(1, std::vector<std::vector<bool>>(layout.joint_count()));
    for (int j = 0; j < layout.joint_count(); ++j)
      for (const JointCandidate& c : view.candidates[j]) free[0][j].push_back(c.score >= min_score);
    for (const ParsedPerson& p : ParseFreeCandidates(graph, limbs, 0, free, parse)) {
      Person2D person{std::vector<std::optional<Eigen::Vector2d>>(layout.joint_count()),
                      std::vector<std::optional<Eigen::Vector2d>>(layout.joint_count())};
      for (int j = 0; j < layout.joint_count(); ++j) {
        if (p.candidate[j] < 0) continue;
        const Eigen::Vector2d px = view.candidates[j][p.candidate[j]].pixel;
        person.pixel[j] = px;
        person.normalized[j] = NormalizedImagePoint(camera, px);
      }
      out[f].push_back(std::move(person));
    }
  }
  return out;
}

/// Sampson distance of a normalised correspondence under E, in pixels via `focal`.
double Sampson(const Eigen::Matrix3d& E, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double focal) {
  const Eigen::Vector3d x = a.homogeneous(), y = b.homogeneous();
  const Eigen::Vector3d Ex = E * x, Ety = E.transpose() * y;
  const double num = y.dot(Ex);
  const double den = Ex.head<2>().squaredNorm() + Ety.head<2>().squaredNorm();
  return den > 0 ? focal * std::abs(num) / std::sqrt(den) : 1e9;
}

/// Epipolar inlier joints between two people under E.
std::vector<int> InlierJoints(const Person2D& a, const Person2D& b, const Eigen::Matrix3d& E, double focal,
                              double inlier_px) {
  std::vector<int> joints;
  for (size_t j = 0; j < a.normalized.size(); ++j)
    if (a.normalized[j] && b.normalized[j] && Sampson(E, *a.normalized[j], *b.normalized[j], focal) < inlier_px)
      joints.push_back(static_cast<int>(j));
  return joints;
}

int SharedJoints(const Person2D& a, const Person2D& b) {
  int n = 0;
  for (size_t j = 0; j < a.normalized.size(); ++j) n += a.normalized[j] && b.normalized[j];
  return n;
}

/// A match of person i of camera a to person j of camera b at frame f.
struct Match {
  int frame, a, b;
};

/// Under E, every frame's people matched greedily by inlier count (one-to-one); returns
/// the matches with at least min_inliers inliers and, in *score, their inlier total.
std::vector<Match> MatchUnder(const Eigen::Matrix3d& E, const CameraPeople& pa, const CameraPeople& pb, double focal,
                              const PersonMatchOptions& o, int* score) {
  std::vector<Match> matches;
  *score = 0;
  for (size_t f = 0; f < pa.size(); ++f) {
    std::vector<std::tuple<int, int, int>> scored;  // inliers, i, j
    for (size_t i = 0; i < pa[f].size(); ++i)
      for (size_t j = 0; j < pb[f].size(); ++j) {
        const int n = static_cast<int>(InlierJoints(pa[f][i], pb[f][j], E, focal, o.inlier_px).size());
        if (n >= o.min_inliers) scored.emplace_back(n, static_cast<int>(i), static_cast<int>(j));
      }
    std::sort(scored.rbegin(), scored.rend());
    std::vector<bool> used_a(pa[f].size()), used_b(pb[f].size());
    for (const auto& [n, i, j] : scored) {
      if (used_a[i] || used_b[j]) continue;
      used_a[i] = used_b[j] = true;
      matches.push_back({static_cast<int>(f), i, j});
      *score += n;
    }
  }
  return matches;
}

/// RANSAC over pairs of candidate person matches of different frames: each sample's
/// joints give essential matrices (five-point), each scored by MatchUnder.
std::vector<Match> MatchPair(const CameraPeople& pa, const CameraPeople& pb, double focal, const PersonMatchOptions& o,
                             Eigen::Matrix3d* best_E) {
  std::vector<Match> candidates;
  for (size_t f = 0; f < pa.size(); ++f)
    for (size_t i = 0; i < pa[f].size(); ++i)
      for (size_t j = 0; j < pb[f].size(); ++j)
        if (SharedJoints(pa[f][i], pb[f][j]) >= o.min_joints)
          candidates.push_back({static_cast<int>(f), static_cast<int>(i), static_cast<int>(j)});
  std::vector<Match> best;
  int best_score = 0;
  if (candidates.size() < 2) return best;
  std::mt19937 rng(o.seed);
  std::uniform_int_distribution<size_t> pick(0, candidates.size() - 1);
  for (int it = 0, since_best = 0; it < o.iterations && since_best < o.patience; ++it, ++since_best) {
    const Match m1 = candidates[pick(rng)], m2 = candidates[pick(rng)];
    if (m1.frame == m2.frame) continue;
    std::vector<cv::Point2d> x1, x2;
    for (const Match& m : {m1, m2}) {
      const Person2D &a = pa[m.frame][m.a], &b = pb[m.frame][m.b];
      for (size_t j = 0; j < a.normalized.size(); ++j)
        if (a.normalized[j] && b.normalized[j]) {
          x1.emplace_back(a.normalized[j]->x(), a.normalized[j]->y());
          x2.emplace_back(b.normalized[j]->x(), b.normalized[j]->y());
        }
    }
    const cv::Mat Es = cv::findEssentialMat(x1, x2, cv::Mat::eye(3, 3, CV_64F), cv::RANSAC, 0.99, o.inlier_px / focal);
    for (int k = 0; k + 3 <= Es.rows; k += 3) {
      Eigen::Matrix3d E;
      cv::cv2eigen(Es.rowRange(k, k + 3), E);
      int score = 0;
      std::vector<Match> matches = MatchUnder(E, pa, pb, focal, o, &score);
      if (score > best_score) best_score = score, best = std::move(matches), *best_E = E, since_best = 0;
    }
  }
  return best;
}

}  // namespace

Eigen::Vector2d NormalizedImagePoint(const Camera& camera, const Eigen::Vector2d& pixel) {
  return (camera.K().inverse() * camera.Undistort(pixel).homogeneous()).hnormalized();
}

std::vector<KeypointTrack> BuildPersonTracks(const std::vector<Camera>& intrinsics,
                                             const std::vector<std::vector<ViewDetections>>& streams,
                                             const PersonMatchOptions& options) {
  const int n = static_cast<int>(intrinsics.size());
  size_t frames = streams.empty() ? 0 : streams[0].size();
  for (const auto& s : streams) frames = std::min(frames, s.size());
  std::vector<CameraPeople> people;
  for (int c = 0; c < n; ++c) people.push_back(ParsePeople(intrinsics[c], streams[c], frames, options.min_score));
  // The hub: the camera with the most candidate person matches over its pairs.
  int hub = 0;
  size_t most = 0;
  for (int c = 0; c < n; ++c) {
    size_t count = 0;
    for (int d = 0; d < n; ++d)
      for (size_t f = 0; d != c && f < frames; ++f)
        for (const Person2D& a : people[c][f])
          for (const Person2D& b : people[d][f]) count += SharedJoints(a, b) >= options.min_joints;
    if (count > most) most = count, hub = c;
  }
  std::map<std::tuple<int, int, int>, KeypointTrack> tracks;  // (frame, hub person, joint)
  for (int c = 0; c < n; ++c) {
    if (c == hub) continue;
    const double focal = 0.5 * (intrinsics[hub].K()(0, 0) + intrinsics[c].K()(0, 0));
    Eigen::Matrix3d E;
    for (const Match& m : MatchPair(people[hub], people[c], focal, options, &E)) {
      const Person2D &a = people[hub][m.frame][m.a], &b = people[c][m.frame][m.b];
      for (int j : InlierJoints(a, b, E, focal, options.inlier_px)) {
        KeypointTrack& t = tracks[{m.frame, m.a, j}];
        if (t.cameras.empty()) t = {m.frame, m.a, j, {hub}, {*a.pixel[j]}};
        t.cameras.push_back(c);
        t.pixels.push_back(*b.pixel[j]);
      }
    }
  }
  std::vector<KeypointTrack> out;
  for (auto& [key, t] : tracks) {
    // Cameras ascending, as KeypointTrack promises.
    std::vector<size_t> order(t.cameras.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return t.cameras[x] < t.cameras[y]; });
    KeypointTrack sorted{t.frame, t.person, t.joint, {}, {}};
    for (size_t k : order) sorted.cameras.push_back(t.cameras[k]), sorted.pixels.push_back(t.pixels[k]);
    out.push_back(std::move(sorted));
  }
  return out;
}

}  // namespace tcap
