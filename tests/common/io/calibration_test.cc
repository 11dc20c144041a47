#include "common/io/calibration_io.h"

#include <Eigen/Geometry>

#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ReplaceOnce;
using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kShelfCalibration = TCAP_SHARED_DIR "/data/shelf/calibration.json";

// A valid one-camera 4DA calibration used as the base of the error cases.
const char* const kJsonCamera = R"({
  "cam": {
    "K": [1000, 0, 320, 0, 1000, 240, 0, 0, 1],
    "RT": [1, 0, 0, 0.1, 0, 1, 0, 0.2, 0, 0, 1, 3.0],
    "imgSize": [640, 480]
  }
})";

TEST(IoCalibrationTest, LoadsShelfCalibration) {
  const std::vector<Camera> cams = LoadCalibration(kShelfCalibration);
  ASSERT_EQ(cams.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(cams[i].name(), std::to_string(i));
    EXPECT_EQ(cams[i].width(), 1032);
    EXPECT_EQ(cams[i].height(), 776);
    EXPECT_TRUE(cams[i].distortion().empty());
  }
  EXPECT_NEAR((cams[0].center() - Eigen::Vector3d(-1.59, -2.11, 1.10)).norm(), 0.0, 0.01);
  // Raw K, not getOptimalNewCameraMatrix's (FORMAT.md 4).
  EXPECT_NEAR(cams[0].K()(0, 0), 1063.5121, 1e-3);
  EXPECT_NEAR(cams[0].K()(1, 2), 350.08829, 1e-3);
}

TEST(IoCalibrationTest, JsonAcceptsRodriguesAndDistortion) {
  ScratchDir dir;
  const std::string path = dir.Write("c.json", R"({
    "b": {"K": [900, 0, 300, 0, 900, 200, 0, 0, 1], "R": [0, 0, 1.5707963267948966], "T": [1, 2, 3],
          "imgSize": [600, 400], "distCoeff": [0.1, -0.01, 0, 0, 0.001]},
    "a": {"K": [900, 0, 300, 0, 900, 200, 0, 0, 1], "R": [1, 0, 0, 0, 1, 0, 0, 0, 1], "T": [0, 0, 0],
          "imgSize": [600, 400]}
  })");
  const std::vector<Camera> cams = LoadCalibration(path);
  ASSERT_EQ(cams.size(), 2u);
  EXPECT_EQ(cams[0].name(), "a");  // sorted by name
  EXPECT_EQ(cams[1].name(), "b");
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((cams[1].R() - rz).norm(), 1e-9);
  EXPECT_LT((cams[1].t() - Eigen::Vector3d(1, 2, 3)).norm(), 1e-12);
  EXPECT_EQ(cams[1].distortion().size(), 5u);
}

TEST(IoCalibrationTest, JsonErrorsNameFileCameraAndField) {
  ScratchDir dir;
  const std::string base = kJsonCamera;
  auto load = [&](const std::string& name, const std::string& text) { return LoadCalibration(dir.Write(name, text)); };
  // Truncated: nlohmann reports where the text ended.
  EXPECT_IO_ERROR(load("trunc.json", base.substr(0, base.size() / 2)),
                  AllOf(HasSubstr("trunc.json"), HasSubstr("invalid JSON"), HasSubstr("line")));
  // Wrong count.
  EXPECT_IO_ERROR(load("count.json", ReplaceOnce(base, "0, 0, 1]", "0, 1]")),
                  AllOf(HasSubstr("count.json"), HasSubstr("camera \"cam\""), HasSubstr("\"K\""), HasSubstr("expected 9 numbers"),
                        HasSubstr("found 8")));
  // NaN is not JSON: a syntax error with its line; a "nan" string is a non-number.
  EXPECT_IO_ERROR(load("nan.json", ReplaceOnce(base, "0.1,", "NaN,")), AllOf(HasSubstr("nan.json"), HasSubstr("line 4")));
  EXPECT_IO_ERROR(load("nanstr.json", ReplaceOnce(base, "0.1,", "\"nan\",")),
                  AllOf(HasSubstr("nanstr.json"), HasSubstr("\"RT\"[3]"), HasSubstr("expected a number"), HasSubstr("\"nan\"")));
  EXPECT_IO_ERROR(load("inf.json", ReplaceOnce(base, "0.1,", "1e999,")), AllOf(HasSubstr("inf.json"), HasSubstr("overflow")));
  // Out of range: non-positive image size.
  EXPECT_IO_ERROR(load("size.json", ReplaceOnce(base, "[640, 480]", "[640, 0]")),
                  AllOf(HasSubstr("size.json"), HasSubstr("\"imgSize\"[1]"), HasSubstr("positive"), HasSubstr("found 0")));
  // Missing field.
  EXPECT_IO_ERROR(load("missing.json", ReplaceOnce(base, "\"imgSize\": [640, 480]", "\"size\": [640, 480]")),
                  AllOf(HasSubstr("missing.json"), HasSubstr("camera \"cam\""), HasSubstr("missing field \"imgSize\"")));
  EXPECT_IO_ERROR(load("nort.json", ReplaceOnce(base, "\"RT\"", "\"Rt\"")), AllOf(HasSubstr("nort.json"), HasSubstr("\"RT\"")));
  // Not a rotation: the Camera constructor's complaint, with the file name added.
  EXPECT_IO_ERROR(load("rot.json", ReplaceOnce(base, "[1, 0, 0, 0.1", "[2, 0, 0, 0.1")),
                  AllOf(HasSubstr("rot.json"), HasSubstr("'cam'"), HasSubstr("orthonormal")));
  EXPECT_IO_ERROR(load("dist.json", ReplaceOnce(base, "\"imgSize\"", "\"distCoeff\": [0, 0, 0], \"imgSize\"")),
                  AllOf(HasSubstr("dist.json"), HasSubstr("\"distCoeff\""), HasSubstr("4, 5 or 8")));
  EXPECT_IO_ERROR(LoadCalibration(dir.Path("absent.json")), HasSubstr("absent.json"));
  EXPECT_IO_ERROR(LoadCalibration(dir.Write("c.txt", "")), AllOf(HasSubstr("c.txt"), HasSubstr(".json")));
}

