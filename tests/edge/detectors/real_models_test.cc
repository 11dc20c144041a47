// The network backends on the real photos @vladmandic/human ships (assets/*.jpg), with the
// models tcap models import wrote. Skipped, saying why, when either folder is absent.
// Overlays go to the test's temp dir (printed) for a person to look at.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/body_model/builtin_model.h"
#include "edge/bootstrap/part_scores.h"
#include "edge/detectors/hand_landmark_keypoints.h"
#include "edge/detectors/hand_landmark_regressor.h"
#include "edge/detectors/movenet_body_detector.h"
#include "edge/detectors/palm_hand_detector.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

// TCAP_MODEL_DIR overrides the model folder of a default build.
std::string ModelDir() {
  const char* env = std::getenv("TCAP_MODEL_DIR");
  return env ? env : (fs::path(TCAP_SOURCE_DIR) / "build/models").string();
}
fs::path Assets() { return fs::path(TCAP_SOURCE_DIR) / "build/npm/node_modules/@vladmandic/human/assets"; }

#define SKIP_WITHOUT_MODELS()                                                                            \
  do {                                                                                                   \
    if (!fs::is_directory(ModelDir())) GTEST_SKIP() << ModelDir() << " absent: run tcap models import";  \
    if (!fs::is_directory(Assets())) GTEST_SKIP() << Assets() << " absent: run scripts/fetch_models.sh"; \
  } while (0)

fs::path OutputDir() {
  const fs::path dir = fs::path(testing::TempDir()) / "tcap_detectors";
  fs::create_directories(dir);
  return dir;
}

void Save(const cv::Mat& overlay, const std::string& name) {
  const fs::path path = OutputDir() / name;
  cv::imwrite(path.string(), overlay);
  std::cout << "overlay: " << path.string() << "\n";
}

void DrawPerson(cv::Mat* img, const MoveNetPerson& p, const cv::Scalar& color) {
  cv::rectangle(*img, cv::Point2d(p.box(0), p.box(1)), cv::Point2d(p.box(2), p.box(3)), color, 2);
  for (const auto& [a, b] : Coco17Layout().limbs) {
    if (p.keypoints(2, a) < 0.2 || p.keypoints(2, b) < 0.2) continue;
    cv::line(*img, cv::Point2d(p.keypoints(0, a), p.keypoints(1, a)), cv::Point2d(p.keypoints(0, b), p.keypoints(1, b)),
             color, 2);
  }
  for (int k = 0; k < 17; ++k) {
    if (p.keypoints(2, k) >= 0.2)
      cv::circle(*img, cv::Point2d(p.keypoints(0, k), p.keypoints(1, k)), 3, cv::Scalar(0, 0, 255), cv::FILLED);
  }
}

cv::Scalar Colour(int i) {
  static const cv::Scalar colours[] = {{255, 128, 0}, {0, 200, 0},   {255, 0, 255},
                                       {0, 200, 255}, {255, 255, 0}, {128, 0, 255}};
  return colours[i % 6];
}

// samples.jpg is a strip of eight thumbnails above a group photo (rows 196 on).
const cv::Rect kGroupPhoto(0, 196, 1280, 962);
const cv::Rect kThreePeople(1130, 0, 142, 159);  // thumbnail 8

cv::Mat Sample(const cv::Rect& part) {
  const cv::Mat image = cv::imread((Assets() / "samples.jpg").string());
  return image.empty() ? image : image(part).clone();
}

BodyDetections DetectBodies(const cv::Mat& image, const std::string& model) {
  MoveNetBodyOptions o;
  o.model_dir = ModelDir();
  o.model = model;
  return MoveNetBodyDetector(o).Detect(image);
}

