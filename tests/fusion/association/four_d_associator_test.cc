// FourDAssociator on hand-made frames: a person the tracker missed for a few frames keeps
// their id when they reappear away from where the track expected them, unless their body is
// another (a child where an adult was); a bone length learnt
// from a wrong start is relearnt instead of rejecting the right joint for good.
#include "fusion/association/four_d_associator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

/// A frame of one person with joints `X`, seen exactly by every camera.
FrameDetections Frame(const std::vector<Camera>& cameras, const Eigen::Matrix3Xd& X) {
  return unit::ProjectPeople(cameras, Body25Layout(), {X}, unit::OwnerPaf(0.9, 0.05)).frame;
}

/// A frame of one person standing at (x, y).
FrameDetections Seen(const std::vector<Camera>& cameras, double x, double y) { return Frame(cameras, unit::Person(x, y)); }

FrameDetections Unseen(const std::vector<Camera>& cameras) {
  return FrameDetections(cameras.size(), ViewDetections::Empty(Body25Layout().joint_count(), Body25Layout().limb_count()));
}

TEST(UnitFourDAssociator, APersonMissedForAFewFramesKeepsTheirIdWhereverTheyReappearNearby) {
  const std::vector<Camera> cameras = unit::Rig(4);
  AssociationOptions options;
  options.smoothing = false;
  FourDAssociator associator(cameras, Body25Layout(), options);
  int id = -1;
  for (int t = 0; t < 10; ++t) {
    const std::vector<Skeleton3D> people = associator.Process(Seen(cameras, 0.0, 0.0));
    ASSERT_EQ(people.size(), 1u) << t;
    id = people[0].id;
  }
  // Three frames unseen (fewer than max_missed_frames: the track is missed, not lost), then
  // back 0.64 m away, diagonally to every camera: beyond the tracking edges (track_distance), the duplicate
  // radius and the track, so it comes back as a proposal of its own.
  for (int t = 0; t < 3; ++t) EXPECT_TRUE(associator.Process(Unseen(cameras)).empty());
  ASSERT_GT(0.64, options.duplicate_distance);
  AssociationStats stats;
  const std::vector<Skeleton3D> back = associator.Process(Seen(cameras, 0.45, 0.45), &stats);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, id);
  EXPECT_EQ(stats.born, 0);
  EXPECT_EQ(stats.reidentified, 1);
  // And only once: the missed track became the newborn, there is no second copy of them.
  EXPECT_EQ(associator.Process(Seen(cameras, 0.45, 0.45)).size(), 1u);
}

TEST(UnitFourDAssociator, SomebodyWithAnotherBodyWhereAPersonWasMissedGetsANewIdAndKeepsTheirJoints) {
  // Shelf's feedback run (frames 89-146): a ghost track learnt a torso 0.25 m short and was
  // lost; a real person walked in 0.8 m away, took its id and its bones, and every neck and
  // shoulder of theirs stretched those bones and was dropped. Here an adult is tracked and
  // missed, and a child (1.10 m against 1.75 m) appears where the adult would be.
  const std::vector<Camera> cameras = unit::Rig(4);
  AssociationOptions options;
  options.smoothing = false;
  FourDAssociator associator(cameras, Body25Layout(), options);
  int adult = -1;
  for (int t = 0; t < 10; ++t) adult = associator.Process(Seen(cameras, 0.0, 0.0)).at(0).id;
  for (int t = 0; t < 3; ++t) associator.Process(Unseen(cameras));
  BodyState state;
  state.position = Eigen::Vector2d(0.45, 0.45);
  const Eigen::Matrix3Xd child = PoseBody25(1.10, state);
  AssociationStats stats;
  const std::vector<Skeleton3D> first = associator.Process(Frame(cameras, child), &stats);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_NE(first[0].id, adult);
  EXPECT_EQ(stats.born, 1);
  EXPECT_EQ(stats.reidentified, 0);
  EXPECT_EQ(stats.reid_refused, 1);
  // Judged by their own bones, every joint of theirs is triangulated as they walk on (judged
  // by the adult's, the torso and legs would be dropped and only held, at half confidence).
  for (int t = 1; t <= 5; ++t) {
    state.position.x() += 0.03;
    const Eigen::Matrix3Xd walked = PoseBody25(1.10, state);
    const std::vector<Skeleton3D> people = associator.Process(Frame(cameras, walked));
    ASSERT_EQ(people.size(), 1u);
    for (int j = 0; j < Body25Layout().joint_count(); ++j) {
      EXPECT_GT(people[0].joints(3, j), 0.75) << "frame " << t << " joint " << j;
      EXPECT_LT((people[0].joints.col(j).head<3>() - walked.col(j)).norm(), 0.01) << "frame " << t << " joint " << j;
    }
  }
}

