#include "fusion/output/smpl_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "common/io/io_error.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing_io::ReadText;
using testing_io::ScratchDir;
using nlohmann::json;

/// A person with every parameter random (so that a swapped field cannot go unnoticed) and
/// joints whose pelvis is rest_pelvis + transl, as BodyModel::Pose would give.
FittedPerson RandomPerson(int id, unsigned seed, bool with_keypoints, const Eigen::Vector3d& rest_pelvis) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random = [&](auto& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = u(rng);
  };
  FittedPerson p;
  p.id = id;
  random(p.params.pose);
  random(p.params.transl);
  random(p.params.betas);
  random(p.params.expression);
  p.joints.resize(3, smplx::kJointCount);
  random(p.joints);
  p.joints.col(0) = rest_pelvis + p.params.transl;
  if (with_keypoints) {
    for (int k = 0; k < 25 + 42 + 68; ++k) p.keypoints.emplace_back(u(rng), u(rng), u(rng), 0.5 + 0.5 * u(rng));
  }
  return p;
}

const Eigen::Vector3d kRestPelvis(0.003, -0.35, 0.012);  // about SMPL-X's neutral rest pelvis

Eigen::Matrix3d Rotation(const Eigen::Vector3d& axis_angle) {
  return Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()).toRotationMatrix();
}

std::vector<double> Values(const json& array) { return array.get<std::vector<double>>(); }

TEST(SmplWriter, FramePathHasSixDigitsUnderSmpl) {
  EXPECT_EQ(SmplFramePath("out", 7), "out/smpl/000007.json");
  EXPECT_EQ(SmplFramePath("/a/b", 123456), "/a/b/smpl/123456.json");
  EXPECT_THROW(SmplFramePath("out", -1), IoError);
}

TEST(SmplWriter, RoundTripIsExact) {
  ScratchDir scratch;
  const std::vector<FittedPerson> people = {RandomPerson(3, 1, true, kRestPelvis),
                                            RandomPerson(8, 2, false, kRestPelvis)};
  const std::string dir = scratch.Path("run/output");  // created by the writer
  WriteSmplFrame(dir, 42, people);
  const std::string path = dir + "/smpl/000042.json";
  ASSERT_TRUE(std::filesystem::exists(path));
  const std::vector<FittedPerson> back = ReadSmplFrame(path);
  ASSERT_EQ(back.size(), people.size());
  for (size_t i = 0; i < people.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(back[i].id, people[i].id);
    EXPECT_EQ(back[i].params.pose, people[i].params.pose);  // doubles are written with round-trip precision
    EXPECT_EQ(back[i].params.transl, people[i].params.transl);
    EXPECT_EQ(back[i].params.betas, people[i].params.betas);
    EXPECT_EQ(back[i].params.expression, people[i].params.expression);
    EXPECT_EQ(back[i].joints, people[i].joints);
    ASSERT_EQ(back[i].keypoints.size(), people[i].keypoints.size());
    for (size_t k = 0; k < people[i].keypoints.size(); ++k) EXPECT_EQ(back[i].keypoints[k], people[i].keypoints[k]);
  }
  WriteSmplFrame(dir, 0, {});  // a frame without people is an empty list
  EXPECT_TRUE(ReadSmplFrame(dir + "/smpl/000000.json").empty());
}