// Every keypoint the detector is confident of lies in its person's box, grown by 20%.
void ExpectKeypointsInBoxes(const BodyDetections& found) {
  for (const MoveNetPerson& p : found.people) {
    const Eigen::Vector2d size = p.box.tail<2>() - p.box.head<2>();
    EXPECT_GT(size.minCoeff(), 0);
    for (int k = 0; k < 17; ++k) {
      if (p.keypoints(2, k) < 0.3) continue;
      const Eigen::Vector2d q = p.keypoints.col(k).head<2>();
      EXPECT_TRUE(((q - p.box.head<2>()).array() >= -0.2 * size.array()).all() &&
                  ((p.box.tail<2>() - q).array() >= -0.2 * size.array()).all())
          << "keypoint " << k << " at " << q.transpose() << " outside box " << p.box.transpose();
    }
  }
  EXPECT_FALSE(DetectionsShapeError(found.detections, Coco17Layout()).has_value());
}

TEST(RealModels, MoveNetFindsThePeopleOfTheGroupPhoto) {
  SKIP_WITHOUT_MODELS();
  const cv::Mat image = Sample(kGroupPhoto);
  ASSERT_FALSE(image.empty());
  // About twelve people stand in the photo; MoveNet reports six at most. The 256 input
  // letterboxes the 1280 px photo to 256 px, so fewer are found than at 384 x 640.
  for (const auto& [model, at_least] : {std::pair<std::string, size_t>{"movenet-multipose-256", 2},
                                        std::pair<std::string, size_t>{"movenet-multipose-384x640", 4}}) {
    const BodyDetections found = DetectBodies(image, model);
    cv::Mat overlay = image.clone();
    for (size_t i = 0; i < found.people.size(); ++i) DrawPerson(&overlay, found.people[i], Colour(static_cast<int>(i)));
    Save(overlay, model + "_group.png");
    EXPECT_GE(found.people.size(), at_least) << model;
    EXPECT_LE(found.people.size(), 6u) << model;
    ExpectKeypointsInBoxes(found);
  }
}

TEST(RealModels, MoveNetCountsThreePeople) {
  SKIP_WITHOUT_MODELS();
  const cv::Mat image = Sample(kThreePeople);
  const BodyDetections found = DetectBodies(image, "movenet-multipose-256");
  cv::Mat overlay;
  cv::resize(image, overlay, cv::Size(), 4, 4, cv::INTER_NEAREST);
  for (size_t i = 0; i < found.people.size(); ++i) {
    MoveNetPerson big = found.people[i];
    big.keypoints.topRows<2>() *= 4;
    big.box *= 4;
    DrawPerson(&overlay, big, Colour(static_cast<int>(i)));
  }
  Save(overlay, "movenet_three_people.png");
  EXPECT_EQ(found.people.size(), 3u);
  ExpectKeypointsInBoxes(found);
}

// A hand RoI as RoI_alpha would give it, from the 2D body alone: a square centred 0.35
// forearms beyond the wrist, 1.2 forearms wide (at least 40 px).
PixelBox HandRoi(const MoveNetPerson& p, bool left) {
  const Eigen::Vector2d elbow = p.keypoints.col(left ? 7 : 8).head<2>(),
                        wrist = p.keypoints.col(left ? 9 : 10).head<2>();
  const Eigen::Vector2d centre = wrist + 0.35 * (wrist - elbow);
  const double side = std::max(40.0, 1.2 * (wrist - elbow).norm());
  return {centre.x() - side / 2, centre.y() - side / 2, side, side};
}

void DrawBox(cv::Mat* img, const PixelBox& b, const cv::Scalar& c) {
  cv::rectangle(*img, cv::Point2d(b.x, b.y), cv::Point2d(b.x + b.width, b.y + b.height), c, 1);
}

// How well the fitted hand's shape, seen along the camera's z axis and scaled, matches the
// 2D keypoints (Eq. 2's zeta with an orthographic camera): checks that the world landmarks
// have the image's axes and that the fit follows them.
double OrthographicAgreement(const HandRegression& r, bool left, const Eigen::Matrix3Xd& keypoints, double diag) {
  const BodyModel& model = BuiltinBodyModel();
  BodyModelParams params;
  params.pose.col(0) = r.orientation;
  params.SetJoints(left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint, r.pose);
  const Eigen::Matrix3Xd p = model.Points(params, left ? model.keypoints().left_hand : model.keypoints().right_hand);
  const Eigen::Matrix2Xd shape = (p.colwise() - p.col(0)).topRows<2>();
  const Eigen::Matrix2Xd seen = keypoints.topRows<2>().colwise() - keypoints.col(0).head<2>();
  const double s = (shape.array() * seen.array()).sum() / shape.squaredNorm();  // least-squares scale
  const Eigen::Matrix2Xd projected = (s * shape).colwise() + keypoints.col(0).head<2>();
  return CrossModalityScore(projected, keypoints, diag);
}

