// tcap detect on a real photo (skipped without the imported models or the npm photos):
// the overlay and JSON are written, and bad input is reported naming the path.
#include "orchestration/cli/detect_command.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "orchestration/bench/bench_detectors.h"
#include "tests/edge/detectors/real_assets.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

fs::path OutputDir() {
  const fs::path dir = fs::path(::testing::TempDir()) / "tcap_detect";
  fs::create_directories(dir);
  return dir;
}

TEST(DetectCommand, WritesTheOverlayAndJsonOfTwoPeople) {
  TCAP_SKIP_WITHOUT_REAL_MODELS();
  const fs::path photo = OutputDir() / "two_people.png";
  ASSERT_TRUE(cv::imwrite(photo.string(), TwoPersonCrop(testing::Assets().string())));
  DetectArgs args;
  args.image = photo.string();
  args.out = (OutputDir() / "two_people_overlay.png").string();
  args.json = (OutputDir() / "two_people.json").string();
  args.models = testing::ModelDir();
  std::ostringstream out, err;
  ASSERT_EQ(RunDetect(args, out, err), 0) << err.str();
  std::cout << out.str();
  EXPECT_NE(out.str().find("2 people"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("person 1:"), std::string::npos);
  EXPECT_NE(out.str().find("ms: body"), std::string::npos);

  const cv::Mat overlay = cv::imread(args.out), original = cv::imread(args.image);
  ASSERT_FALSE(overlay.empty());
  EXPECT_EQ(overlay.size(), original.size());
  EXPECT_GT(cv::norm(overlay, original, cv::NORM_L1), 0) << "something is drawn";

  std::ifstream in(args.json);
  const nlohmann::json json = nlohmann::json::parse(in);
  ASSERT_EQ(json["people"].size(), 2u);
  for (const nlohmann::json& person : json["people"]) {
    EXPECT_EQ(person["keypoints"].size(), 17u);
    ASSERT_FALSE(person["face"].is_null());
    EXPECT_EQ(person["face"]["landmarks"].size(), 68u);
    for (const nlohmann::json& hand : person["hands"]) {
      EXPECT_EQ(hand["keypoints"].size(), 21u);
      EXPECT_EQ(hand["pose"].size(), 45u);
      EXPECT_TRUE(hand["side"] == "left_hand" || hand["side"] == "right_hand") << hand["side"];
    }
  }
  EXPECT_GT(json["timings_ms"]["total"].get<double>(), 0);
}

TEST(DetectCommand, MissingImageOrModelFolderIsNamed) {
  DetectArgs args;
  args.image = (OutputDir() / "no_such_photo.jpg").string();
  args.out = (OutputDir() / "unused.png").string();
  std::ostringstream out, err;
  EXPECT_EQ(RunDetect(args, out, err), 2);
  EXPECT_NE(err.str().find(args.image), std::string::npos) << err.str();

  const fs::path photo = OutputDir() / "grey.png";
  ASSERT_TRUE(cv::imwrite(photo.string(), cv::Mat(64, 64, CV_8UC3, cv::Scalar::all(128))));
  args.image = photo.string();
  args.models = (OutputDir() / "no_models_here").string();
  err.str("");
  EXPECT_EQ(RunDetect(args, out, err), 2);
  EXPECT_NE(err.str().find(args.models), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("scripts/fetch_models.sh"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("tcap models import"), std::string::npos) << err.str();
  EXPECT_FALSE(fs::exists(args.out));

  const fs::path corrupt = OutputDir() / "corrupt.jpg";
  std::ofstream(corrupt) << "not a jpeg";
  args.image = corrupt.string();
  err.str("");
  EXPECT_EQ(RunDetect(args, out, err), 2);
  EXPECT_NE(err.str().find(corrupt.string()), std::string::npos) << err.str();
}

TEST(BenchDetectors, MissingPhotosAreNamed) {
  BenchDetectorsArgs args;
  args.assets = (OutputDir() / "no_assets").string();
  std::ostringstream out, err;
  EXPECT_EQ(RunBenchDetectors(args, out, err), 2);
  EXPECT_NE(err.str().find(args.assets), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("fetch_models.sh"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace tcap