TEST(SmplWriter, EasyMocapFieldsHaveTheirExactLayout) {
  ScratchDir scratch;
  const FittedPerson person = RandomPerson(5, 3, true, kRestPelvis);
  const BodyModelParams& q = person.params;
  WriteSmplFrame(scratch.Path(""), 1, {person});
  const json doc = json::parse(ReadText(scratch.Path("smpl/000001.json")));
  ASSERT_TRUE(doc.is_array());
  ASSERT_EQ(doc.size(), 1u);
  const json& p = doc[0];
  EXPECT_EQ(p["id"], 5);

  // poses: [[165]], joints 0..54 in SMPL-X full_pose order, the global part zero.
  ASSERT_EQ(p["poses"].size(), 1u);
  const std::vector<double> poses = Values(p["poses"][0]);
  ASSERT_EQ(poses.size(), 165u);
  EXPECT_EQ(poses[0], 0.0);
  EXPECT_EQ(poses[1], 0.0);
  EXPECT_EQ(poses[2], 0.0);
  for (int j = 1; j < smplx::kJointCount; ++j) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(poses[3 * j + a], q.pose(a, j)) << "joint " << j;
  }
  // Rh = global_orient, shapes = betas, all [[...]].
  ASSERT_EQ(p["Rh"].size(), 1u);
  EXPECT_EQ(Values(p["Rh"][0]), Values(p["global_orient"]));
  EXPECT_EQ(Values(p["global_orient"]), std::vector<double>(q.pose.col(0).data(), q.pose.col(0).data() + 3));
  EXPECT_EQ(Values(p["shapes"][0]), Values(p["betas"]));
  EXPECT_EQ(Values(p["betas"]).size(), 10u);
  EXPECT_EQ(Values(p["expression"][0]).size(), 10u);
  ASSERT_EQ(p["Th"].size(), 1u);
  EXPECT_EQ(Values(p["Th"][0]).size(), 3u);

  // The smplx-style named arrays and their sizes.
  EXPECT_EQ(Values(p["body_pose"]).size(), 63u);
  EXPECT_EQ(Values(p["left_hand_pose"]).size(), 45u);
  EXPECT_EQ(Values(p["right_hand_pose"]).size(), 45u);
  EXPECT_EQ(Values(p["body_pose"])[0], q.pose(0, 1));
  EXPECT_EQ(Values(p["left_hand_pose"])[0], q.pose(0, smplx::kLeftIndex1));
  EXPECT_EQ(Values(p["right_hand_pose"])[44], q.pose(2, smplx::kRightThumb3));
  EXPECT_EQ(Values(p["jaw_pose"])[1], q.pose(1, smplx::kJaw));
  EXPECT_EQ(Values(p["leye_pose"])[2], q.pose(2, smplx::kLeftEye));
  EXPECT_EQ(Values(p["reye_pose"])[0], q.pose(0, smplx::kRightEye));
  EXPECT_EQ(Values(p["transl"]), std::vector<double>(q.transl.data(), q.transl.data() + 3));
  ASSERT_EQ(p["joints3d"].size(), 55u);
  EXPECT_EQ(Values(p["joints3d"][54]).size(), 3u);
  ASSERT_EQ(p["keypoints3d"].size(), person.keypoints.size());
  EXPECT_EQ(Values(p["keypoints3d"][0]).size(), 4u);
}

// EasyMocap places a point v as R v + Th; SMPL-X as R (v - J0) + J0 + transl. The written Th
// must make the two agree for every v.
TEST(SmplWriter, ThPlacesTheBodyLikeSmplxTransl) {
  ScratchDir scratch;
  const FittedPerson person = RandomPerson(1, 4, false, kRestPelvis);
  WriteSmplFrame(scratch.Path(""), 2, {person});
  const json doc = json::parse(ReadText(scratch.Path("smpl/000002.json")));
  const std::vector<double> th_values = Values(doc[0]["Th"][0]);
  const Eigen::Vector3d th(th_values[0], th_values[1], th_values[2]);
  const Eigen::Matrix3d R = Rotation(person.params.pose.col(0));
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0.8, -0.2), kRestPelvis}) {
    const Eigen::Vector3d smplx = R * (v - kRestPelvis) + kRestPelvis + person.params.transl;
    EXPECT_LT((R * v + th - smplx).norm(), 1e-12);
  }
  EXPECT_GT((th - person.params.transl).norm(), 0.05) << "Th differs from transl for a rotated body";
  EXPECT_LT((EasyMocapTh(person.params, person.joints.col(0)) - th).norm(), 1e-15);

  // Without a global rotation Th is transl.
  BodyModelParams upright = person.params;
  upright.pose.col(0).setZero();
  EXPECT_LT((EasyMocapTh(upright, kRestPelvis + upright.transl) - upright.transl).norm(), 1e-15);
}

TEST(SmplWriter, RewritingReplacesTheFileAndLeavesNoTemporaryFiles) {
  ScratchDir scratch;
  WriteSmplFrame(scratch.Path(""), 3, {RandomPerson(1, 5, false, kRestPelvis)});
  WriteSmplFrame(scratch.Path(""), 3, {RandomPerson(2, 6, false, kRestPelvis), RandomPerson(4, 7, true, kRestPelvis)});
  const std::vector<FittedPerson> back = ReadSmplFrame(scratch.Path("smpl/000003.json"));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].id, 4);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scratch.Path("smpl"))) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "000003.json");
  }
  EXPECT_EQ(files, 1);
}