TEST(RealModels, PalmDetectorAndHandBackendsOnTheGroupPhoto) {
  SKIP_WITHOUT_MODELS();
  const cv::Mat image = Sample(kGroupPhoto);
  const BodyDetections bodies = DetectBodies(image, "movenet-multipose-384x640");
  ASSERT_GE(bodies.people.size(), 3u);

  PalmDetectorOptions palm_options;
  palm_options.model_dir = ModelDir();
  PalmHandDetector palms(palm_options);
  HandLandmarkOptions full_options, lite_options;
  full_options.model_dir = lite_options.model_dir = ModelDir();
  lite_options.model = "handlandmark-lite";
  HandLandmarkNetwork full(full_options), lite(lite_options);
  HandLandmarkKeypointDetector keypoints(full);
  HandLandmarkPoseRegressor regressor(lite, BuiltinBodyModel());

  const ViewFrame frame{0, 0, &image};
  cv::Mat overlay = image.clone();
  int boxes_found = 0, hands = 0;
  for (size_t i = 0; i < bodies.people.size(); ++i) {
    const MoveNetPerson& person = bodies.people[i];
    DrawPerson(&overlay, person, Colour(static_cast<int>(i)));
    for (const bool left : {true, false}) {
      if (person.keypoints(2, left ? 9 : 10) < 0.2) continue;
      const PixelBox roi = HandRoi(person, left);
      DrawBox(&overlay, roi, cv::Scalar(255, 255, 255));
      for (const DetectedBox& box : palms.Detect(frame, roi)) {
        ++boxes_found;
        DrawBox(&overlay, box.box, cv::Scalar(0, 255, 255));
        const Eigen::Matrix3Xd kp = keypoints.Detect(frame, box.box);
        const HandLandmarks lm = full.Run(frame, box.box);  // cached: no second forward pass
        std::cout << (left ? "left" : "right") << " wrist RoI of person " << i << ": palm " << box.score
                  << ", hand score " << lm.score << ", right-hand probability " << lm.right_hand << "\n";
        if (kp(2, 0) <= 0) continue;
        ++hands;
        // Keypoints lie in the (possibly turned) square the landmark network saw.
        const double half_diagonal =
            std::max(box.box.width, box.box.height) * full_options.crop_margin / std::sqrt(2.0);
        const Eigen::Vector2d centre(box.box.x + box.box.width / 2, box.box.y + box.box.height / 2);
        for (int k = 0; k < 21; ++k) {
          EXPECT_LE((kp.col(k).head<2>() - centre).norm(), half_diagonal + 1) << k;
          cv::circle(overlay, cv::Point2d(kp(0, k), kp(1, k)), 2, cv::Scalar(0, 0, 255), cv::FILLED);
        }
        EXPECT_GT(kp(2, 0), 0.5);
        const BodyPart side = left ? BodyPart::kLeftHand : BodyPart::kRightHand;
        const HandRegression r = regressor.Regress(frame, box.box, side);
        if (r.orientation.isZero()) continue;  // the regressor saw another hand than `side`
        const double agreement = OrthographicAgreement(r, left, kp, box.box.Diagonal());
        std::cout << "  fitted hand vs keypoints (orthographic zeta): " << agreement << "\n";
        EXPECT_GT(agreement, 0.6);
      }
    }
  }
  Save(overlay, "hands_group.png");
  EXPECT_GE(boxes_found, 4);
  EXPECT_GE(hands, 2);
  EXPECT_LE(full.forward_count(), 2 * boxes_found) << "the keypoint detector and Run() share each crop's passes";
}

}  // namespace
}  // namespace tcap
