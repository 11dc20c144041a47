#include "common/io/detection_io.h"

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "common/io/calibration_io.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ReplaceOnce;
using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kShelfDir = TCAP_SHARED_DIR "/data/shelf";

Camera TestCamera(const std::string& name, int w = 101, int h = 51) {
  Eigen::Matrix3d K;
  K << 100, 0, 50, 0, 100, 25, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> rt;
  rt << Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 3);
  return Camera(name, K, rt, w, h);
}

// One BODY25 frame: Neck (joint 1) has 2 candidates and MidHip (joint 8) one, so PAF 0
// (Neck-MidHip) is 2 x 1 and every other PAF is empty. Lines: 1 count + 3 rows per
// non-empty joint, 1 line per empty joint, then PAF rows.
std::string Frame() {
  std::string s;
  for (int j = 0; j < 25; ++j) {
    if (j == 1) s += "2\n0.4 0.6\n0.2 0.8\n0.9 0.7\n";
    else if (j == 8) s += "1\n0.5\n0.7\n0.95\n";
    else s += "0\n";
  }
  s += "0.32\n0\n";  // PAF 0: rows = Neck candidates
  for (int k = 1; k < 26; ++k) s += "\n";
  return s;
}
std::string File(int frames) {
  std::string s = "4 " + std::to_string(frames) + "\n";
  for (int f = 0; f < frames; ++f) s += Frame();
  return s;
}

TEST(IoDetectionTest, ParsesSmall4DAFile) {
  ScratchDir dir;
  const std::vector<ViewDetections> frames = LoadDetections4DA(dir.Write("d.txt", File(2)), TestCamera("d"));
  ASSERT_EQ(frames.size(), 2u);
  const ViewDetections& v = frames[1];
  ASSERT_EQ(v.candidates.size(), 25u);
  ASSERT_EQ(v.pafs.size(), 26u);
  ASSERT_EQ(v.candidates[1].size(), 2u);
  // Pixel = normalised * (W-1, H-1) with W = 101, H = 51.
  EXPECT_NEAR(v.candidates[1][1].pixel.x(), 60.0, 1e-9);
  EXPECT_NEAR(v.candidates[1][1].pixel.y(), 40.0, 1e-9);
  EXPECT_NEAR(v.candidates[1][1].score, 0.7, 1e-12);
  ASSERT_EQ(v.pafs[0].rows(), 2);
  ASSERT_EQ(v.pafs[0].cols(), 1);
  EXPECT_NEAR(v.pafs[0](0, 0), std::pow(0.32, 0.2), 1e-12);
  EXPECT_EQ(v.pafs[0](1, 0), 0.0);
  EXPECT_EQ(v.pafs[7].rows(), 2);  // Neck-RShoulder: 2 x 0
  EXPECT_EQ(v.pafs[7].cols(), 0);
}

