#include "edge/detectors/dlib_face_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "tests/support/error_message.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

const std::string kAssets = std::string(TCAP_SOURCE_DIR) + "/build/npm/node_modules/@vladmandic/human/assets";

/// A face in a real photo: the RoI handed to the detector (the head's RoI_alpha would be
/// like it) and the region the face covers, hairline to chin and ear to ear, both read off
/// the photo by eye on a 10 px grid (so good to a few pixels).
struct KnownFace {
  PixelBox roi;
  PixelBox face;
};

// screenshot-facedetect.jpg (800 x 718): the row of five face tiles at the bottom.
const std::vector<KnownFace> kScreenshotFaces = {
    {{8, 345, 150, 152}, {25, 348, 102, 110}},    // man
    {{165, 345, 150, 152}, {188, 360, 108, 120}}, // dark hair
    {{322, 345, 150, 152}, {338, 352, 120, 136}}, // blonde, tilted
    {{479, 345, 150, 152}, {495, 348, 107, 132}}, // red hair
    {{636, 345, 155, 152}, {652, 355, 100, 130}}, // grey scale
};
// samples.jpg (1280 x 1158): two small faces (about 40 px) in the thumbnail row at the top.
const std::vector<KnownFace> kSampleFaces = {
    {{204, 0, 60, 60}, {206, 18, 50, 54}},  // blonde woman, second thumbnail, turned to her left
    {{422, 0, 60, 60}, {426, 10, 44, 52}},  // man eating, third thumbnail
};

cv::Mat ReadAsset(const std::string& name) {
  const cv::Mat image = cv::imread(kAssets + "/" + name);
  EXPECT_FALSE(image.empty()) << "cannot read " << kAssets << "/" << name;
  return image;
}

double MeanRow(const Eigen::Matrix3Xd& lm, int row, int first, int last) {
  return lm.row(row).segment(first, last - first + 1).mean();
}

/// iBUG 300-W layout on an upright face: brows above eyes above nose tip above mouth above
/// chin; the subject's right (jaw 0, eye 36-41, mouth corner 48) on the image's left.
void ExpectIbugLayout(const Eigen::Matrix3Xd& lm, const std::string& what) {
  SCOPED_TRACE(what);
  const double brows = MeanRow(lm, 1, 17, 26), eyes = MeanRow(lm, 1, 36, 47), nose = lm(1, 30),
               mouth = MeanRow(lm, 1, 48, 67), chin = lm(1, 8);
  EXPECT_LT(brows, eyes);
  EXPECT_LT(eyes, nose);
  EXPECT_LT(nose, mouth);
  EXPECT_LT(mouth, chin);
  EXPECT_LT(MeanRow(lm, 0, 36, 41), MeanRow(lm, 0, 42, 47));  // right eye, left eye
  EXPECT_LT(lm(0, 0), lm(0, 16));                              // jaw ends
  EXPECT_LT(lm(0, 48), lm(0, 54));                             // mouth corners
  EXPECT_LT(MeanRow(lm, 0, 36, 41), lm(0, 30));                // nose between the eyes
  EXPECT_LT(lm(0, 30), MeanRow(lm, 0, 42, 47));
}

/// Every landmark inside the face region, give or take the 5% that reading it by eye misses.
void ExpectInside(const Eigen::Matrix3Xd& lm, const PixelBox& face, const std::string& what) {
  const double slack = 0.05 * std::max(face.width, face.height);
  for (int k = 0; k < lm.cols(); ++k) {
    EXPECT_TRUE(lm(0, k) >= face.x - slack && lm(0, k) <= face.x + face.width + slack && lm(1, k) >= face.y - slack &&
                lm(1, k) <= face.y + face.height + slack)
        << what << ": landmark " << k << " at (" << lm(0, k) << ", " << lm(1, k) << ") outside the face";
  }
}

/// Runs the detector on every known face of `photo`; checks what it finds; returns ms per face.
std::vector<double> CheckFaces(DlibFaceLandmarkDetector& detector, const std::string& photo,
                               const std::vector<KnownFace>& faces, double expected_confidence) {
  const cv::Mat image = ReadAsset(photo);
  std::vector<double> ms;
  for (size_t i = 0; i < faces.size(); ++i) {
    const std::string what = photo + " face " + std::to_string(i);
    const auto start = std::chrono::steady_clock::now();
    const std::optional<FaceDetection> found = detector.Detect(ViewFrame{0, 0, &image}, faces[i].roi);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (!found) {
      ADD_FAILURE() << what << ": no face";
      continue;
    }
    if (found->landmarks.rows() != 3 || found->landmarks.cols() != 68) {
      ADD_FAILURE() << what << ": landmarks are " << found->landmarks.rows() << " x " << found->landmarks.cols();
      continue;
    }
    EXPECT_TRUE((found->landmarks.row(2).array() == expected_confidence).all()) << what;
    ExpectInside(found->landmarks, faces[i].face, what);
    ExpectIbugLayout(found->landmarks, what);
    // The box is the landmarks' extent.
    EXPECT_NEAR(found->box.x, found->landmarks.row(0).minCoeff(), 1e-9) << what;
    EXPECT_NEAR(found->box.y + found->box.height, found->landmarks.row(1).maxCoeff(), 1e-9) << what;
  }
  return ms;
}

