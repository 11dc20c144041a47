#include "fusion/association/track_assignment.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "common/geometry/ray.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

using unit::kNose;
using unit::kRElbow;
using unit::kRWrist;
constexpr int kViews = 3;
constexpr int kElbowWristLimb = 9;  // BODY_25 limb (3, 4)

/// Two people in a 3-camera rig, candidates at their exact projections; optional clutter.
struct Scene {
  std::vector<Camera> cameras = unit::Rig(kViews);
  const SkeletonLayout& layout = Body25Layout();
  std::vector<Eigen::Matrix3Xd> people = {unit::Person(0.0, -0.8, 0.3), unit::Person(0.2, 0.8, -2.0)};
  FrameDetections frame;
  std::vector<std::vector<std::vector<int>>> index;  // [view][person][joint]
  std::vector<int> clutter;                          // [view]: index of the clutter candidate, -1 = none

  /// `paf(limb, owner_a, owner_b)`; a clutter candidate of `clutter_joint` at `clutter_pixel`
  /// in view 0 when clutter_joint >= 0; people's candidates of `drop_joint` removed in view 0.
  void Build(const std::function<double(int, int, int)>& paf, int clutter_joint = -1,
             Eigen::Vector2d clutter_pixel = Eigen::Vector2d(40, 40), int drop_joint = -1) {
    frame.clear();
    index.assign(kViews, std::vector<std::vector<int>>(2, std::vector<int>(layout.joint_count(), -1)));
    clutter.assign(kViews, -1);
    for (int v = 0; v < kViews; ++v) {
      unit::ViewBuilder b(layout);
      for (int i = 0; i < 2; ++i) {
        const int k = v % 2 == 0 ? i : 1 - i;
        for (int j = 0; j < layout.joint_count(); ++j)
          if (!(v == 0 && j == drop_joint)) index[v][k][j] = b.Add(j, unit::ProjectOrDie(cameras[v], people[k].col(j)), k);
      }
      if (v == 0 && clutter_joint >= 0) clutter[v] = b.Add(clutter_joint, clutter_pixel, -1);
      frame.push_back(b.Build(paf));
    }
  }
};

/// Predictions 2 cm off the true joints.
std::vector<PersonPrediction> Predictions(const std::vector<Eigen::Matrix3Xd>& people) {
  std::vector<PersonPrediction> out;
  for (const auto& X : people) {
    PersonPrediction p;
    p.joints = X.colwise() + Eigen::Vector3d(0.02, 0.0, 0.0);
    p.known.assign(X.cols(), true);
    out.push_back(p);
  }
  return out;
}

std::function<double(int, int, int)> UniformPaf(double value) {
  return [value](int, int a, int b) { return a < 0 || b < 0 ? 0.0 : value; };
}

void ExpectNoCandidateTwice(const std::vector<ViewAssignment>& result) {
  for (size_t v = 0; v < result.size(); ++v) {
    const int joints = static_cast<int>(result[v][0].size());
    for (int j = 0; j < joints; ++j) {
      std::set<int> used;
      for (const auto& person : result[v]) {
        if (person[j] < 0) continue;
        EXPECT_TRUE(used.insert(person[j]).second) << "view " << v << " joint " << j << " candidate " << person[j];
      }
    }
  }
}

TEST(UnitTrackAssignment, EachCandidateGoesToThePersonWhosePredictionItsRayPasses) {
  Scene scene;
  scene.Build(UniformPaf(0.5));  // PAFs carry no information here
  const CandidateGraph graph(scene.cameras, scene.layout, scene.frame);
  const LimbGraph limbs(scene.layout);
  // The premise: each candidate's ray misses the other person's joint by far.
  for (int v = 0; v < kViews; ++v)
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 25; ++j)
        ASSERT_GT(PointRayDistance(scene.people[1 - k].col(j), graph.Candidates(v, j)[scene.index[v][k][j]].ray), 0.3)
            << v << " " << k << " " << j;

  const AssociationOptions o;
  const std::vector<ViewAssignment> result = AssignToTrackedPeople(graph, limbs, Predictions(scene.people), o);
  ASSERT_EQ(result.size(), 3u);
  for (int v = 0; v < kViews; ++v) {
    ASSERT_EQ(result[v].size(), 2u);
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 25; ++j) EXPECT_EQ(result[v][k][j], scene.index[v][k][j]) << v << " " << k << " " << j;
  }
  ExpectNoCandidateTwice(result);

  // Swapping the predictions swaps the assignment: it is the prediction that decides.
  const std::vector<ViewAssignment> swapped =
      AssignToTrackedPeople(graph, limbs, Predictions({scene.people[1], scene.people[0]}), o);
  for (int v = 0; v < kViews; ++v)
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 25; ++j) EXPECT_EQ(swapped[v][k][j], scene.index[v][1 - k][j]) << v << " " << k << " " << j;
}

