// 4D association and tracking on the synthetic world: identities, joint accuracy, two
// people crossing in several views, births, deaths and re-identification, another layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "eval/hungarian.h"
#include "synthetic/world.h"
#include "fusion/association/four_d_associator.h"

namespace tcap {
namespace {

/// Per frame, the truth person each output skeleton is matched to (Hungarian on the mean
/// joint distance, gated at 0.5 m), and every matched joint error.
struct TrackingResult {
  std::vector<std::map<int, int>> truth_to_id;  ///< [frame] truth id -> predicted id
  std::vector<double> joint_errors;             ///< metres, joints with confidence > 0
  int frames = 0;
};

double MeanJointDistance(const Skeleton3D& pred, const Skeleton3D& truth, std::vector<double>* errors = nullptr) {
  double sum = 0;
  int count = 0;
  for (int j = 0; j < pred.joints.cols(); ++j) {
    if (pred.joints(3, j) <= 0) continue;
    const double e = (pred.joints.col(j).head<3>() - truth.joints.col(j).head<3>()).norm();
    if (errors) errors->push_back(e);
    sum += e;
    ++count;
  }
  return count > 0 ? sum / count : 1e9;
}

TrackingResult Score(const std::vector<std::vector<Skeleton3D>>& outputs, const std::vector<std::vector<Skeleton3D>>& truth) {
  TrackingResult r;
  for (size_t f = 0; f < outputs.size(); ++f) {
    const auto& pred = outputs[f];
    Eigen::MatrixXd cost(truth[f].size(), pred.size());
    for (size_t g = 0; g < truth[f].size(); ++g)
      for (size_t p = 0; p < pred.size(); ++p) cost(g, p) = MeanJointDistance(pred[p], truth[f][g]);
    const std::vector<int> match = SolveAssignment(cost);
    std::map<int, int> m;
    for (size_t g = 0; g < truth[f].size(); ++g) {
      if (match[g] < 0 || cost(g, match[g]) > 0.5) continue;
      m[truth[f][g].id] = pred[match[g]].id;
      MeanJointDistance(pred[match[g]], truth[f][g], &r.joint_errors);
    }
    r.truth_to_id.push_back(m);
  }
  r.frames = static_cast<int>(outputs.size());
  return r;
}

/// Number of times a truth person's predicted id changes between frames where it is matched.
int IdentitySwitches(const TrackingResult& r, int truth_id) {
  int switches = 0, last = -1;
  for (const auto& m : r.truth_to_id) {
    const auto it = m.find(truth_id);
    if (it == m.end()) continue;
    if (last >= 0 && it->second != last) ++switches;
    last = it->second;
  }
  return switches;
}

int MatchedFrames(const TrackingResult& r, int truth_id) {
  return static_cast<int>(std::count_if(r.truth_to_id.begin(), r.truth_to_id.end(),
                                        [&](const auto& m) { return m.count(truth_id) > 0; }));
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1))];
}

std::vector<std::vector<Skeleton3D>> RunAll(FourDAssociator& associator, const std::vector<SyntheticFrame>& frames) {
  std::vector<std::vector<Skeleton3D>> out;
  for (const SyntheticFrame& f : frames) out.push_back(associator.Process(f.detections));
  return out;
}

std::vector<std::vector<Skeleton3D>> Truths(const std::vector<SyntheticFrame>& frames) {
  std::vector<std::vector<Skeleton3D>> t;
  for (const SyntheticFrame& f : frames) t.push_back(f.truth);
  return t;
}

TEST(AssociationSynthetic, TracksEveryoneWithoutIdentitySwitchesThroughCrossingAndHandshake) {
  SyntheticWorldOptions options;  // 3 people, 5 cameras, crossing and handshake, noise, misses, FPs
  options.frame_count = 125;
  const SyntheticWorld world(options);
  const std::vector<SyntheticFrame> frames = world.Generate();
  FourDAssociator associator(world.cameras(), world.layout());
  const TrackingResult r = Score(RunAll(associator, frames), Truths(frames));
  for (int person = 0; person < options.person_count; ++person) {
    EXPECT_EQ(IdentitySwitches(r, person), 0) << "person " << person;
    EXPECT_GE(MatchedFrames(r, person), r.frames - 2) << "person " << person;
  }
  ASSERT_FALSE(r.joint_errors.empty());
  EXPECT_LT(Quantile(r.joint_errors, 0.5), 0.03);
  EXPECT_LT(Quantile(r.joint_errors, 0.95), 0.10);
}

