#include "common/io/calibration_toml.h"

#include <Eigen/Geometry>
#include <cmath>

#include "common/io/calibration_io.h"
#include "common/io/calibration_qualisys.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ReadText;
using testing_io::ReplaceOnce;
using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kQca = TCAP_SHARED_DIR "/data/pose2sim-single/calibration/Calib.qca.txt";

// Camera cam_01 exactly as Pose2Sim converted Calib.qca.txt (perfanalytics/pose2sim,
// Pose2Sim/S00_Demo_Session/S00_Calibration/Calib_qualisys.toml), with Pose2Sim's
// float sizes, keyed differently from its name, and the [metadata] table.
const char* const kPose2SimToml = R"([cam_1]
name = "cam01"
size = [ 1088.0, 1920.0]
matrix = [ [ 1681.244873046875, 0.0, 532.97369384375], [ 0.0, 1681.075439453125, 948.137390140625], [ 0.0, 0.0, 1.0]]
distortions = [ -0.000721609375, 0.002187234375, 9.5e-06, 1.078125e-05]
rotation = [ 1.6882754799999993, 1.0483220499999997, -0.41955852000000016]
translation = [ 0.3211048899999996, 0.9563320600000009, 2.8907130499999996]
fisheye = false

[metadata]
adjusted = false
error = 0.0
)";

void ExpectSameCameras(const std::vector<Camera>& a, const std::vector<Camera>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(a[i].name());
    EXPECT_EQ(a[i].name(), b[i].name());
    EXPECT_EQ(a[i].width(), b[i].width());
    EXPECT_EQ(a[i].height(), b[i].height());
    EXPECT_LT((a[i].K() - b[i].K()).norm(), tol);
    EXPECT_LT((a[i].R() - b[i].R()).norm(), tol);
    EXPECT_LT((a[i].t() - b[i].t()).norm(), tol);
    ASSERT_EQ(a[i].distortion().size(), b[i].distortion().size());
    for (size_t k = 0; k < a[i].distortion().size(); ++k) EXPECT_NEAR(a[i].distortion()[k], b[i].distortion()[k], tol);
  }
}

