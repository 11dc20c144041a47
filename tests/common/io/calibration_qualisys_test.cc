#include "common/io/calibration_qualisys.h"

#include <Eigen/Geometry>
#include <cmath>

#include "common/io/calibration_io.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ReadText;
using testing_io::ReplaceOnce;
using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kQca = TCAP_SHARED_DIR "/data/pose2sim-single/calibration/Calib.qca.txt";

Eigen::Vector3d Rodrigues(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST(IoCalibrationQualisysTest, LoadsThePose2SimDemoRig) {
  const std::vector<Camera> cams = LoadCalibrationQualisys(kQca);
  ASSERT_EQ(cams.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const Camera& c = cams[i];
    EXPECT_EQ(c.name(), "cam0" + std::to_string(i + 1));  // the serial attribute
    EXPECT_EQ(c.width(), 1088);
    EXPECT_EQ(c.height(), 1920);
    // data/pose2sim-single/README.md: centres about 1.7-2.1 m high, 2.5-4 m out, z up
    // (computed here: heights 1.90, 1.69, 2.09, 1.88 m; horizontal 2.40, 2.68, 3.92, 4.02 m).
    EXPECT_GT(c.center().z(), 1.65);
    EXPECT_LT(c.center().z(), 2.15);
    EXPECT_GT(c.center().head<2>().norm(), 2.3);
    EXPECT_LT(c.center().head<2>().norm(), 4.1);
    // Every camera looks at the plate: the world origin is in front and inside the image.
    Eigen::Vector2d px;
    ASSERT_TRUE(c.Project(Eigen::Vector3d::Zero(), &px));
    EXPECT_TRUE(c.InImage(px)) << c.name() << " " << px.transpose();
  }
}

// Pose2Sim's own conversion of this file: perfanalytics/pose2sim,
// Pose2Sim/S00_Demo_Session/S00_Calibration/Calib_qualisys.toml (and the identical
// Pose2Sim/Demo/calib-2d/Calib_qca.toml), cameras cam_01 and cam_03.
TEST(IoCalibrationQualisysTest, MatchesPose2SimsConversion) {
  const std::vector<Camera> cams = LoadCalibration(kQca);
  ASSERT_EQ(cams.size(), 4u);
  const Camera& c1 = cams[0];
  EXPECT_NEAR(c1.K()(0, 0), 1681.244873046875, 1e-9);
  EXPECT_NEAR(c1.K()(1, 1), 1681.075439453125, 1e-9);
  EXPECT_NEAR(c1.K()(0, 2), 532.97369384375, 1e-9);
  EXPECT_NEAR(c1.K()(1, 2), 948.137390140625, 1e-9);
  EXPECT_LT((Rodrigues(c1.R()) - Eigen::Vector3d(1.6882754799999993, 1.0483220499999997, -0.41955852000000016)).norm(), 1e-8);
  EXPECT_LT((c1.t() - Eigen::Vector3d(0.3211048899999996, 0.9563320600000009, 2.8907130499999996)).norm(), 1e-9);
  const Camera& c3 = cams[2];
  EXPECT_NEAR(c3.K()(0, 2), 513.20837403125, 1e-9);
  EXPECT_LT((Rodrigues(c3.R()) - Eigen::Vector3d(0.8109654899999995, -2.1972129299999996, 1.3760277799999996)).norm(), 1e-8);
  EXPECT_LT((c3.t() - Eigen::Vector3d(-0.7934803899999995, 0.32283594000000126, 4.353514870000001)).norm(), 1e-9);
  // Distortion differs on purpose: Pose2Sim writes -0.000721609375 (= -0.046183 / 64); tcap
  // keeps the file's value, which an OpenCV calibration of the demo's checkerboards confirms.
  ASSERT_EQ(c1.distortion().size(), 4u);
  EXPECT_DOUBLE_EQ(c1.distortion()[0], -0.046183);
  EXPECT_DOUBLE_EQ(c1.distortion()[1], 0.139983);
  EXPECT_DOUBLE_EQ(c1.distortion()[2], 0.000608);
  EXPECT_DOUBLE_EQ(c1.distortion()[3], 0.00069);
}

// Camera 1 of Calib.qca.txt projected by hand from the file's raw numbers.
TEST(IoCalibrationQualisysTest, ProjectsLikeTheFormulaByHand) {
  const Camera cam = LoadCalibrationQualisys(kQca).at(0);
  const double r[9] = {0.5536380477336265, 0.8046719867383512, 0.2144479094331626,  -0.4345300743838753, 0.05946489349975602,
                       0.8986921279821063, 0.7104002579937896, -0.5907342212870501, 0.3825762057979294};
  const double centre_mm[3] = {1460.2323709212087, -1909.1590482454608, 1896.5058524092062};
  const double k1 = -0.046183, k2 = 0.139983, p1 = 0.000608, p2 = 0.00069;
  for (const Eigen::Vector3d& world : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, -0.2, 1.0)}) {
    // Qualisys camera frame: q = R_rows (X - C); OpenCV's is q turned by pi about x.
    double q[3];
    for (int i = 0; i < 3; ++i) {
      q[i] = 0;
      for (int j = 0; j < 3; ++j) q[i] += r[3 * i + j] * (world[j] - centre_mm[j] / 1000.0);
    }
    const double x = q[0] / -q[2], y = -q[1] / -q[2];
    const double r2 = x * x + y * y, radial = 1 + k1 * r2 + k2 * r2 * r2;
    const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    const double u = 107599.671875 / 64 * xd + 34110.316406 / 64 - 0;  // fov_video left = 0
    const double v = 107588.828125 / 64 * yd + 60680.792969 / 64 - 0;  // fov_video top = 0
    Eigen::Vector2d px;
    ASSERT_TRUE(cam.Project(world, &px));
    EXPECT_NEAR(px.x(), u, 1e-6);
    EXPECT_NEAR(px.y(), v, 1e-6);
  }
  // The plate (world origin) lands in the lower half of the portrait image, at about (720, 1502).
  Eigen::Vector2d origin;
  ASSERT_TRUE(cam.Project(Eigen::Vector3d::Zero(), &origin));
  EXPECT_NEAR(origin.x(), 720, 5);
  EXPECT_NEAR(origin.y(), 1502, 5);
}