TEST(UnitFourDAssociator, PartsOfTwoFollowedPeopleStitchedTogetherAreNobodyNew) {
  // The synthetic hidden-limb detector's failure (bench interaction, takeover 0.5): free
  // candidates of one person's head and another's legs, joined by PAFs that ran across
  // them, matched across views into a proposal that was neither person's duplicate (its
  // mean distance to each was 0.5 m) and was born as a fifth person, who then took the
  // first person's arm from them for good.
  const std::vector<Camera> cameras = unit::Rig(4);
  const SkeletonLayout& layout = Body25Layout();
  const std::vector<Eigen::Matrix3Xd> people = {unit::Person(0.0, 0.0), unit::Person(1.0, 0.0, 1.0)};
  const std::vector<std::string> upper = {"Nose", "Neck", "RShoulder", "LShoulder", "REye", "LEye", "REar", "LEar"};
  const std::vector<std::string> lower = {"MidHip", "RHip", "LHip", "RKnee", "LKnee", "RAnkle", "LAnkle"};
  const auto frame = [&](bool stitched) {
    FrameDetections f;
    for (const Camera& camera : cameras) {
      unit::ViewBuilder view(layout);
      for (int k = 0; k < 2; ++k)
        for (int j = 0; j < layout.joint_count(); ++j) view.Add(j, unit::ProjectOrDie(camera, people[k].col(j)), k);
      if (stitched) {  // 1 cm beside the originals: the detector saw those joints twice
        const Eigen::Vector3d beside(0.0, 0.0, 0.01);
        for (const std::string& name : upper)
          view.Add(layout.JointIndex(name), unit::ProjectOrDie(camera, people[0].col(layout.JointIndex(name)) + beside), 2);
        for (const std::string& name : lower)
          view.Add(layout.JointIndex(name), unit::ProjectOrDie(camera, people[1].col(layout.JointIndex(name)) + beside), 2);
      }
      f.push_back(view.Build(unit::OwnerPaf(0.9, 0.05)));
    }
    return f;
  };
  FourDAssociator associator(cameras, layout);
  for (int t = 0; t < 8; ++t) ASSERT_EQ(associator.Process(frame(false)).size(), 2u) << t;
  for (int t = 0; t < 3; ++t) {
    AssociationStats stats;
    EXPECT_EQ(associator.Process(frame(true), &stats).size(), 2u) << t;
    EXPECT_EQ(stats.born, 0) << t;
  }
}

TEST(UnitFourDAssociator, ANewbornIsCutAtABoneNoBodyHas) {
  // bench interaction's failure at frame 0 (5 views, seed 2): a person parsed in every view
  // with the legs of the person next to them, through a PAF across the two, and born so,
  // with a torso 0.86 m long. Here one 2D person per view: person A's upper body and person
  // B's legs, 1.5 m away, joined by the Neck-MidHip PAF.
  const std::vector<Camera> cameras = unit::Rig(4);
  const SkeletonLayout& layout = Body25Layout();
  const Eigen::Matrix3Xd a = unit::Person(0.0, 0.0), b = unit::Person(1.5, 0.0);
  const std::vector<std::string> upper = {"Nose",   "Neck",   "RShoulder", "RElbow", "RWrist", "LShoulder", "LElbow",
                                          "LWrist", "REye",   "LEye",      "REar",   "LEar"};
  std::vector<bool> is_upper(layout.joint_count(), false);
  for (const std::string& name : upper) is_upper[layout.JointIndex(name)] = true;
  FrameDetections frame;
  for (const Camera& camera : cameras) {
    unit::ViewBuilder view(layout);
    for (int j = 0; j < layout.joint_count(); ++j) view.Add(j, unit::ProjectOrDie(camera, (is_upper[j] ? a : b).col(j)), 0);
    frame.push_back(view.Build(unit::OwnerPaf(0.9, 0.05)));
  }
  FourDAssociator associator(cameras, layout);
  std::vector<AssociatedDetections> associated;
  const std::vector<Skeleton3D> people = associator.Process(frame, nullptr, &associated);
  ASSERT_EQ(people.size(), 1u);
  ASSERT_EQ(associated.size(), 1u);
  // Nor are the cut joints' candidates reported as the newborn's.
  for (size_t v = 0; v < cameras.size(); ++v)
    for (int j = 0; j < layout.joint_count(); ++j)
      EXPECT_EQ(associated[0].views[v](2, j) > 0, !is_upper[j]) << "view " << v << " " << layout.joint_names[j];
  // The larger part is kept: B's 13 joints from the pelvis down, against A's 12 above.
  int kept = 0;
  for (int j = 0; j < layout.joint_count(); ++j) {
    if (people[0].joints(3, j) <= 0) continue;
    ++kept;
    EXPECT_FALSE(is_upper[j]) << layout.joint_names[j];
    EXPECT_LT((people[0].joints.col(j).head<3>() - b.col(j)).norm(), 1e-3) << layout.joint_names[j];
  }
  EXPECT_EQ(kept, layout.joint_count() - static_cast<int>(upper.size()));
}