std::vector<Camera> TwoTestCameras() {
  Eigen::Matrix3d K;
  K << 1000, 0.5, 320, 0, 1010, 240, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> rt0, rt1;
  const Eigen::Matrix3d r0 = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d r1 = Eigen::AngleAxisd(2.9, Eigen::Vector3d(-1, 0.5, 0.2).normalized()).toRotationMatrix();
  rt0 << r0, Eigen::Vector3d(0.1, -0.2, 3.0);
  rt1 << r1, Eigen::Vector3d(-1.5, 0.4, 2.5);
  return {Camera("cam_a", K, rt0, 640, 480, {0.1, -0.05, 0.001, -0.002, 0.01}),
          Camera("cam_b", K * 1.0, rt1, 1920, 1080)};
}

void ExpectSameCameras(const std::vector<Camera>& a, const std::vector<Camera>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name(), b[i].name());
    EXPECT_LT((a[i].K() - b[i].K()).norm(), 1e-9);
    EXPECT_LT((a[i].R() - b[i].R()).norm(), 1e-9);
    EXPECT_LT((a[i].t() - b[i].t()).norm(), 1e-9);
    EXPECT_EQ(a[i].width(), b[i].width());
    EXPECT_EQ(a[i].height(), b[i].height());
    ASSERT_EQ(a[i].distortion().size(), b[i].distortion().size());
    for (size_t k = 0; k < a[i].distortion().size(); ++k) EXPECT_NEAR(a[i].distortion()[k], b[i].distortion()[k], 1e-12);
  }
}

TEST(IoCalibrationTest, OpenCvRoundTrip) {
  ScratchDir dir;
  const std::vector<Camera> cams = TwoTestCameras();
  for (const char* name : {"sub/calib.yml", "calib.yaml", "calib.xml"}) {
    SaveCalibrationOpenCv(dir.Path(name), cams);
    ExpectSameCameras(LoadCalibration(dir.Path(name)), cams);
  }
  // One camera: OpenCV's XML writes the one-name sequence as a bare string.
  for (const char* name : {"one.yml", "one.xml"}) {
    SaveCalibrationOpenCv(dir.Path(name), {cams[0]});
    ExpectSameCameras(LoadCalibration(dir.Path(name)), {cams[0]});
  }
  // The Shelf rig survives JSON -> YAML -> load.
  const std::vector<Camera> shelf = LoadCalibration(kShelfCalibration);
  SaveCalibrationOpenCv(dir.Path("shelf.yml"), shelf);
  ExpectSameCameras(LoadCalibration(dir.Path("shelf.yml")), shelf);
  EXPECT_IO_ERROR(SaveCalibrationOpenCv(dir.Path("bad.yml"), {Camera("a b", cams[0].K(), cams[0].cam_from_world(), 10, 10)}),
                  AllOf(HasSubstr("bad.yml"), HasSubstr("\"a b\"")));
}

// EasyMocap-style files written by hand: intrinsics in intri.yml, extrinsics in extri.yml.
const char* const kIntri = R"(%YAML:1.0
---
names:
   - "1"
K_1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1000., 0., 320., 0., 1000., 240., 0., 0., 1. ]
dist_1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0.1, 0., 0., 0., 0. ]
W_1: 640
H_1: 480
)";
const char* const kExtri = R"(%YAML:1.0
---
names:
   - "1"
R_1: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 0., 0., 1.5707963267948966 ]
T_1: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 1., 2., 3. ]
)";

TEST(IoCalibrationTest, OpenCvReadsIntriExtriPair) {
  ScratchDir dir;
  dir.Write("intri.yml", kIntri);
  dir.Write("extri.yml", kExtri);
  for (const char* name : {"intri.yml", "extri.yml"}) {
    const std::vector<Camera> cams = LoadCalibration(dir.Path(name));
    ASSERT_EQ(cams.size(), 1u);
    EXPECT_EQ(cams[0].name(), "1");
    EXPECT_EQ(cams[0].width(), 640);
    EXPECT_NEAR(cams[0].R()(1, 0), 1.0, 1e-12);
    EXPECT_NEAR(cams[0].t().z(), 3.0, 1e-12);
    ASSERT_EQ(cams[0].distortion().size(), 5u);
    EXPECT_DOUBLE_EQ(cams[0].distortion()[0], 0.1);
  }
}