TEST(SmplWriter, BadInputIsRejectedNamingThePersonAndFieldAndWritesNothing) {
  ScratchDir scratch;
  const std::string dir = scratch.Path("");
  const std::string path = scratch.Path("smpl/000009.json");
  FittedPerson nan_betas = RandomPerson(5, 8, false, kRestPelvis);
  nan_betas.params.betas(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_IO_ERROR(WriteSmplFrame(dir, 9, {RandomPerson(1, 9, false, kRestPelvis), nan_betas}),
                  AllOf(HasSubstr(path), HasSubstr("[1] (id 5).shapes[0][3]"), HasSubstr("non-finite")));
  FittedPerson few_joints = RandomPerson(6, 10, false, kRestPelvis);
  few_joints.joints.conservativeResize(3, 25);
  EXPECT_IO_ERROR(WriteSmplFrame(dir, 9, {few_joints}), AllOf(HasSubstr("joints3d"), HasSubstr("3 x 25")));
  FittedPerson nan_keypoint = RandomPerson(7, 11, true, kRestPelvis);
  nan_keypoint.keypoints[4](2) = std::numeric_limits<double>::infinity();
  EXPECT_IO_ERROR(WriteSmplFrame(dir, 9, {nan_keypoint}), HasSubstr("keypoints3d[4][2]"));
  EXPECT_IO_ERROR(WriteSmplFrame(dir, 9, {RandomPerson(2, 12, false, kRestPelvis), RandomPerson(2, 13, false, kRestPelvis)}),
                  AllOf(HasSubstr("[1] (id 2).id"), HasSubstr("earlier person")));
  EXPECT_FALSE(std::filesystem::exists(path));
}

/// A valid two-person file, as JSON, for the reader's error tests to corrupt.
json ValidDocument(const ScratchDir& scratch) {
  WriteSmplFrame(scratch.Path("valid"), 0,
                 {RandomPerson(1, 14, true, kRestPelvis), RandomPerson(2, 15, false, kRestPelvis)});
  return json::parse(ReadText(scratch.Path("valid/smpl/000000.json")));
}

TEST(SmplReader, MalformedFilesAreRejectedNamingTheField) {
  ScratchDir scratch;
  const json valid = ValidDocument(scratch);
  auto read_error = [&](const json& doc) {
    const std::string path = scratch.Write("bad.json", doc.dump());
    try {
      ReadSmplFrame(path);
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json doc = valid;
  doc[1].erase("betas");
  EXPECT_THAT(read_error(doc), AllOf(HasSubstr("bad.json: [1]: missing field \"betas\"")));
  doc = valid;
  doc[0]["body_pose"].erase(doc[0]["body_pose"].begin());
  EXPECT_THAT(read_error(doc), HasSubstr("[0].body_pose: expected 63 numbers"));
  doc = valid;
  doc[0]["poses"] = doc[0]["poses"][0];  // not nested in [[...]]
  EXPECT_THAT(read_error(doc), HasSubstr("[0].poses: expected a list holding one array of 165 numbers"));
  doc = valid;
  doc[0]["Rh"][0].push_back(0.0);
  EXPECT_THAT(read_error(doc), HasSubstr("[0].Rh[0]: expected 3 numbers"));
  doc = valid;
  doc[1]["transl"][1] = "x";
  EXPECT_THAT(read_error(doc), HasSubstr("[1].transl[1]: expected a number"));
  doc = valid;
  doc[1]["joints3d"][4] = {1.0, 2.0};
  EXPECT_THAT(read_error(doc), HasSubstr("[1].joints3d[4]: expected 3 numbers"));
  doc = valid;
  doc[1]["joints3d"].erase(doc[1]["joints3d"].begin());
  EXPECT_THAT(read_error(doc), HasSubstr("[1].joints3d: expected a list of 55"));
  doc = valid;
  doc[0]["keypoints3d"][7] = {1.0, 2.0, 3.0};
  EXPECT_THAT(read_error(doc), HasSubstr("[0].keypoints3d[7]: expected 4 numbers"));
  doc = valid;
  doc[0]["expression"] = json::array();
  EXPECT_THAT(read_error(doc), HasSubstr("[0].expression: expected a list holding one array of 10 numbers"));
  doc = valid;
  doc[1]["id"] = 1;
  EXPECT_THAT(read_error(doc), HasSubstr("[1].id: id 1 is used twice"));
  doc = valid;
  doc[0]["id"] = 1.5;
  EXPECT_THAT(read_error(doc), HasSubstr("[0].id: expected an integer"));
  EXPECT_THAT(read_error(json::object()), HasSubstr("expected a JSON list of people"));
  EXPECT_THAT(read_error(json::array({3})), HasSubstr("[0]: expected an object"));

  EXPECT_IO_ERROR(ReadSmplFrame(scratch.Write("truncated.json", valid.dump().substr(0, 100))),
                  AllOf(HasSubstr("truncated.json"), HasSubstr("invalid JSON")));
  EXPECT_IO_ERROR(ReadSmplFrame(scratch.Path("missing.json")), HasSubstr("missing.json"));
}

}  // namespace
}  // namespace tcap