bool HaveAssets() { return std::filesystem::exists(kAssets + "/screenshot-facedetect.jpg"); }

#define SKIP_WITHOUT_ASSETS()                                                                              \
  if (!HaveAssets()) GTEST_SKIP() << "no sample photos at " << kAssets << ": run scripts/fetch_models.sh"

TEST(DlibFaceLandmarkDetector, FindsTheFacesOfRealPhotosInIbugLayout) {
  SKIP_WITHOUT_ASSETS();
  DlibFaceLandmarkDetector detector;
  const DlibFaceOptions& o = detector.options();
  std::vector<double> ms = CheckFaces(detector, "screenshot-facedetect.jpg", kScreenshotFaces, o.hog_confidence);
  const std::vector<double> small = CheckFaces(detector, "samples.jpg", kSampleFaces, o.hog_confidence);
  ms.insert(ms.end(), small.begin(), small.end());
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  std::cout << "[ dlib face ] HOG + 68 landmarks, hog_roi_px " << o.hog_roi_px << ": median " << ms[ms.size() / 2]
            << " ms per face over " << ms.size() << " faces\n";
}

TEST(DlibFaceLandmarkDetector, FallsBackToTheRoiWithLowerConfidenceWhereHogFindsNothing) {
  SKIP_WITHOUT_ASSETS();
  DlibFaceOptions options;
  options.hog_threshold = 100;  // no HOG window scores this high: every face comes from the fallback box
  DlibFaceLandmarkDetector fallback(options);
  CheckFaces(fallback, "screenshot-facedetect.jpg", kScreenshotFaces, options.fallback_confidence);

  options.fallback_to_roi = false;
  DlibFaceLandmarkDetector strict(options);
  const cv::Mat image = ReadAsset("screenshot-facedetect.jpg");
  EXPECT_FALSE(strict.Detect(ViewFrame{0, 0, &image}, kScreenshotFaces[0].roi).has_value());
}

TEST(DlibFaceLandmarkDetector, TracksHogFacesIntoTheNextFrameWithoutHog) {
  SKIP_WITHOUT_ASSETS();
  const cv::Mat image = ReadAsset("screenshot-facedetect.jpg");
  DlibFaceLandmarkDetector tracking, untracked([] {
    DlibFaceOptions o;
    o.track = false;
    return o;
  }());
  for (size_t i = 0; i < kScreenshotFaces.size(); ++i) {
    const KnownFace& known = kScreenshotFaces[i];
    const int view = static_cast<int>(i);  // one view per face: tracks do not mix
    const std::optional<FaceDetection> first = tracking.Detect(ViewFrame{0, view, &image}, known.roi);
    ASSERT_TRUE(first.has_value());
    const int hog_before = tracking.hog_runs();
    // The next frame (the same image): the box comes from the landmarks, HOG does not run,
    // and the landmarks stay where HOG's box put them (the predictor sees about the same box).
    const std::optional<FaceDetection> second = tracking.Detect(ViewFrame{1, view, &image}, known.roi);
    ASSERT_TRUE(second.has_value());
    EXPECT_EQ(tracking.hog_runs(), hog_before) << "face " << i;
    EXPECT_EQ(tracking.tracked_faces(), static_cast<int>(i) + 1);
    const double mean_shift = (second->landmarks.topRows(2) - first->landmarks.topRows(2)).colwise().norm().mean();
    EXPECT_LT(mean_shift, 0.03 * first->box.Diagonal()) << "face " << i;
    EXPECT_TRUE((second->landmarks.row(2).array() == tracking.options().hog_confidence).all());
    ExpectInside(second->landmarks, known.face, "tracked face " + std::to_string(i));
    // After a skipped frame nothing is tracked: HOG again.
    tracking.Detect(ViewFrame{3, view, &image}, known.roi);
    EXPECT_EQ(tracking.hog_runs(), hog_before + 1) << "face " << i;
    // Without tracking, HOG every frame.
    untracked.Detect(ViewFrame{0, view, &image}, known.roi);
    untracked.Detect(ViewFrame{1, view, &image}, known.roi);
  }
  EXPECT_EQ(untracked.tracked_faces(), 0);
  EXPECT_EQ(untracked.hog_runs(), 2 * static_cast<int>(kScreenshotFaces.size()));
}