TEST(UnitFourDAssociator, SomebodyNewFarFromAMissedPersonGetsANewId) {
  const std::vector<Camera> cameras = unit::Rig(4);
  FourDAssociator associator(cameras, Body25Layout());
  int id = -1;
  for (int t = 0; t < 10; ++t) id = associator.Process(Seen(cameras, 0.0, 0.0)).at(0).id;
  associator.Process(Unseen(cameras));
  const std::vector<Skeleton3D> other = associator.Process(Seen(cameras, 1.5, 1.0));
  ASSERT_EQ(other.size(), 1u);
  EXPECT_NE(other[0].id, id);
}

/// The neck the tracker outputs for the one person of `people` (NaN when it has none).
double NeckHeight(const std::vector<Skeleton3D>& people) {
  if (people.size() != 1 || people[0].joints(3, unit::kNeck) <= 0) return std::nan("");
  return people[0].joints(2, unit::kNeck);
}

// What Shelf's feedback run showed (frames 73-81, then 100-300): a person's first frames
// had the neck from the wrong candidates, the torso was learnt 0.2 m short, and every right
// neck after that stretched the bone past its tolerance and was dropped, for good.
TEST(UnitFourDAssociator, ATorsoLearntFromAWrongStartIsRelearntAndTheNeckComesBack) {
  const std::vector<Camera> cameras = unit::Rig(4);
  const Eigen::Matrix3Xd truth = unit::Person(0.0, 0.0);
  Eigen::Matrix3Xd wrong_start = truth;
  wrong_start(2, unit::kNeck) -= 0.2;
  const auto run = [&](int relearn_frames) {
    AssociationOptions options;
    options.smoothing = false;
    options.bone_relearn_frames = relearn_frames;
    FourDAssociator associator(cameras, Body25Layout(), options);
    for (int t = 0; t < 8; ++t) associator.Process(Frame(cameras, wrong_start));
    double neck = std::nan("");
    for (int t = 0; t < 20; ++t) neck = NeckHeight(associator.Process(Frame(cameras, truth)));
    return neck;
  };
  const AssociationOptions defaults;
  EXPECT_NEAR(run(defaults.bone_relearn_frames), truth(2, unit::kNeck), 1e-6);
  EXPECT_TRUE(std::isnan(run(1000))) << "without relearning the neck stays dropped";
}

/// A frame of one person with joints `X` where the joints `hidden` are seen only by camera
/// `only_view` (the others see them covered), every other joint by every camera.
FrameDetections SeenByOneView(const std::vector<Camera>& cameras, const Eigen::Matrix3Xd& X,
                              const std::vector<int>& hidden, int only_view) {
  FrameDetections frame;
  for (size_t v = 0; v < cameras.size(); ++v) {
    unit::ViewBuilder view(Body25Layout());
    for (int j = 0; j < Body25Layout().joint_count(); ++j) {
      const bool covered = std::find(hidden.begin(), hidden.end(), j) != hidden.end() && static_cast<int>(v) != only_view;
      if (!covered) view.Add(j, unit::ProjectOrDie(cameras[v], X.col(j)), 0);
    }
    frame.push_back(view.Build(unit::OwnerPaf(0.9, 0.05)));
  }
  return frame;
}

// What Shelf showed (frames 285-289): a person walking at about 1 m/s whose left elbow only
// one view saw; the elbow was placed on that view's ray at the depth of its last
// triangulation and stayed there while the shoulder walked on, the upper arm stretching
// from 0.30 to 0.37 m. Here the person walks along camera 0's optical axis, where a single
// view cannot see the motion at all, and the left arm is covered in every other view for
// four frames: the elbow and wrist must keep up with the body.
TEST(UnitFourDAssociator, AWalkingPersonsArmSeenByOneViewKeepsUpWithTheBody) {
  const std::vector<Camera> cameras = unit::Rig(4);
  AssociationOptions options;
  options.smoothing = false;
  FourDAssociator associator(cameras, Body25Layout(), options);
  constexpr int kLElbow = 6, kLWrist = 7;
  constexpr double kStep = 0.05;  // m per frame towards camera 0 (1.25 m/s at 25 Hz)
  const auto at = [&](int t) { return unit::Person(-0.5 + kStep * t, 0.0); };
  for (int t = 0; t < 10; ++t) ASSERT_EQ(associator.Process(Frame(cameras, at(t))).size(), 1u) << t;
  for (int t = 10; t < 10 + options.joint_hold_frames - 1; ++t) {
    const std::vector<Skeleton3D> people =
        associator.Process(SeenByOneView(cameras, at(t), {kLElbow, kLWrist}, 0));
    ASSERT_EQ(people.size(), 1u) << t;
    for (int j : {kLElbow, kLWrist}) {
      ASSERT_GT(people[0].joints(3, j), 0) << "joint " << j << " frame " << t;
      EXPECT_LT((people[0].joints.col(j).head<3>() - at(t).col(j)).norm(), 0.03) << "joint " << j << " frame " << t;
    }
  }
}

}  // namespace
}  // namespace tcap