TEST(UnitTrackAssignment, AJointThePredictionLostComesBackThroughItsLimbs) {
  // Same-person PAFs only: the limbs say who is who.
  Scene scene;
  scene.Build([](int, int a, int b) { return a >= 0 && a == b ? 0.8 : 0.0; });
  const CandidateGraph graph(scene.cameras, scene.layout, scene.frame);
  const LimbGraph limbs(scene.layout);
  // The joint visited first (the limb graph's root) has no tracking edge for person 0 and,
  // when visited, no assigned neighbour either: only a later sweep can place it.
  const int first = limbs.order.front();
  std::vector<PersonPrediction> predictions = Predictions(scene.people);
  predictions[0].known[first] = false;
  const std::vector<ViewAssignment> result = AssignToTrackedPeople(graph, limbs, predictions, AssociationOptions{});
  for (int v = 0; v < kViews; ++v) {
    EXPECT_EQ(result[v][0][first], scene.index[v][0][first]) << "view " << v;
    EXPECT_EQ(result[v][1][first], scene.index[v][1][first]) << "view " << v;
  }
  ExpectNoCandidateTwice(result);
}

TEST(UnitTrackAssignment, NoPredictionsNoPeopleNoAssignment) {
  Scene scene;
  scene.Build(UniformPaf(0.5));
  const CandidateGraph graph(scene.cameras, scene.layout, scene.frame);
  const std::vector<ViewAssignment> none = AssignToTrackedPeople(graph, LimbGraph(scene.layout), {}, AssociationOptions{});
  ASSERT_EQ(none.size(), 3u);
  for (const auto& view : none) EXPECT_TRUE(view.empty());
  // A person with no known joint has nothing to grow from.
  PersonPrediction blind = Predictions({scene.people[0]})[0];
  blind.known.assign(25, false);
  const std::vector<ViewAssignment> r = AssignToTrackedPeople(graph, LimbGraph(scene.layout), {blind}, AssociationOptions{});
  for (const auto& view : r)
    for (int j = 0; j < 25; ++j) EXPECT_EQ(view[0][j], -1) << j;
}

TEST(UnitTrackAssignment, WithoutAPredictionThePafToTheAssignedNeighbourDecides) {
  Scene scene;
  // Uninformative PAFs except on the elbow-wrist limb.
  auto paf = [](bool crossed) {
    return [crossed](int limb, int a, int b) {
      if (limb != kElbowWristLimb) return 0.5;
      return ((a == b) != crossed) ? 0.9 : 0.1;
    };
  };
  scene.Build(paf(false));
  const LimbGraph limbs(scene.layout);
  const AssociationOptions o;
  {
    const CandidateGraph graph(scene.cameras, scene.layout, scene.frame);
    std::vector<PersonPrediction> pred = Predictions(scene.people);
    pred[0].known[kRWrist] = false;
    const std::vector<ViewAssignment> r = AssignToTrackedPeople(graph, limbs, pred, o);
    for (int v = 0; v < kViews; ++v)
      for (int k = 0; k < 2; ++k) EXPECT_EQ(r[v][k][kRWrist], scene.index[v][k][kRWrist]) << v << " " << k;
  }
  // With the elbow-wrist PAFs crossed and no wrist prediction for anyone, each person takes
  // the wrist their elbow's PAF points to, whatever the geometry says.
  scene.Build(paf(true));
  const CandidateGraph graph(scene.cameras, scene.layout, scene.frame);
  std::vector<PersonPrediction> pred = Predictions(scene.people);
  pred[0].known[kRWrist] = pred[1].known[kRWrist] = false;
  const std::vector<ViewAssignment> r = AssignToTrackedPeople(graph, limbs, pred, o);
  for (int v = 0; v < kViews; ++v) {
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(r[v][k][kRElbow], scene.index[v][k][kRElbow]) << v << " " << k;
      EXPECT_EQ(r[v][k][kRWrist], scene.index[v][1 - k][kRWrist]) << v << " " << k;
    }
  }
  ExpectNoCandidateTwice(r);
}