TEST(DlibFaceLandmarkDetector, ARoiWithoutAFaceIsSearchedEveryHogSearchInterval) {
  SKIP_WITHOUT_ASSETS();
  const cv::Mat image = ReadAsset("screenshot-facedetect.jpg");
  DlibFaceOptions options;
  options.hog_search_interval = 3;
  DlibFaceLandmarkDetector detector(options);
  const PixelBox no_face{300, 60, 150, 150};  // the screenshot's menu text
  std::vector<int> hog_per_frame;
  for (int frame = 0; frame < 7; ++frame) {
    const int before = detector.hog_runs();
    const std::optional<FaceDetection> found = detector.Detect(ViewFrame{frame, 0, &image}, no_face);
    ASSERT_TRUE(found.has_value()) << "the fallback box answers every frame";
    EXPECT_TRUE((found->landmarks.row(2).array() <= options.fallback_confidence).all());
    hog_per_frame.push_back(detector.hog_runs() - before);
  }
  EXPECT_EQ(hog_per_frame, (std::vector<int>{1, 0, 0, 1, 0, 0, 1}));
  EXPECT_EQ(detector.tracked_faces(), 0) << "fallback faces are not tracked";
}

TEST(DlibFaceLandmarkDetector, GrayscaleImagesWorkAndRoisOffTheImageFindNothing) {
  SKIP_WITHOUT_ASSETS();
  DlibFaceLandmarkDetector detector;
  cv::Mat gray = cv::imread(kAssets + "/screenshot-facedetect.jpg", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(gray.empty());
  const std::optional<FaceDetection> face = detector.Detect(ViewFrame{0, 0, &gray}, kScreenshotFaces[1].roi);
  ASSERT_TRUE(face.has_value());
  ExpectInside(face->landmarks, kScreenshotFaces[1].face, "grayscale");
  EXPECT_FALSE(detector.Detect(ViewFrame{0, 0, &gray}, PixelBox{2000, 2000, 100, 100}).has_value());
  EXPECT_FALSE(detector.Detect(ViewFrame{0, 0, &gray}, PixelBox{10, 10, 0, 50}).has_value());
}

TEST(DlibFaceLandmarkDetector, ImagesItCannotReadAreRejected) {
  DlibFaceLandmarkDetector detector;
  EXPECT_THAT(testing::ErrorMessage<std::invalid_argument>([&] { detector.Detect(ViewFrame{3, 1, nullptr}, {0, 0, 9, 9}); }),
              ::testing::HasSubstr("view 1 frame 3"));
  const cv::Mat floats(50, 50, CV_32FC3, cv::Scalar::all(0));
  EXPECT_THROW(detector.Detect(ViewFrame{0, 0, &floats}, {0, 0, 9, 9}), std::invalid_argument);
}

TEST(DlibFaceLandmarkDetector, MissingOrCorruptModelsNameTheFileAndTheFix) {
  testing_io::ScratchDir dir;
  DlibFaceOptions options;
  options.predictor_path = dir.Path("absent.dat");
  std::string message = testing::ErrorMessage<std::runtime_error>([&] { DlibFaceLandmarkDetector d(options); });
  EXPECT_THAT(message, ::testing::HasSubstr(options.predictor_path));
  EXPECT_THAT(message, ::testing::HasSubstr("apt-get install libdlib-data"));

  options.predictor_path = dir.Write("garbage.dat", "this is not a shape predictor");
  message = testing::ErrorMessage<std::runtime_error>([&] { DlibFaceLandmarkDetector d(options); });
  EXPECT_THAT(message, ::testing::HasSubstr(options.predictor_path));
  EXPECT_THAT(message, ::testing::HasSubstr("corrupt"));

  // The real model cut short, as an interrupted download leaves it.
  std::ifstream real(DlibFaceOptions{}.predictor_path, std::ios::binary);
  ASSERT_TRUE(real) << "libdlib-data is not installed";
  std::string head(1 << 20, '\0');
  real.read(head.data(), static_cast<std::streamsize>(head.size()));
  options.predictor_path = dir.Write("truncated.dat", head);
  message = testing::ErrorMessage<std::runtime_error>([&] { DlibFaceLandmarkDetector d(options); });
  EXPECT_THAT(message, ::testing::HasSubstr(options.predictor_path));
}

TEST(DlibFaceOptions, ValidateNamesTheField) {
  const auto message = [](auto change) {
    DlibFaceOptions o;
    change(o);
    return testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); });
  };
  EXPECT_NO_THROW(DlibFaceOptions{}.Validate());
  EXPECT_THAT(message([](DlibFaceOptions& o) { o.predictor_path.clear(); }), ::testing::HasSubstr("predictor_path"));
  EXPECT_THAT(message([](DlibFaceOptions& o) { o.roi_margin = -0.1; }), ::testing::HasSubstr("roi_margin"));
  EXPECT_THAT(message([](DlibFaceOptions& o) { o.hog_roi_px = 10; }), ::testing::HasSubstr("hog_roi_px"));
  EXPECT_THAT(message([](DlibFaceOptions& o) { o.fallback_box_scale = 0; }), ::testing::HasSubstr("fallback_box_scale"));
  EXPECT_THAT(message([](DlibFaceOptions& o) { o.hog_confidence = 1.5; }), ::testing::HasSubstr("hog_confidence"));
  EXPECT_THAT(message([](DlibFaceOptions& o) { o.fallback_confidence = 0; }), ::testing::HasSubstr("fallback_confidence"));
}

}  // namespace
}  // namespace tcap