// Camera names are kept as written, quoted or not: "- 01" names camera "01" (keys K_01, ...).
TEST(IoCalibrationTest, OpenCvKeepsUnquotedNumericNamesAsWritten) {
  ScratchDir dir;
  std::string whole = std::string(kIntri) + std::string(kExtri).substr(std::string(kExtri).find("R_1"));
  whole = ReplaceOnce(whole, "- \"1\"", "- 01");
  for (const char* key : {"K_1:", "dist_1:", "W_1:", "H_1:", "R_1:", "T_1:"}) {
    const std::string k(key);
    whole = ReplaceOnce(whole, k, k.substr(0, k.size() - 2) + "01:");
  }
  const std::vector<Camera> cams = LoadCalibration(dir.Write("calib.yml", whole));
  ASSERT_EQ(cams.size(), 1u);
  EXPECT_EQ(cams[0].name(), "01");
  EXPECT_EQ(cams[0].height(), 480);
}

TEST(IoCalibrationTest, OpenCvErrorsNameFileAndKey) {
  ScratchDir dir;
  const std::string whole = std::string(kIntri) + std::string(kExtri).substr(std::string(kExtri).find("R_1"));
  auto load = [&](const std::string& name, const std::string& text) { return LoadCalibration(dir.Write(name, text)); };
  ASSERT_EQ(load("ok.yml", whole).size(), 1u);
  EXPECT_IO_ERROR(load("nosize.yml", ReplaceOnce(ReplaceOnce(whole, "W_1: 640\n", ""), "H_1: 480\n", "")),
                  AllOf(HasSubstr("nosize.yml"), HasSubstr("W_1"), HasSubstr("H_1"), HasSubstr("add")));
  EXPECT_IO_ERROR(load("trunc.yml", whole.substr(0, whole.find("0., 1. ]") + 3)), AllOf(HasSubstr("trunc.yml:"), HasSubstr("not well-formed YAML")));
  EXPECT_IO_ERROR(load("count.yml", ReplaceOnce(ReplaceOnce(whole, "cols: 3\n", "cols: 2\n"), "240., 0., 0., 1. ]", "240. ]")),
                  AllOf(HasSubstr("count.yml"), HasSubstr("\"K_1\""), HasSubstr("3x3"), HasSubstr("found 3x2")));
  EXPECT_IO_ERROR(load("nan.yml", ReplaceOnce(whole, "[ 1., 2., 3. ]", "[ 1., .nan, 3. ]")),
                  AllOf(HasSubstr("nan.yml"), HasSubstr("\"T_1\""), HasSubstr("not finite")));
  EXPECT_IO_ERROR(load("range.yml", ReplaceOnce(whole, "W_1: 640", "W_1: -640")),
                  AllOf(HasSubstr("range.yml"), HasSubstr("\"W_1\""), HasSubstr("positive")));
  EXPECT_IO_ERROR(load("missing.yml", ReplaceOnce(whole, "T_1:", "X_1:")),
                  AllOf(HasSubstr("missing.yml"), HasSubstr("missing key \"T_1\"")));
  EXPECT_IO_ERROR(load("nonames.yml", ReplaceOnce(whole, "names:", "nomen:")), AllOf(HasSubstr("nonames.yml"), HasSubstr("\"names\"")));
  EXPECT_IO_ERROR(load("short.yml", ReplaceOnce(whole, "0., 0., 1. ]", "0., 1. ]")),
                  AllOf(HasSubstr("short.yml"), HasSubstr("\"K_1\""), HasSubstr("rows x cols = 9 numbers")));
  EXPECT_IO_ERROR(load("text.yml", ReplaceOnce(whole, "[ 1., 2., 3. ]", "[ 1., \"2\", 3. ]")),
                  AllOf(HasSubstr("text.yml"), HasSubstr("\"T_1\": entry (1, 0) is not a number")));
  EXPECT_IO_ERROR(load("channels.yml", ReplaceOnce(whole, "dt: d", "dt: 3d")),
                  AllOf(HasSubstr("channels.yml"), HasSubstr("\"K_1\""), HasSubstr("single-channel")));
  EXPECT_IO_ERROR(load("quoted.yml", ReplaceOnce(whole, "W_1: 640", "W_1: \"640\"")),
                  AllOf(HasSubstr("quoted.yml"), HasSubstr("\"W_1\""), HasSubstr("positive integer")));
  // An intri.yml without its extri.yml partner names where it looked.
  dir.Write("lone/intri.yml", kIntri);
  EXPECT_IO_ERROR(LoadCalibration(dir.Path("lone/intri.yml")), AllOf(HasSubstr("intri.yml"), HasSubstr("\"Rot_1\" or \"R_1\"")));
}

}  // namespace
}  // namespace tcap
