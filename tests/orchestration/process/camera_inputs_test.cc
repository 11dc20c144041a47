// Which input feeds which camera: by name from a folder, or in rig order from a list;
// a camera without an input is an error naming it.
#include "orchestration/process/camera_inputs.h"

#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/error_message.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using ::testing::HasSubstr;

Camera Named(const std::string& name) {
  Eigen::Matrix<double, 3, 4> pose = Eigen::Matrix<double, 3, 4>::Zero();
  pose.leftCols<3>().setIdentity();
  pose(2, 3) = 3;
  return Camera(name, Eigen::Vector3d(500, 500, 1).asDiagonal(), pose, 640, 480);
}

void Touch(const std::string& path) { std::ofstream(path) << "x"; }

TEST(MatchKey, IgnoresCaseSeparatorsAndLeadingZeros) {
  EXPECT_EQ(MatchKey("Cam_01"), "cam1");
  EXPECT_EQ(MatchKey("cam1"), "cam1");
  EXPECT_EQ(MatchKey("cam10"), "cam10");
  EXPECT_EQ(MatchKey("c0"), "c0");
  EXPECT_NE(MatchKey("cam01"), MatchKey("cam10"));
}

TEST(MatchCameraInputs, AFolderIsMatchedByNameWhateverItsOrder) {
  testing_io::ScratchDir dir;
  Touch(dir.Path("cam_02.mp4"));
  Touch(dir.Path("cam01.MOV"));
  Touch(dir.Path("notes.txt"));  // not a video: ignored
  std::filesystem::create_directories(dir.Path("cam03"));  // an image folder
  std::ostringstream log;
  const auto inputs = MatchCameraInputs({Named("cam01"), Named("cam02"), Named("cam03")}, {dir.Path("")}, {0, 4, 0}, log);
  ASSERT_EQ(inputs.size(), 3u);
  EXPECT_THAT(inputs[0].path, HasSubstr("cam01.MOV"));
  EXPECT_EQ(inputs[0].kind, "video");
  EXPECT_THAT(inputs[1].path, HasSubstr("cam_02.mp4"));
  EXPECT_EQ(inputs[1].offset, 4);
  EXPECT_EQ(inputs[2].kind, "images");
  EXPECT_THAT(log.str(), HasSubstr("cam02 <- "));
  EXPECT_THAT(log.str(), HasSubstr("(from frame 4)"));
}

TEST(MatchCameraInputs, ACameraWithoutAnInputIsNamedWithWhatTheFolderHolds) {
  testing_io::ScratchDir dir;
  Touch(dir.Path("cam01.mp4"));
  Touch(dir.Path("left.mp4"));
  std::ostringstream log;
  const std::string message = testing::ErrorMessage<std::runtime_error>(
      [&] { MatchCameraInputs({Named("cam01"), Named("cam02")}, {dir.Path("")}, {}, log); });
  EXPECT_THAT(message, HasSubstr("camera cam02 has no input"));
  EXPECT_THAT(message, HasSubstr("left.mp4"));
}

TEST(MatchCameraInputs, AListIsTakenInRigOrderAndMustHaveOnePerCamera) {
  testing_io::ScratchDir dir;
  Touch(dir.Path("b.mp4"));
  Touch(dir.Path("a.mp4"));
  std::ostringstream log;
  const auto inputs = MatchCameraInputs({Named("x"), Named("y")}, {dir.Path("b.mp4"), dir.Path("a.mp4")}, {}, log);
  EXPECT_THAT(inputs[0].path, HasSubstr("b.mp4"));
  EXPECT_THAT(inputs[1].path, HasSubstr("a.mp4"));
  EXPECT_THROW(MatchCameraInputs({Named("x"), Named("y")}, {dir.Path("b.mp4")}, {}, log), std::runtime_error);
  EXPECT_THROW(MatchCameraInputs({Named("x"), Named("y")}, {dir.Path("b.mp4"), dir.Path("gone.mp4")}, {}, log),
               std::runtime_error);
  EXPECT_THAT(testing::ErrorMessage<std::runtime_error>(
                  [&] { MatchCameraInputs({Named("x"), Named("y")}, {dir.Path("a.mp4"), dir.Path("b.mp4")}, {1}, log); }),
              HasSubstr("--offsets gives 1 values for 2 cameras"));
}

}  // namespace
}  // namespace tcap