TEST(IoCalibrationQualisysTest, SubtractsTheVideoWindowAndSortsByName) {
  ScratchDir dir;
  std::string text = ReadText(kQca);
  // Camera cam01 becomes "z9" (so it sorts last) with a video window starting at (10, 20).
  text = ReplaceOnce(text, "serial=\"cam01\"", "serial=\"z9\"");
  text = ReplaceOnce(text, "<fov_video bottom=\"1919\" left=\"0\" right=\"1087\" top=\"0\"/>",
                     "<fov_video bottom=\"1019\" left=\"10\" right=\"1009\" top=\"20\"/>");
  const std::vector<Camera> cams = LoadCalibration(dir.Write("calib.QCA.TXT", text));  // extension case ignored
  ASSERT_EQ(cams.size(), 4u);
  EXPECT_EQ(cams[0].name(), "cam02");
  EXPECT_EQ(cams[3].name(), "z9");
  EXPECT_EQ(cams[3].width(), 1000);
  EXPECT_EQ(cams[3].height(), 1000);
  EXPECT_NEAR(cams[3].K()(0, 2), 34110.316406 / 64 - 10, 1e-9);
  EXPECT_NEAR(cams[3].K()(1, 2), 60680.792969 / 64 - 20, 1e-9);
}

TEST(IoCalibrationQualisysTest, SkipsMarkerOnlyCamerasAndListsThem) {
  ScratchDir dir;
  std::string text = ReadText(kQca);
  text = ReplaceOnce(text, "model=\"none\" point-count=\"999999999\" serial=\"cam02\"",
                     "model=\"Miqus M3\" point-count=\"999999999\" serial=\"cam02\"");
  text = ReplaceOnce(text, "model=\"none\" point-count=\"999999999\" serial=\"cam03\"",
                     "model=\"Miqus Video+\" point-count=\"999999999\" serial=\"cam03\"");
  std::vector<std::string> skipped;
  const std::vector<Camera> cams = LoadCalibrationQualisys(dir.Write("c.qca.txt", text), &skipped);
  ASSERT_EQ(cams.size(), 3u);
  EXPECT_EQ(cams[1].name(), "cam03");
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_EQ(skipped[0], "cam02 (model \"Miqus M3\")");
}

TEST(IoCalibrationQualisysTest, MalformedFilesNameFileCameraAndField) {
  ScratchDir dir;
  const std::string good = ReadText(kQca);
  auto load = [&](const std::string& text) { return LoadCalibrationQualisys(dir.Write("bad.qca.txt", text)); };
  const std::string file = dir.Path("bad.qca.txt");
  EXPECT_IO_ERROR(load(ReplaceOnce(good, "focalLengthU=\"107118.695313\" ", "")),
                  AllOf(HasSubstr(file), HasSubstr("camera \"cam02\""), HasSubstr("<intrinsic> attribute \"focalLengthU\"")));
  EXPECT_IO_ERROR(load(ReplaceOnce(good, "r22=\"0.05946489349975602\"", "r22=\"abc\"")),
                  AllOf(HasSubstr("camera \"cam01\""), HasSubstr("\"r22\""), HasSubstr("found \"abc\"")));
  EXPECT_IO_ERROR(load(ReplaceOnce(good, "r11=\"0.5536380477336265\"", "r11=\"2.5\"")),
                  AllOf(HasSubstr("camera \"cam01\""), HasSubstr("orthonormal")));
  EXPECT_IO_ERROR(load(ReplaceOnce(good, "serial=\"cam04\" viewrotation=\"0\"", "serial=\"cam04\" viewrotation=\"90\"")),
                  AllOf(HasSubstr("camera \"cam04\""), HasSubstr("viewrotation")));
  EXPECT_IO_ERROR(load(ReplaceOnce(good, "serial=\"cam04\"", "serial=\"cam03\"")), HasSubstr("used by two cameras"));
  EXPECT_IO_ERROR(load(ReplaceOnce(good, " serial=\"cam02\"", "")),
                  AllOf(HasSubstr("<camera> 2"), HasSubstr("\"serial\"")));
  EXPECT_IO_ERROR(load(ReplaceOnce(good, "</cameras>", "")), AllOf(HasSubstr(file), HasSubstr("not valid XML")));
  EXPECT_IO_ERROR(load("<calibration/>"), HasSubstr("no <camera> elements"));
  EXPECT_IO_ERROR(LoadCalibrationQualisys(dir.Path("missing.qca.txt")), HasSubstr("cannot open"));
}

}  // namespace
}  // namespace tcap
