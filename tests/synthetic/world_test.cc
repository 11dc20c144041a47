// Tests of the synthetic world: determinism, visibility, the noiseless detector, bone
// lengths over time, the crossing, the handshake, option validation and speed.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/skeleton/body25.h"
#include "synthetic/body.h"
#include "synthetic/world.h"

namespace tcap {
namespace {

int J(const char* name) { return Body25Layout().JointIndex(name); }

bool SameDetections(const FrameDetections& a, const FrameDetections& b) {
  if (a.size() != b.size()) return false;
  for (size_t v = 0; v < a.size(); ++v) {
    for (size_t j = 0; j < a[v].candidates.size(); ++j) {
      if (a[v].candidates[j].size() != b[v].candidates[j].size()) return false;
      for (size_t c = 0; c < a[v].candidates[j].size(); ++c)
        if (a[v].candidates[j][c].pixel != b[v].candidates[j][c].pixel ||
            a[v].candidates[j][c].score != b[v].candidates[j][c].score)
          return false;
    }
    for (size_t k = 0; k < a[v].pafs.size(); ++k)
      if (a[v].pafs[k] != b[v].pafs[k]) return false;
  }
  return true;
}

SyntheticWorldOptions Noiseless() {
  SyntheticWorldOptions o;
  o.pixel_noise_sigma = 0;
  o.miss_rate = 0;
  o.false_positive_rate = 0;
  o.occlusion_miss_rate = 0;
  return o;
}

TEST(SyntheticWorld, ReproducibleWithTheSameSeedAndDifferentWithAnother) {
  SyntheticWorldOptions o;
  o.frame_count = 30;
  const std::vector<SyntheticFrame> a = SyntheticWorld(o).Generate();
  const std::vector<SyntheticFrame> b = SyntheticWorld(o).Generate();
  o.seed = 2;
  const std::vector<SyntheticFrame> c = SyntheticWorld(o).Generate();
  bool detections_differ = false, truth_differs = false;
  for (int t = 0; t < 30; ++t) {
    EXPECT_TRUE(SameDetections(a[t].detections, b[t].detections)) << t;
    for (size_t p = 0; p < a[t].truth.size(); ++p) {
      EXPECT_EQ(a[t].truth[p].joints, b[t].truth[p].joints);
      truth_differs |= !a[t].truth[p].joints.isApprox(c[t].truth[p].joints);
    }
    detections_differ |= !SameDetections(a[t].detections, c[t].detections);
  }
  EXPECT_TRUE(detections_differ);
  EXPECT_TRUE(truth_differs);
}

TEST(SyntheticWorld, FramesDoNotDependOnGenerationOrder) {
  const SyntheticWorldOptions o;
  const SyntheticWorld world(o);
  const SyntheticFrame late = world.Frame(57);
  const std::vector<SyntheticFrame> all = SyntheticWorld(o).Generate();
  EXPECT_TRUE(SameDetections(late.detections, all[57].detections));
  EXPECT_EQ(late.candidate_person, all[57].candidate_person);
  EXPECT_THROW(world.Frame(o.frame_count), std::out_of_range);
  EXPECT_THROW(world.Truth(-1), std::out_of_range);
}

TEST(SyntheticWorld, OneCamerasDetectionsAreThatViewOfTheWholeFrame) {
  SyntheticWorldOptions o;
  o.camera_count = 6;
  o.person_count = 5;
  const SyntheticWorld world(o);
  for (const int t : {0, 33}) {
    const SyntheticFrame frame = world.Frame(t);
    for (int c = 0; c < o.camera_count; ++c)
      EXPECT_TRUE(SameDetections({world.CameraDetections(t, c)}, {frame.detections[c]})) << t << " " << c;
  }
  EXPECT_THROW(world.CameraDetections(0, 6), std::invalid_argument);
  EXPECT_THROW(world.CameraDetections(o.frame_count, 0), std::out_of_range);
}

TEST(SyntheticWorld, CrowdsBeyondTenWalkAnOuterRing) {
  SyntheticWorldOptions o;
  o.person_count = 16;
  o.frame_count = 10;
  const SyntheticWorld world(o);
  const std::vector<Skeleton3D> truth = world.Truth(0);
  ASSERT_EQ(truth.size(), 16u);
  double farthest = 0;
  for (size_t p = 0; p < truth.size(); ++p) {
    const Eigen::Vector3d pelvis = truth[p].joints.col(body25::kMidHip).head<3>();
    farthest = std::max(farthest, pelvis.head<2>().norm());
    for (size_t q = 0; q < p; ++q)
      EXPECT_GT((pelvis - truth[q].joints.col(body25::kMidHip).head<3>()).norm(), 0.3) << p << " and " << q;
  }
  EXPECT_GT(farthest, 2.0) << "the outer ring reaches beyond the inner two";
  EXPECT_LT(farthest, 3.0) << "inside the 4 m rig";
}

TEST(SyntheticWorld, ShapesIdsAndCameras) {
  const SyntheticWorldOptions o;
  const SyntheticWorld world(o);
  ASSERT_EQ(world.cameras().size(), 5u);
  for (int v = 0; v < 5; ++v) EXPECT_EQ(world.cameras()[v].name(), std::to_string(v));
  ASSERT_EQ(world.people().size(), 3u);
  for (const SyntheticPerson& p : world.people()) {
    EXPECT_GE(p.stature, 1.6);
    EXPECT_LE(p.stature, 1.9);
  }
  const SyntheticFrame f = world.Frame(10);
  EXPECT_EQ(f.index, 10);
  EXPECT_DOUBLE_EQ(f.time, 0.4);
  ASSERT_EQ(f.detections.size(), 5u);
  ASSERT_EQ(f.truth.size(), 3u);
  for (int p = 0; p < 3; ++p) {
    EXPECT_EQ(f.truth[p].id, p);
    ASSERT_EQ(f.truth[p].joints.rows(), 4);
    ASSERT_EQ(f.truth[p].joints.cols(), 25);
    EXPECT_TRUE((f.truth[p].joints.row(3).array() == 1.0).all());
    EXPECT_GT(f.truth[p].joints.row(2).minCoeff(), 0.0);  // above the floor
  }
  for (const ViewDetections& v : f.detections) {
    ASSERT_EQ(v.candidates.size(), 25u);
    ASSERT_EQ(v.pafs.size(), 26u);
    for (int k = 0; k < 26; ++k) {
      const auto [A, B] = Body25Layout().limbs[k];
      EXPECT_EQ(v.pafs[k].rows(), static_cast<Eigen::Index>(v.candidates[A].size()));
      EXPECT_EQ(v.pafs[k].cols(), static_cast<Eigen::Index>(v.candidates[B].size()));
    }
  }
}

TEST(SyntheticWorld, TruthProjectsInsideTheImages) {
  const SyntheticWorld world{SyntheticWorldOptions{}};
  int good_views = 0, views = 0;
  long inside = 0, total = 0;
  for (int t = 0; t < world.frame_count(); ++t) {
    const std::vector<Skeleton3D> truth = world.Truth(t);
    for (const Camera& cam : world.cameras()) {
      int in = 0, n = 0;
      for (const Skeleton3D& s : truth)
        for (int j = 0; j < 25; ++j, ++n) {
          Eigen::Vector2d px;
          in += cam.Project(s.joints.col(j).head<3>(), &px) && cam.InImage(px);
        }
      inside += in;
      total += n;
      good_views += in >= 0.8 * n;
      ++views;
    }
  }
  EXPECT_GT(static_cast<double>(inside) / total, 0.9);
  EXPECT_GT(static_cast<double>(good_views) / views, 0.85);
}

TEST(SyntheticWorld, NoiselessDetectorGivesOneExactCandidatePerVisibleJoint) {
  const SyntheticWorld world(Noiseless());
  const double far = world.options().paf_confusion_distance_px;
  long checked_cross = 0;
  for (int t = 0; t < world.frame_count(); t += 3) {
    const SyntheticFrame f = world.Frame(t);
    for (size_t v = 0; v < world.cameras().size(); ++v) {
      const Camera& cam = world.cameras()[v];
      // owner[j][c] found geometrically, independently of candidate_person.
      std::vector<std::vector<int>> owner(25);
      std::vector<Eigen::Matrix2Xd> truth_px(f.truth.size(), Eigen::Matrix2Xd(2, 25));
      for (size_t p = 0; p < f.truth.size(); ++p)
        for (int j = 0; j < 25; ++j) truth_px[p].col(j).setConstant(1e9);
      for (int j = 0; j < 25; ++j) {
        const auto& cands = f.detections[v].candidates[j];
        owner[j].assign(cands.size(), -1);
        int visible = 0;
        for (size_t p = 0; p < f.truth.size(); ++p) {
          Eigen::Vector2d px;
          if (!cam.Project(f.truth[p].joints.col(j).head<3>(), &px)) continue;
          truth_px[p].col(j) = px;
          if (!cam.InImage(px)) continue;
          ++visible;
          int matches = 0;
          for (size_t c = 0; c < cands.size(); ++c)
            if ((cands[c].pixel - px).norm() < 1e-9) ++matches, owner[j][c] = static_cast<int>(p);
          EXPECT_EQ(matches, 1) << "frame " << t << " view " << v << " person " << p << " joint " << j;
        }
        EXPECT_EQ(static_cast<int>(cands.size()), visible);
        for (size_t c = 0; c < cands.size(); ++c) EXPECT_EQ(owner[j][c], f.candidate_person[v][j][c]);
      }
      for (int k = 0; k < 26; ++k) {
        const auto [A, B] = Body25Layout().limbs[k];
        const Eigen::MatrixXd& paf = f.detections[v].pafs[k];
        for (int a = 0; a < paf.rows(); ++a)
          for (int b = 0; b < paf.cols(); ++b) {
            const int pa = owner[A][a], pb = owner[B][b];
            if (pa == pb) {
              EXPECT_GT(paf(a, b), 0.0);
            } else if ((truth_px[pa].col(A) - truth_px[pb].col(A)).norm() > far &&
                       (truth_px[pa].col(B) - truth_px[pb].col(B)).norm() > far) {
              EXPECT_EQ(paf(a, b), 0.0);
              ++checked_cross;
            }
          }
      }
    }
  }
  EXPECT_GT(checked_cross, 1000);
}

TEST(SyntheticWorld, BoneLengthsAreConstantAndProportional) {
  SyntheticWorldOptions o;
  o.person_count = 5;
  o.frame_count = 200;  // walking, turning, reaching and crossing all happen
  const SyntheticWorld world(o);
  const SkeletonLayout& layout = world.layout();
  const std::vector<Skeleton3D> first = world.Truth(0);
  for (int t = 1; t < o.frame_count; ++t) {
    const std::vector<Skeleton3D> now = world.Truth(t);
    for (size_t p = 0; p < now.size(); ++p)
      for (int j = 0; j < 25; ++j) {
        const int parent = layout.parents[j];
        if (parent < 0) continue;
        const double l0 = (first[p].joints.col(j) - first[p].joints.col(parent)).head<3>().norm();
        const double l = (now[p].joints.col(j) - now[p].joints.col(parent)).head<3>().norm();
        ASSERT_NEAR(l, l0, 1e-9) << "person " << p << " joint " << layout.joint_names[j] << " frame " << t;
      }
  }
  for (size_t p = 0; p < first.size(); ++p) {
    const double H = world.people()[p].stature;
    auto bone = [&](const char* a, const char* b) {
      return (first[p].joints.col(J(a)) - first[p].joints.col(J(b))).head<3>().norm() / H;
    };
    EXPECT_NEAR(bone("RShoulder", "RElbow"), 0.186, 1e-9);
    EXPECT_NEAR(bone("LElbow", "LWrist"), 0.146, 1e-9);
    EXPECT_NEAR(bone("LHip", "LKnee"), 0.245, 1e-9);
    EXPECT_NEAR(bone("RKnee", "RAnkle"), 0.246, 1e-9);
    EXPECT_NEAR(bone("Neck", "MidHip"), 0.830 - 0.530, 1e-9);
    EXPECT_NEAR(bone("Neck", "LShoulder"), std::hypot(0.259 / 2, 0.830 - 0.818), 1e-9);
  }
}

TEST(SyntheticWorld, CrossingPairOverlapsInTwoViewsWithoutColliding) {
  const SyntheticWorld world{SyntheticWorldOptions{}};
  auto best_frame = [](const SyntheticWorld& w, int last_frame, double* distance_3d) {
    int best = 0;
    for (int t = 0; t < last_frame; ++t) {
      const std::vector<Skeleton3D> truth = w.Truth(t);
      const Eigen::Vector3d a = truth[0].joints.col(J("MidHip")).head<3>();
      const Eigen::Vector3d b = truth[1].joints.col(J("MidHip")).head<3>();
      int close = 0;
      for (const Camera& cam : w.cameras()) {
        Eigen::Vector2d pa, pb;
        close += cam.Project(a, &pa) && cam.Project(b, &pb) && (pa - pb).norm() < 50.0;
      }
      if (close > best) best = close, *distance_3d = (a - b).norm();
    }
    return best;
  };
  double d3 = 0;
  EXPECT_GE(best_frame(world, world.frame_count(), &d3), 2);
  EXPECT_GT(d3, 0.2);
  for (int t = 0; t < world.frame_count(); ++t) {
    const std::vector<Skeleton3D> truth = world.Truth(t);
    EXPECT_GT((truth[0].joints.col(J("MidHip")) - truth[1].joints.col(J("MidHip"))).head<3>().norm(), 0.2) << t;
  }
  // Without crossing the pair stays apart in 2D while walking (before they meet at 2.6 s).
  SyntheticWorldOptions o;
  o.crossing = false;
  EXPECT_LT(best_frame(SyntheticWorld(o), 50, &d3), 2);
}

TEST(SyntheticWorld, PairMeetsFaceToFaceAndHandsMeet) {
  const SyntheticWorld world{SyntheticWorldOptions{}};
  bool met = false;
  for (int t = 0; t < world.frame_count(); ++t) {
    const std::vector<Skeleton3D> truth = world.Truth(t);
    const Eigen::Matrix4Xd& a = truth[0].joints;
    const Eigen::Matrix4Xd& b = truth[1].joints;
    const Eigen::Vector3d ab = (b.col(J("MidHip")) - a.col(J("MidHip"))).head<3>();
    if (ab.norm() > 0.6 || (a.col(J("RWrist")) - b.col(J("RWrist"))).head<3>().norm() > 0.1) continue;
    met = true;
    // Facing each other: each nose is ahead of its neck towards the other person.
    const Eigen::Vector3d dir(ab.x(), ab.y(), 0);
    EXPECT_GT((a.col(J("Nose")) - a.col(J("Neck"))).head<3>().dot(dir.normalized()), 0.05);
    EXPECT_LT((b.col(J("Nose")) - b.col(J("Neck"))).head<3>().dot(dir.normalized()), -0.05);
    // The hands meet between the two, at about hand-shake height.
    const Eigen::Vector3d mid = 0.5 * (a.col(J("MidHip")) + b.col(J("MidHip"))).head<3>();
    EXPECT_LT((a.col(J("RWrist")).head<2>() - mid.head<2>()).norm(), 0.3);
    EXPECT_NEAR(a(2, J("RWrist")), 1.05, 0.15);
  }
  EXPECT_TRUE(met);
  SyntheticWorldOptions o;
  o.interaction = false;
  const SyntheticWorld calm(o);
  for (int t = 0; t < calm.frame_count(); ++t) {
    const std::vector<Skeleton3D> truth = calm.Truth(t);
    EXPECT_GT((truth[0].joints.col(J("RWrist")) - truth[1].joints.col(J("RWrist"))).head<3>().norm(), 0.2);
  }
}

TEST(SyntheticWorld, PeopleWalkAtWalkingSpeeds) {
  SyntheticWorldOptions o;
  o.person_count = 4;
  const SyntheticWorld world(o);
  for (int p = 0; p < 4; ++p) {
    int walking = 0;
    for (int t = 1; t < o.frame_count; ++t) {
      const double v = (world.Truth(t)[p].joints.col(J("MidHip")) - world.Truth(t - 1)[p].joints.col(J("MidHip")))
                           .head<2>()
                           .norm() *
                       o.fps;
      EXPECT_LT(v, 1.6) << "person " << p << " frame " << t;
      walking += v > 0.7;
    }
    EXPECT_GT(walking, p < 2 ? 20 : 90) << "person " << p;  // the pair stops to shake hands
  }
}

TEST(SyntheticWorld, ValidateNamesTheBadField) {
  auto expect_rejected = [](const char* field, auto mutate) {
    SyntheticWorldOptions o;
    mutate(o);
    try {
      o.Validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
    EXPECT_THROW(SyntheticWorld world(o), std::invalid_argument) << field;
  };
  EXPECT_NO_THROW(SyntheticWorldOptions{}.Validate());
  expect_rejected("person_count", [](auto& o) { o.person_count = 0; });
  expect_rejected("person_count", [](auto& o) { o.person_count = 17; });
  expect_rejected("camera_count", [](auto& o) { o.camera_count = 0; });
  expect_rejected("frame_count", [](auto& o) { o.frame_count = 0; });
  expect_rejected("fps", [](auto& o) { o.fps = 0; });
  expect_rejected("fps", [](auto& o) { o.fps = std::nan(""); });
  expect_rejected("rig_radius", [](auto& o) { o.rig_radius = 2.0; });
  expect_rejected("camera_height", [](auto& o) { o.camera_height = -1; });
  expect_rejected("image_width", [](auto& o) { o.image_width = 0; });
  expect_rejected("image_height", [](auto& o) { o.image_height = -5; });
  expect_rejected("focal_px", [](auto& o) { o.focal_px = 0; });
  expect_rejected("lens_k1", [](auto& o) { o.lens_k1 = 0.9; });
  expect_rejected("pixel_noise_sigma", [](auto& o) { o.pixel_noise_sigma = -1; });
  expect_rejected("miss_rate", [](auto& o) { o.miss_rate = 1.5; });
  expect_rejected("false_positive_rate", [](auto& o) { o.false_positive_rate = -0.1; });
  expect_rejected("paf_confusion_distance_px", [](auto& o) { o.paf_confusion_distance_px = -1; });
  expect_rejected("occlusion_radius_px", [](auto& o) { o.occlusion_radius_px = -1; });
  expect_rejected("occlusion_miss_rate", [](auto& o) { o.occlusion_miss_rate = 2; });
  expect_rejected("left_right_flip_rate", [](auto& o) { o.left_right_flip_rate = -0.5; });
}

TEST(SyntheticWorld, OtherRigsAndPersonCountsWork) {
  for (int cams : {1, 2, 4, 8})
    for (int people : {1, 2, 10}) {
      SyntheticWorldOptions o;
      o.camera_count = cams;
      o.person_count = people;
      o.frame_count = 20;
      o.lens_k1 = cams == 4 ? -0.05 : 0.0;
      const SyntheticWorld world(o);
      const SyntheticFrame f = world.Frame(19);
      EXPECT_EQ(f.detections.size(), static_cast<size_t>(cams));
      EXPECT_EQ(f.truth.size(), static_cast<size_t>(people));
      EXPECT_EQ(world.crossing_views().first >= 0, cams >= 2);
    }
}

TEST(SyntheticWorld, GeneratesQuickly) {
  const auto start = std::chrono::steady_clock::now();
  const SyntheticWorld world{SyntheticWorldOptions{}};  // 100 frames x 5 cameras x 3 people
  const std::vector<SyntheticFrame> frames = world.Generate();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(frames.size(), 100u);
#ifdef NDEBUG
  EXPECT_LT(ms, 100.0);
#else
  EXPECT_LT(ms, 2000.0);  // unoptimised builds
#endif
  std::printf("synthetic world: 100 frames x 5 views x 3 people in %.1f ms\n", ms);
}

}  // namespace
}  // namespace tcap