TEST(UnitTrackAssignment, AFarCandidateWithoutPafSupportIsNotAssigned) {
  Scene scene;
  scene.Build(UniformPaf(0.5), kRWrist);  // clutter wrist in a corner of view 0, PAF 0
  const CandidateGraph graph(scene.cameras, scene.layout, scene.frame);
  const LimbGraph limbs(scene.layout);
  const AssociationOptions o;
  std::vector<PersonPrediction> pred = Predictions(scene.people);
  const Ray& clutter_ray = graph.Candidates(0, kRWrist)[scene.clutter[0]].ray;
  for (const auto& p : pred) ASSERT_GT(PointRayDistance(p.joints.col(kRWrist), clutter_ray), o.track_distance);
  std::vector<ViewAssignment> r = AssignToTrackedPeople(graph, limbs, pred, o);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(r[0][k][kRWrist], scene.index[0][k][kRWrist]) << k;
  // Even when the real wrists are out of reach, nobody takes the clutter.
  pred[0].joints.col(kRWrist) += Eigen::Vector3d(0, 0, 1.0);
  pred[1].joints.col(kRWrist) += Eigen::Vector3d(0, 0, 1.0);
  r = AssignToTrackedPeople(graph, limbs, pred, o);
  for (int k = 0; k < 2; ++k) EXPECT_NE(r[0][k][kRWrist], scene.clutter[0]) << k;

  // A joint with only clutter in a view stays unassigned there.
  scene.Build(UniformPaf(0.5), kNose, Eigen::Vector2d(1000, 40), /*drop_joint=*/kNose);
  const CandidateGraph only_clutter(scene.cameras, scene.layout, scene.frame);
  ASSERT_EQ(only_clutter.Candidates(0, kNose).size(), 1u);
  for (const auto& p : pred)
    ASSERT_GT(PointRayDistance(p.joints.col(kNose), only_clutter.Candidates(0, kNose)[0].ray), o.track_distance);
  r = AssignToTrackedPeople(only_clutter, limbs, Predictions(scene.people), o);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(r[0][k][kNose], -1) << k;
    EXPECT_EQ(r[1][k][kNose], scene.index[1][k][kNose]) << k;  // other views unaffected
  }
}

TEST(UnitTrackAssignment, NoCandidateGoesToTwoPeople) {
  Scene scene;
  scene.Build(UniformPaf(0.5));
  const CandidateGraph graph(scene.cameras, scene.layout, scene.frame);
  // Both tracked people predicted at person 0: they compete for the same candidates.
  const std::vector<PersonPrediction> pred = Predictions({scene.people[0], scene.people[0]});
  const std::vector<ViewAssignment> r = AssignToTrackedPeople(graph, LimbGraph(scene.layout), pred, AssociationOptions{});
  ExpectNoCandidateTwice(r);
  for (int v = 0; v < kViews; ++v) {
    for (int j = 0; j < 25; ++j) {
      const bool first = r[v][0][j] == scene.index[v][0][j], second = r[v][1][j] == scene.index[v][0][j];
      EXPECT_TRUE(first != second) << "exactly one of them gets person 0's candidate, view " << v << " joint " << j;
    }
  }
}

}  // namespace
}  // namespace tcap