TEST(IoDetectionTest, FourDAErrorsNameFileLineAndField) {
  ScratchDir dir;
  const Camera cam = TestCamera("d");
  const std::string good = File(2);
  auto load = [&](const std::string& name, const std::string& text) { return LoadDetections4DA(dir.Write(name, text), cam); };
  // Truncated inside the Neck's x row (line 4 of the file).
  EXPECT_IO_ERROR(load("trunc.txt", "4 2\n0\n2\n0.4"),
                  HasSubstr("trunc.txt:4: frame 0, joint 1 (Neck): expected 2 x-coordinates, found end of file (the file is truncated)"));
  EXPECT_IO_ERROR(load("trunc2.txt", good.substr(0, good.size() - 40)), AllOf(HasSubstr("trunc2.txt:"), HasSubstr("frame 1"), HasSubstr("truncated")));
  // Wrong skeleton type and counts.
  EXPECT_IO_ERROR(load("type.txt", ReplaceOnce(good, "4 2", "3 2")),
                  AllOf(HasSubstr("type.txt:1: header: skeleton type 3 (COCO18)"), HasSubstr("4 (BODY25)")));
  EXPECT_IO_ERROR(load("count.txt", ReplaceOnce(good, "1\n0.5\n", "65\n0.5\n")),
                  AllOf(HasSubstr("count.txt:13: frame 0, joint 8 (MidHip): candidate count 65 is outside 0..64")));
  EXPECT_IO_ERROR(load("notint.txt", ReplaceOnce(good, "2\n0.4", "2.5\n0.4")),
                  AllOf(HasSubstr("notint.txt:3: frame 0, joint 1 (Neck): expected the candidate count"), HasSubstr("found '2.5'")));
  EXPECT_IO_ERROR(load("frames.txt", ReplaceOnce(good, "4 2", "4 3")), AllOf(HasSubstr("frames.txt:"), HasSubstr("frame 2, joint 0"), HasSubstr("truncated")));
  EXPECT_IO_ERROR(load("trailing.txt", ReplaceOnce(good, "4 2", "4 1")),
                  AllOf(HasSubstr("trailing.txt:"), HasSubstr("after 1 frames"), HasSubstr("trailing data")));
  // Non-finite and out-of-range values.
  EXPECT_IO_ERROR(load("nan.txt", ReplaceOnce(good, "0.2 0.8", "0.2 nan")),
                  AllOf(HasSubstr("nan.txt:5: frame 0, joint 1 (Neck): expected 2 y-coordinates"), HasSubstr("non-finite value 'nan'")));
  EXPECT_IO_ERROR(load("x.txt", ReplaceOnce(good, "0.4 0.6", "0.4 1.6")),
                  AllOf(HasSubstr("x.txt:4: frame 0, joint 1 (Neck), candidate 1: x = 1.6 is outside"), HasSubstr("[-0.05, 1.05]")));
  EXPECT_IO_ERROR(load("score.txt", ReplaceOnce(good, "0.9 0.7", "0.9 -0.7")),
                  HasSubstr("score.txt:6: frame 0, joint 1 (Neck), candidate 1: score -0.7 is outside [0, 10]"));
  EXPECT_IO_ERROR(load("paf.txt", ReplaceOnce(good, "0.32\n", "-0.32\n")),
                  HasSubstr("frame 0, PAF 0 (Neck-MidHip), entry (0, 0): -0.32 is outside [0, 10]"));
  EXPECT_IO_ERROR(load("pafword.txt", ReplaceOnce(good, "0.32\n0\n", "0.32\nabc\n")),
                  AllOf(HasSubstr("PAF 0 (Neck-MidHip): expected a 2 x 1 matrix"), HasSubstr("found 'abc'")));
  EXPECT_IO_ERROR(load("empty.txt", ""), HasSubstr("empty.txt:1: header: expected the skeleton type id (an integer), found end of file"));
  EXPECT_IO_ERROR(LoadDetections4DA(dir.Path("absent.txt"), cam), AllOf(HasSubstr("absent.txt"), HasSubstr("cannot open")));
}

TEST(IoDetectionTest, LoadsShelfDetections) {
  const std::vector<Camera> cams = LoadCalibration(kShelfDir + "/calibration.json");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<FrameDetections> seq = LoadDetectionSequence(kShelfDir + "/detection", cams);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 1.0) << "250k lines must load in well under a second (Release build)";
  ASSERT_EQ(seq.size(), 301u);
  std::map<size_t, int> histogram;  // camera 0
  // FORMAT.md 2 gives raw PAF values 0.05..1.16; the files hold up to 1.16096 in camera 0
  // (1.16 rounded) and up to 1.18494 in camera 1, so camera 0 gets the documented bound and
  // the others a slightly wider one.
  const double paf_min = std::pow(0.05, 0.2), paf_max0 = std::pow(1.165, 0.2), paf_max = std::pow(1.19, 0.2);
  int bad_paf = 0, bad_pixel = 0;
  for (const FrameDetections& frame : seq) {
    ASSERT_EQ(frame.size(), 5u);
    for (size_t j = 0; j < 25; ++j) ++histogram[frame[0].candidates[j].size()];
    for (size_t v = 0; v < 5; ++v) {
      for (const auto& joint : frame[v].candidates)
        for (const JointCandidate& c : joint)
          bad_pixel += !(c.pixel.x() >= 0 && c.pixel.x() <= 1031 && c.pixel.y() >= 0 && c.pixel.y() <= 775 && c.score >= 0.15);
      for (const Eigen::MatrixXd& m : frame[v].pafs)
        for (Eigen::Index i = 0; i < m.size(); ++i) bad_paf += !(m(i) == 0.0 || (m(i) >= paf_min && m(i) <= (v == 0 ? paf_max0 : paf_max)));
    }
  }
  EXPECT_EQ(bad_paf, 0);
  EXPECT_EQ(bad_pixel, 0);
  const std::map<size_t, int> expected = {{0, 103}, {1, 1271}, {2, 3422}, {3, 2015}, {4, 701}, {5, 13}};
  EXPECT_EQ(histogram, expected);
}

// An OpenPose BODY25 file with two people; person 0 lacks the MidHip.
std::string OpenPoseJson() {
  nlohmann::json people = nlohmann::json::array();
  for (int p = 0; p < 2; ++p) {
    std::vector<double> kp(75, 0.0);
    for (int j = 0; j < 25; ++j) {
      if (p == 0 && j == 8) continue;
      kp[3 * j] = 10.0 * j + p;
      kp[3 * j + 1] = 100.0 + p;
      kp[3 * j + 2] = 0.5 + 0.01 * j;
    }
    people.push_back({{"person_id", {-1}}, {"pose_keypoints_2d", kp}});
  }
  return nlohmann::json{{"version", 1.3}, {"people", people}}.dump(1);
}