TEST(IoCalibrationTomlTest, ParsesAPose2SimFile) {
  ScratchDir dir;
  const std::vector<Camera> cams = LoadCalibration(dir.Write("Calib.TOML", kPose2SimToml));
  ASSERT_EQ(cams.size(), 1u);
  const Camera& c = cams[0];
  EXPECT_EQ(c.name(), "cam01");  // the name field, not the table key
  EXPECT_EQ(c.width(), 1088);
  EXPECT_EQ(c.height(), 1920);
  EXPECT_DOUBLE_EQ(c.K()(0, 0), 1681.244873046875);
  EXPECT_DOUBLE_EQ(c.K()(1, 2), 948.137390140625);
  const Eigen::Vector3d r(1.6882754799999993, 1.0483220499999997, -0.41955852000000016);
  EXPECT_LT((c.R() - Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix()).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(c.t().z(), 2.8907130499999996);
  ASSERT_EQ(c.distortion().size(), 4u);
  EXPECT_DOUBLE_EQ(c.distortion()[3], 1.078125e-05);
  // Pose2Sim's conversion and tcap's of the same Qualisys camera agree but for distortion.
  const Camera q = LoadCalibrationQualisys(kQca).at(0);
  EXPECT_LT((q.K() - c.K()).norm(), 1e-9);
  EXPECT_LT((q.R() - c.R()).norm(), 1e-8);
  EXPECT_LT((q.t() - c.t()).norm(), 1e-9);
  EXPECT_NEAR(q.distortion()[0] / 64, c.distortion()[0], 1e-12);
}

TEST(IoCalibrationTomlTest, ParsesAnAniposeFileWithFiveDistortionsAndIntegerNumbers) {
  ScratchDir dir;
  const std::vector<Camera> cams = LoadCalibration(dir.Write("calibration.toml", R"(
[cam_1]
name = "B"
size = [ 640, 480,]
matrix = [ [ 500, 0, 320,], [ 0, 500, 240,], [ 0, 0, 1,],]
distortions = [ 0.1, -0.2, 0, 0, 0.05,]
rotation = [ 0, 0, 1.5707963267948966,]
translation = [ 1, 2, 3,]

[cam_0]
name = "A"
size = [ 640, 480,]
matrix = [ [ 500, 0, 320,], [ 0, 500, 240,], [ 0, 0, 1,],]
distortions = [ 0, 0, 0, 0, 0,]
rotation = [ 0, 0, 0,]
translation = [ 0, 0, 0,]
)"));
  ASSERT_EQ(cams.size(), 2u);
  EXPECT_EQ(cams[0].name(), "A");  // sorted by name
  EXPECT_TRUE(cams[0].distortion().empty());  // all zero: no distortion
  const Camera& b = cams[1];
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((b.R() - rz).norm(), 1e-12);
  EXPECT_EQ(b.t(), Eigen::Vector3d(1, 2, 3));
  ASSERT_EQ(b.distortion().size(), 5u);
  EXPECT_DOUBLE_EQ(b.distortion()[4], 0.05);
  // rotation and translation are cam_from_world: a world point lands where K, Rz(90 deg),
  // t and the radial terms put it by hand.
  const Eigen::Vector3d world(0.2, -0.1, 2.0);
  const Eigen::Vector3d c = rz * world + Eigen::Vector3d(1, 2, 3);
  const double x = c.x() / c.z(), y = c.y() / c.z(), r2 = x * x + y * y;
  const double radial = 1 + 0.1 * r2 - 0.2 * r2 * r2 + 0.05 * r2 * r2 * r2;
  Eigen::Vector2d px;
  ASSERT_TRUE(b.Project(world, &px));
  EXPECT_NEAR(px.x(), 320 + 500 * x * radial, 1e-9);
  EXPECT_NEAR(px.y(), 240 + 500 * y * radial, 1e-9);
}

TEST(IoCalibrationTomlTest, RoundTripIsLossless) {
  ScratchDir dir;
  std::vector<Camera> cams = LoadCalibrationQualisys(kQca);
  // Add the other distortion shapes: none, and five coefficients with a non-zero k3.
  Eigen::Matrix<double, 3, 4> rt;
  rt << Eigen::AngleAxisd(2.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(), Eigen::Vector3d(0.1, -7.25, 1e-3);
  Eigen::Matrix3d K;
  K << 1234.5678901234, 0.25, 640.125, 0, 1230.0000000001, 359.9, 0, 0, 1;
  cams.emplace_back("none", K, rt, 1280, 720);
  cams.emplace_back("with k3", K, rt, 1280, 720, std::vector<double>{0.1, -0.01, 1e-4, -2e-4, 3.3e-3});
  const std::string path = dir.Path("sub/rig.toml");
  SaveCalibration(path, cams);
  const std::string text = ReadText(path);
  EXPECT_THAT(text, AllOf(HasSubstr("[metadata]"), HasSubstr("adjusted = false"), HasSubstr("fisheye = false"),
                          HasSubstr("size = [ 1088, 1920 ]")));
  const std::vector<Camera> back = LoadCalibration(path);
  ASSERT_EQ(back.size(), cams.size());
  EXPECT_EQ(back[5].name(), "with k3");
  EXPECT_EQ(back[5].distortion().size(), 5u);
  EXPECT_TRUE(back[4].distortion().empty());  // written as four zeros
  EXPECT_DOUBLE_EQ(back[4].K()(0, 1), 0.25);
  ExpectSameCameras(cams, back, 1e-9);
}

TEST(IoCalibrationTomlTest, MalformedFilesNameFileLineTableAndField) {
  ScratchDir dir;
  const std::string file = dir.Path("bad.toml");
  auto load = [&](const std::string& text) { return LoadCalibrationToml(dir.Write("bad.toml", text)); };
  EXPECT_IO_ERROR(load(ReplaceOnce(kPose2SimToml, "matrix = ", "matrixx = ")),
                  AllOf(HasSubstr(file), HasSubstr("[cam_1]"), HasSubstr("missing field \"matrix\"")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kPose2SimToml, "rotation = [ 1.6882754799999993, ", "rotation = [ ")),
                  AllOf(HasSubstr(file + ":6:"), HasSubstr("field \"rotation\""), HasSubstr("found 2 entries")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kPose2SimToml, "[ 0.0, 0.0, 1.0]]", "[ 0.0, 1.0]]")),
                  AllOf(HasSubstr("field \"matrix[2]\""), HasSubstr("3 numbers")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kPose2SimToml, "distortions = [ -0.000721609375, ", "distortions = [ \"x\", ")),
                  AllOf(HasSubstr("field \"distortions\"[0]"), HasSubstr("found a string")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kPose2SimToml, "fisheye = false", "fisheye = true")),
                  AllOf(HasSubstr(file + ":8:"), HasSubstr("[cam_1]"), HasSubstr("\"fisheye\" is true"),
                        HasSubstr("no fisheye model")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kPose2SimToml, "size = [ 1088.0,", "size = [ 1088.5,")),
                  AllOf(HasSubstr("field \"size\""), HasSubstr("whole pixels")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kPose2SimToml, "name = \"cam01\"", "name = \"cam01\"\nname = \"again\"")),
                  AllOf(HasSubstr(file + ":3:"), HasSubstr("not valid TOML")));
  EXPECT_IO_ERROR(load(ReplaceOnce(kPose2SimToml, "[ 0.0, 1681.075439453125", "[ 0.5, 1681.075439453125")),
                  AllOf(HasSubstr("[cam_1]"), HasSubstr("upper triangular")));
  EXPECT_IO_ERROR(load("[metadata]\nerror = 0.0\n"), HasSubstr("no camera tables"));
  EXPECT_IO_ERROR(load(std::string(kPose2SimToml) + ReplaceOnce(ReplaceOnce(kPose2SimToml, "[cam_1]", "[cam_2]"),
                                                                "[metadata]\nadjusted = false\nerror = 0.0\n", "")),
                  HasSubstr("camera name \"cam01\" is used by two tables"));
}

TEST(IoCalibrationTomlTest, SaveRefusesNamesTomlCannotHold) {
  ScratchDir dir;
  std::vector<Camera> cams = LoadCalibrationQualisys(kQca);
  cams.push_back(cams[0]);
  EXPECT_IO_ERROR(SaveCalibrationToml(dir.Path("a.toml"), cams), HasSubstr("two cameras are named \"cam01\""));
  const Camera& c = cams[0];
  EXPECT_IO_ERROR(SaveCalibrationToml(dir.Path("b.toml"), {Camera("metadata", c.K(), c.cam_from_world(), 10, 10)}),
                  HasSubstr("\"metadata\""));
}

}  // namespace
}  // namespace tcap