namespace tcap {
namespace {

/// One camera, one candidate of `joint` at a standing person's projection, and two tracked
/// people (ids 10 and 11) predicting only that joint, both exactly there.
struct OneCandidateScene {
  explicit OneCandidateScene(int joint) : joint(joint), predictions(2) {
    unit::ViewBuilder b(layout);
    b.Add(joint, unit::ProjectOrDie(cameras[0], person.col(joint)), 0);
    frame = {b.Build([](int, int, int) { return 0.0; })};
    for (int k = 0; k < 2; ++k) {
      predictions[k].joints = person;
      predictions[k].known.assign(layout.joint_count(), false);
      predictions[k].known[joint] = true;
      predictions[k].id = 10 + k;
    }
  }
  /// The candidate's tau of people 10 and 11.
  void SetTau(float tau_10, float tau_11) {
    frame[0].tau_person_ids = {10, 11};
    frame[0].candidates[joint][0].tau = {tau_10, tau_11};
  }
  /// The id of the person the candidate goes to (10 or 11), -1 for nobody.
  int Owner(const AssociationOptions& options = AssociationOptions()) const {
    const CandidateGraph graph(cameras, layout, frame);
    const std::vector<ViewAssignment> a = AssignToTrackedPeople(graph, LimbGraph(layout), predictions, options);
    return a[0][0][joint] == 0 ? 10 : a[0][1][joint] == 0 ? 11 : -1;
  }

  int joint;
  std::vector<Camera> cameras = unit::Rig(1);
  const SkeletonLayout& layout = Body25Layout();
  Eigen::Matrix3Xd person = unit::Person(0.0, 0.0, 0.0);
  FrameDetections frame;
  std::vector<PersonPrediction> predictions;
};

// Eq. 6 (Zhang et al., ICCV 2021): the visibility masks decide between two people whose
// predictions are about equally close to one candidate.
TEST(TrackAssignment, OccupancyPriorsDecideBetweenPeoplePredictedAtTheSameJoint) {
  OneCandidateScene scene(unit::kNose);
  for (int k = 0; k < 2; ++k)
    scene.predictions[k].joints.col(unit::kNose) += Eigen::Vector3d(0.01 * (k + 1), 0, 0);  // person 10 is nearer
  AssociationOptions options;
  EXPECT_EQ(scene.Owner(options), 10);  // no masks: the nearer prediction
  scene.SetTau(0.1f, 0.9f);             // the masks say the pixel is person 11's
  EXPECT_EQ(scene.Owner(options), 11);
  options.use_occupancy = false;
  EXPECT_EQ(scene.Owner(options), 10);  // switched off
  options.use_occupancy = true;
  scene.SetTau(0.0f, 0.0f);  // outside every mask: no information
  EXPECT_EQ(scene.Owner(options), 10);
}

// The masks arbitrate between the people who could own a candidate: a wrist seen against its
// partner's body (a hug, the synthetic bench's failure with feedback at 5 views) keeps its
// tracking edge when the partner's own wrist is nowhere near; the same masks decide it when
// the partner's wrist is predicted there too, or when the partner lost that joint.
TEST(TrackAssignment, OnlyThePeopleWhoseJointCouldBeTheCandidateShareItsPixel) {
  OneCandidateScene scene(unit::kRWrist);
  scene.SetTau(0.25f, 1.0f);  // inside 11's mask, at the edge of 10's
  std::vector<PersonPrediction>& predictions = scene.predictions;
  predictions[0].joints.col(unit::kRWrist) += Eigen::Vector3d(0.01, 0, 0);
  predictions[1].joints.col(unit::kRWrist) += Eigen::Vector3d(0.6, 0, 0);  // 11's wrist is elsewhere
  EXPECT_EQ(scene.Owner(), 10);
  predictions[1].joints.col(unit::kRWrist) = scene.person.col(unit::kRWrist) + Eigen::Vector3d(0.02, 0, 0);
  EXPECT_EQ(scene.Owner(), 11) << "both wrists predicted there: the masks decide";
  predictions[1].known[unit::kRWrist] = false;  // 11 lost the wrist: it could be this one
  EXPECT_EQ(scene.Owner(), -1) << "10's share is too small to take it";
  scene.SetTau(0.0f, 1.0f);
  predictions[1].known[unit::kRWrist] = true;
  predictions[1].joints.col(unit::kRWrist) += Eigen::Vector3d(0.6, 0, 0);
  EXPECT_EQ(scene.Owner(), 10) << "no contender's joint reaches it: the masks carry no information about it";
}

}  // namespace
}  // namespace tcap
