#include "common/io/camera_ranges.h"

#include "common/io/calibration_io.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ReplaceOnce;
using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

const char* const kJsonCamera = R"({
  "cam": {
    "K": [1000, 0, 320, 0, 1000, 240, 0, 0, 1],
    "RT": [1, 0, 0, 0.1, 0, 1, 0, 0.2, 0, 0, 1, 3.0],
    "imgSize": [640, 480],
    "distCoeff": [0.1, -0.01, 0, 0, 0.001]
  }
})";

// Issue 18: fx = 1e83 or 1e308, distortion 1e10 and imgSize [1, 1] were accepted.
TEST(CameraRangesTest, CalibrationValuesOutsidePhysicalRangesNameFileCameraFieldAndRange) {
  ScratchDir dir;
  auto load = [&](const std::string& text) { return LoadCalibration(dir.Write("c.json", text)); };
  EXPECT_EQ(load(kJsonCamera).size(), 1u);
  EXPECT_IO_ERROR(load(ReplaceOnce(kJsonCamera, "[1000, 0, 320", "[1e83, 0, 320")),
                  AllOf(HasSubstr("c.json"), HasSubstr("camera \"cam\""), HasSubstr("fx"), HasSubstr("1e+83"),
                        HasSubstr("outside [12.8, 128000]")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kJsonCamera, "0, 1000, 240", "0, 1e308, 240")), HasSubstr("fy"));
  EXPECT_IO_ERROR(load(ReplaceOnce(kJsonCamera, "[0.1, -0.01", "[1e10, -0.01")),
                  AllOf(HasSubstr("distortion k1"), HasSubstr("1e+10"), HasSubstr("[-1000, 1000]")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kJsonCamera, "[640, 480]", "[1, 1]")),
                  AllOf(HasSubstr("image width = 1"), HasSubstr("[16, 65536]")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kJsonCamera, "1000, 0, 320,", "1000, 0, 5000,")), HasSubstr("cx"));
  EXPECT_IO_ERROR(load(ReplaceOnce(kJsonCamera, "1, 3.0]", "1, 3e9]")),
                  AllOf(HasSubstr("translation t[2]"), HasSubstr("millimetres")));
}

TEST(CameraRangesTest, DuplicateCameraKeysAreRefused) {
  ScratchDir dir;
  const std::string cam = R"({"K": [1000, 0, 320, 0, 1000, 240, 0, 0, 1],
    "RT": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 3], "imgSize": [640, 480]})";
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("d.json", "{\"a\": " + cam + ", \"a\": " + cam + "}")),
                  AllOf(HasSubstr("d.json"), HasSubstr("key \"a\" appears twice")));
  // The same camera from two TOML tables that name it alike.
  const Camera c("x", Eigen::Vector3d(1000, 1000, 1).asDiagonal(), Eigen::Matrix<double, 3, 4>::Identity(), 640, 480, {});
  EXPECT_IO_ERROR(CheckCalibrationRanges({c, c}, "f.toml"), AllOf(HasSubstr("f.toml"), HasSubstr("\"x\" is defined twice")));
}

TEST(CameraRangesTest, RealCalibrationsPass) {
  for (const char* file : {"/data/shelf/calibration.json"}) {
    EXPECT_NO_THROW(LoadCalibration(std::string(TCAP_SHARED_DIR) + file)) << file;
  }
}

}  // namespace
}  // namespace tcap