TEST(AssociationSynthetic, CrossingPairOverlapsInTwoViewsAndKeepsIdentities) {
  SyntheticWorldOptions options;
  options.person_count = 2;
  options.frame_count = 60;
  options.paf_confusion_distance_px = 80;  // PAFs leak a lot while they overlap
  const SyntheticWorld world(options);
  ASSERT_GE(world.crossing_views().first, 0);
  const std::vector<SyntheticFrame> frames = world.Generate();
  FourDAssociator associator(world.cameras(), world.layout());
  const TrackingResult r = Score(RunAll(associator, frames), Truths(frames));
  EXPECT_EQ(IdentitySwitches(r, 0), 0);
  EXPECT_EQ(IdentitySwitches(r, 1), 0);
  EXPECT_GE(MatchedFrames(r, 0), r.frames - 2);
  EXPECT_GE(MatchedFrames(r, 1), r.frames - 2);
  EXPECT_LT(Quantile(r.joint_errors, 0.95), 0.10);
}

TEST(AssociationSynthetic, RobustToHeavyNoiseMissesAndFalsePositives) {
  SyntheticWorldOptions options;
  options.frame_count = 80;
  options.pixel_noise_sigma = 5;
  options.miss_rate = 0.15;
  options.false_positive_rate = 0.3;
  options.seed = 7;
  const SyntheticWorld world(options);
  const std::vector<SyntheticFrame> frames = world.Generate();
  FourDAssociator associator(world.cameras(), world.layout());
  const auto outputs = RunAll(associator, frames);
  const TrackingResult r = Score(outputs, Truths(frames));
  for (int person = 0; person < options.person_count; ++person) EXPECT_EQ(IdentitySwitches(r, person), 0);
  EXPECT_LT(Quantile(r.joint_errors, 0.5), 0.05);
  // False positives must not become people: at most one extra person in any frame.
  for (const auto& people : outputs) EXPECT_LE(static_cast<int>(people.size()), options.person_count + 1);
}

/// Removes every candidate of `person` from a view (slicing the PAF matrices to match).
void RemovePerson(const SkeletonLayout& layout, const std::vector<std::vector<int>>& owner, int person,
                  ViewDetections* view) {
  std::vector<std::vector<int>> keep(layout.joint_count());
  for (int j = 0; j < layout.joint_count(); ++j) {
    std::vector<JointCandidate> kept;
    for (size_t c = 0; c < view->candidates[j].size(); ++c) {
      if (owner[j][c] == person) continue;
      keep[j].push_back(static_cast<int>(c));
      kept.push_back(view->candidates[j][c]);
    }
    view->candidates[j] = kept;
  }
  for (int k = 0; k < layout.limb_count(); ++k) {
    const auto [a, b] = layout.limbs[k];
    Eigen::MatrixXd m(keep[a].size(), keep[b].size());
    for (size_t r = 0; r < keep[a].size(); ++r)
      for (size_t c = 0; c < keep[b].size(); ++c) m(r, c) = view->pafs[k](keep[a][r], keep[b][c]);
    view->pafs[k] = m;
  }
}

TEST(AssociationSynthetic, LostPersonIsDroppedAndReidentifiedWhenBack) {
  SyntheticWorldOptions options;
  options.frame_count = 100;
  options.interaction = false;
  const SyntheticWorld world(options);
  std::vector<SyntheticFrame> frames = world.Generate();
  constexpr int kGone = 2, kFrom = 40, kTo = 55;  // person 2 vanishes from every view
  for (int f = kFrom; f < kTo; ++f)
    for (size_t v = 0; v < frames[f].detections.size(); ++v)
      RemovePerson(world.layout(), frames[f].candidate_person[v], kGone, &frames[f].detections[v]);
  AssociationOptions ao;
  ao.max_missed_frames = 5;
  FourDAssociator associator(world.cameras(), world.layout(), ao);
  const auto outputs = RunAll(associator, frames);
  const TrackingResult r = Score(outputs, Truths(frames));
  // Gone: not in the output once the missed-frame budget is spent.
  for (int f = kFrom + ao.max_missed_frames + 1; f < kTo; ++f)
    EXPECT_EQ(r.truth_to_id[f].count(kGone), 0u) << "frame " << f;
  // Back: found again right away, under its old id.
  EXPECT_EQ(r.truth_to_id[kTo + 1].count(kGone), 1u);
  EXPECT_EQ(IdentitySwitches(r, kGone), 0);
  std::set<int> ids;
  for (const auto& people : outputs)
    for (const auto& p : people) ids.insert(p.id);
  EXPECT_EQ(static_cast<int>(ids.size()), options.person_count);
}