TEST(IoDetectionTest, OpenPoseJsonGivesCandidatesAndPersonPafs) {
  ScratchDir dir;
  const ViewDetections v = LoadOpenPoseJson(dir.Write("f_keypoints.json", OpenPoseJson()), Body25Layout());
  ASSERT_EQ(v.candidates.size(), 25u);
  EXPECT_EQ(v.candidates[8].size(), 1u);  // only person 1 has a MidHip
  ASSERT_EQ(v.candidates[1].size(), 2u);
  EXPECT_NEAR(v.candidates[1][1].pixel.x(), 11.0, 1e-12);
  EXPECT_NEAR(v.candidates[1][1].score, 0.51, 1e-12);
  // PAF 0 Neck-MidHip: only person 1's neck (candidate 1) links to the single MidHip.
  ASSERT_EQ(v.pafs[0].rows(), 2);
  ASSERT_EQ(v.pafs[0].cols(), 1);
  EXPECT_EQ(v.pafs[0](0, 0), 0.0);
  EXPECT_EQ(v.pafs[0](1, 0), 1.0);
  // PAF 7 Neck-RShoulder: identity, one link per person.
  EXPECT_TRUE(v.pafs[7].isApprox(Eigen::MatrixXd::Identity(2, 2)));
}

TEST(IoDetectionTest, OpenPoseJsonErrorsNameFileAndField) {
  ScratchDir dir;
  const std::string good = OpenPoseJson();
  auto load = [&](const std::string& name, const std::string& text) { return LoadOpenPoseJson(dir.Write(name, text), Body25Layout()); };
  EXPECT_IO_ERROR(load("trunc.json", good.substr(0, good.size() / 2)), AllOf(HasSubstr("trunc.json"), HasSubstr("invalid JSON")));
  nlohmann::json doc = nlohmann::json::parse(good);
  nlohmann::json bad = doc;
  bad["people"][1]["pose_keypoints_2d"].erase(0);
  EXPECT_IO_ERROR(load("count.json", bad.dump()),
                  AllOf(HasSubstr("count.json: people[1].pose_keypoints_2d: expected 75 values"), HasSubstr("found 74")));
  bad = doc;
  bad["people"][0]["pose_keypoints_2d"][4] = "nan";
  EXPECT_IO_ERROR(load("nan.json", bad.dump()), AllOf(HasSubstr("nan.json: people[0].pose_keypoints_2d[4]"), HasSubstr("expected a number")));
  bad = doc;
  bad["people"][0]["pose_keypoints_2d"][5] = 1.5;
  EXPECT_IO_ERROR(load("range.json", bad.dump()),
                  AllOf(HasSubstr("range.json: people[0].pose_keypoints_2d[5]: confidence of joint 1 (Neck) is 1.5"), HasSubstr("[0, 1]")));
  bad = doc;
  bad["people"][1].erase("pose_keypoints_2d");
  EXPECT_IO_ERROR(load("missing.json", bad.dump()), HasSubstr("missing.json: people[1]: missing field \"pose_keypoints_2d\""));
  EXPECT_IO_ERROR(load("nopeople.json", "{}"), HasSubstr("nopeople.json: missing field \"people\""));
}

// One person per view whose Nose x is `x`: tells frames apart after loading.
std::string OnePersonJson(double x, int people = 1) {
  nlohmann::json all = nlohmann::json::array();
  for (int p = 0; p < people; ++p) {
    std::vector<double> kp(75, 0.0);
    kp[0] = x + p;
    kp[1] = 10;
    kp[2] = p == 0 ? 0.9 : 0.1 + 0.7 * p / people;  // person 0 is the most confident
    kp[3] = x + p;  // Neck, as confident as the Nose, so both keep the same people
    kp[4] = 20;
    kp[5] = kp[2];
    all.push_back({{"pose_keypoints_2d", kp}});
  }
  return nlohmann::json{{"people", all}}.dump();
}

// Issue 18: files named 0..19 without zero padding were read as 0, 1, 10, 11, ..., 2.
TEST(IoDetectionTest, OpenPoseFramesAreOrderedByTheirNumber) {
  ScratchDir dir;
  for (int f = 0; f < 20; ++f) dir.Write("op/A/" + std::to_string(f) + "_keypoints.json", OnePersonJson(f));
  const std::vector<std::vector<ViewDetections>> streams = LoadDetectionStreams(dir.Path("op"), {TestCamera("A")});
  ASSERT_EQ(streams[0].size(), 20u);
  for (int f = 0; f < 20; ++f) {
    ASSERT_EQ(streams[0][f].candidates[0].size(), 1u);
    EXPECT_EQ(streams[0][f].candidates[0][0].pixel.x(), f) << "frame " << f;
  }
}