TEST(AssociationSynthetic, WorksOnAnotherLayout) {
  // COCO-17 detections made from the synthetic BODY_25 ones: joints picked by name, PAF
  // scores from the candidates' owners (0.8 within a person, 0 across).
  SyntheticWorldOptions options;
  options.frame_count = 50;
  const SyntheticWorld world(options);
  const SkeletonLayout& coco = Coco17Layout();
  const SkeletonLayout& body25 = world.layout();
  std::vector<int> from(coco.joint_count());
  for (int j = 0; j < coco.joint_count(); ++j) from[j] = body25.JointIndex(coco.joint_names[j]);
  std::vector<SyntheticFrame> frames = world.Generate();
  std::vector<std::vector<Skeleton3D>> truth;
  std::vector<FrameDetections> detections;
  for (const SyntheticFrame& f : frames) {
    FrameDetections frame;
    for (size_t v = 0; v < f.detections.size(); ++v) {
      ViewDetections view = ViewDetections::Empty(coco.joint_count(), coco.limb_count());
      for (int j = 0; j < coco.joint_count(); ++j) view.candidates[j] = f.detections[v].candidates[from[j]];
      for (int k = 0; k < coco.limb_count(); ++k) {
        const auto [a, b] = coco.limbs[k];
        const auto& oa = f.candidate_person[v][from[a]];
        const auto& ob = f.candidate_person[v][from[b]];
        view.pafs[k] = Eigen::MatrixXd::Zero(oa.size(), ob.size());
        for (size_t r = 0; r < oa.size(); ++r)
          for (size_t c = 0; c < ob.size(); ++c) view.pafs[k](r, c) = (oa[r] >= 0 && oa[r] == ob[c]) ? 0.8 : 0.0;
      }
      frame.push_back(std::move(view));
    }
    detections.push_back(std::move(frame));
    std::vector<Skeleton3D> t = f.truth;
    for (Skeleton3D& s : t) {
      Eigen::Matrix4Xd j(4, coco.joint_count());
      for (int c = 0; c < coco.joint_count(); ++c) j.col(c) = s.joints.col(from[c]);
      s.joints = j;
    }
    truth.push_back(t);
  }
  FourDAssociator associator(world.cameras(), coco);
  std::vector<std::vector<Skeleton3D>> outputs;
  for (const auto& d : detections) outputs.push_back(associator.Process(d));
  const TrackingResult r = Score(outputs, truth);
  for (int person = 0; person < options.person_count; ++person) {
    EXPECT_EQ(IdentitySwitches(r, person), 0);
    EXPECT_GE(MatchedFrames(r, person), r.frames - 2);
  }
  EXPECT_LT(Quantile(r.joint_errors, 0.5), 0.04);
}

TEST(AssociationSynthetic, RejectsDetectionsThatDoNotFitTheRig) {
  SyntheticWorldOptions options;
  options.frame_count = 2;
  const SyntheticWorld world(options);
  FourDAssociator associator(world.cameras(), world.layout());
  SyntheticFrame frame = world.Frame(0);
  frame.detections.pop_back();
  EXPECT_THROW(associator.Process(frame.detections), std::invalid_argument);
  frame = world.Frame(0);
  frame.detections[0].pafs[3] = Eigen::MatrixXd::Zero(7, 7);
  EXPECT_THROW(associator.Process(frame.detections), std::invalid_argument);
}

TEST(AssociationOptions, ValidateNamesTheField) {
  AssociationOptions o;
  o.track_distance = 0;
  try {
    o.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("track_distance"), std::string::npos);
  }
}

}  // namespace
}  // namespace tcap