// Issue 18: 1000 people per view made association take 10 s a frame.
TEST(IoDetectionTest, OpenPoseCandidatesPerJointAreCappedKeepingTheMostConfident) {
  ScratchDir dir;
  int dropped = -1;
  const ViewDetections v = LoadOpenPoseJson(dir.Write("crowd_keypoints.json", OnePersonJson(0, 1000)), Body25Layout(), &dropped);
  EXPECT_EQ(dropped, 2 * (1000 - kMaxCandidatesPerJoint));
  ASSERT_EQ(v.candidates[0].size(), static_cast<size_t>(kMaxCandidatesPerJoint));
  EXPECT_EQ(v.candidates[0][0].score, 0.9);  // the most confident first
  for (const JointCandidate& c : v.candidates[0]) EXPECT_TRUE(c.score == 0.9 || c.score >= 0.1 + 0.7 * 936 / 1000.0);
  // The kept candidates keep their person links: PAF Neck-Nose is the identity.
  const int limb = [] {
    for (int k = 0; k < Body25Layout().limb_count(); ++k)
      if (Body25Layout().limbs[k] == std::pair<int, int>{1, 0}) return k;
    return -1;
  }();
  ASSERT_GE(limb, 0);
  EXPECT_TRUE(v.pafs[limb].isApprox(Eigen::MatrixXd::Identity(kMaxCandidatesPerJoint, kMaxCandidatesPerJoint)));
  dropped = -1;
  LoadOpenPoseJson(dir.Write("few_keypoints.json", OnePersonJson(0, 3)), Body25Layout(), &dropped);
  EXPECT_EQ(dropped, 0);
}

TEST(IoDetectionTest, SequenceFromOpenPoseFoldersAndErrors) {
  ScratchDir dir;
  const std::vector<Camera> cams = {TestCamera("A"), TestCamera("B")};
  for (const char* cam : {"A", "B"})
    for (const char* f : {"000001_keypoints.json", "000000_keypoints.json"}) dir.Write(std::string("op/") + cam + "/" + f, OpenPoseJson());
  dir.Write("op/A/notes.txt", "ignored");
  const std::vector<FrameDetections> seq = LoadDetectionSequence(dir.Path("op"), cams);
  ASSERT_EQ(seq.size(), 2u);
  ASSERT_EQ(seq[1].size(), 2u);
  EXPECT_EQ(seq[1][1].candidates[1].size(), 2u);
  // Frame count mismatch names both counts.
  dir.Write("op/B/000002_keypoints.json", OpenPoseJson());
  EXPECT_IO_ERROR(LoadDetectionSequence(dir.Path("op"), cams),
                  AllOf(HasSubstr("camera \"A\" has 2 frames"), HasSubstr("camera \"B\" has 3")));
  // Unsynchronised streams load as they are, each camera with its own count.
  const std::vector<std::vector<ViewDetections>> streams = LoadDetectionStreams(dir.Path("op"), cams);
  ASSERT_EQ(streams.size(), 2u);
  EXPECT_EQ(streams[0].size(), 2u);
  EXPECT_EQ(streams[1].size(), 3u);
  // A missing camera names the expected file.
  dir.Write("txt/A.txt", File(1));
  EXPECT_IO_ERROR(LoadDetectionSequence(dir.Path("txt"), cams), AllOf(HasSubstr("B.txt"), HasSubstr("not found")));
  dir.Write("txt/B.txt", File(2));
  EXPECT_IO_ERROR(LoadDetectionSequence(dir.Path("txt"), cams), AllOf(HasSubstr("1 frames"), HasSubstr("2")));
  dir.Write("txt/B.txt", File(1));
  EXPECT_EQ(LoadDetectionSequence(dir.Path("txt"), cams).size(), 1u);
  // An OpenPose file with COCO-18 values is rejected with a hint.
  nlohmann::json coco = nlohmann::json::parse(OpenPoseJson());
  coco["people"][0]["pose_keypoints_2d"] = std::vector<double>(54, 0.0);
  dir.Write("coco/A/0_keypoints.json", coco.dump());
  dir.Write("coco/B/0_keypoints.json", coco.dump());
  EXPECT_IO_ERROR(LoadDetectionSequence(dir.Path("coco"), cams), AllOf(HasSubstr("0_keypoints.json"), HasSubstr("COCO-18")));
  EXPECT_IO_ERROR(LoadDetectionSequence(dir.Path("nothing"), cams), HasSubstr("nothing"));
}

}  // namespace
}  // namespace tcap
