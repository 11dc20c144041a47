#include "fusion/export/trc_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "fusion/export/marker_track.h"
#include "tests/fusion/export/synthetic_run.h"
#include "tests/support/io_test_util.h"

namespace tcap::exporter {
namespace {

using testing_io::ReadText;
using testing_io::ScratchDir;

std::vector<std::string> Split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.push_back("");
  return fields;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines = Split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();  // the last line's newline
  return lines;
}

/// Two markers over three frames; the second marker is missing in frame 1.
MarkerTrack SmallTrack() {
  MarkerTrack m;
  m.person_id = 2;
  m.first_frame = 4;
  m.names = {"Nose", "Neck"};
  Eigen::Matrix4Xd f(4, 2);
  f << 1, 4, 2, 5, 3, 6, 1, 0.5;  // columns (1, 2, 3) and (4, 5, 6)
  m.frames = {f, f, f};
  m.frames[1](3, 1) = 0.0;
  return m;
}

TEST(TrcWriter, WritesPose2SimsHeader) {
  const std::vector<std::string> lines = Lines(TrcText(SmallTrack(), 60.0, "person_2.trc"));
  ASSERT_GE(lines.size(), 8u);
  EXPECT_EQ(lines[0], "PathFileType\t4\t(X/Y/Z)\tperson_2.trc");
  EXPECT_EQ(lines[1], "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames");
  EXPECT_EQ(lines[2], "60\t60\t3\t2\tm\t60\t5\t3");
  EXPECT_EQ(lines[3], "Frame#\tTime\tNose\t\t\tNeck\t\t");
  EXPECT_EQ(lines[4], "\t\tX1\tY1\tZ1\tX2\tY2\tZ2");
}

TEST(TrcWriter, RowsAreYUpWithEmptyFieldsForMissingMarkers) {
  const std::vector<std::string> lines = Lines(TrcText(SmallTrack(), 50.0, "a.trc", {.units_per_metre = 1000.0}));
  EXPECT_EQ(Split(lines[2], '\t')[4], "mm");
  // Frame# is the run frame + 1, Time the run frame / fps; (x, y, z) -> (y, z, x).
  EXPECT_EQ(lines[5], "5\t0.080000\t2000.000000\t3000.000000\t1000.000000\t5000.000000\t6000.000000\t4000.000000");
  EXPECT_EQ(lines[6], "6\t0.100000\t2000.000000\t3000.000000\t1000.000000\t\t\t");
  EXPECT_EQ(Split(lines[6], '\t').size(), 8u);
}

TEST(TrcWriter, ASyntheticRunsFileHoldsItsKeypointsFrameByFrame) {
  ScratchDir dir;
  testing_export::WriteSyntheticRun(dir.Path("run"), {.frames = 10, .fps = 30.0, .frames_absent = {0, 6}});
  const std::map<int, PersonTrack> tracks = ReadPersonTracks(dir.Path("run"));
  const MarkerTrack markers = MarkersOfPerson(tracks.at(0));
  ASSERT_EQ(markers.marker_count(), 25);
  EXPECT_EQ(markers.names[4], "RWrist");
  WriteTrc(dir.Path("p0.trc"), markers, 30.0);
  const std::vector<std::string> lines = Lines(ReadText(dir.Path("p0.trc")));
  ASSERT_EQ(lines.size(), 5u + 9u);  // frames 1..9
  EXPECT_EQ(lines[0], "PathFileType\t4\t(X/Y/Z)\tp0.trc");
  for (int f = 1; f < 10; ++f) {
    const std::vector<std::string> row = Split(lines[5 + f - 1], '\t');
    ASSERT_EQ(row.size(), 2u + 3 * 25) << f;
    EXPECT_EQ(row[0], std::to_string(f + 1));
    if (f == 6) {  // absent: every marker empty
      EXPECT_EQ(row[2], "");
      EXPECT_EQ(row.back(), "");
      continue;
    }
    const std::vector<Skeleton3D> truth = ReadKeypoints3D(dir.Path("run/keypoints3d/" + Keypoints3DFileName(f)));
    for (int k = 0; k < 25; ++k) {
      const Eigen::Vector3d p = truth[0].joints.col(k).head<3>();
      EXPECT_NEAR(std::stod(row[2 + 3 * k]), p.y(), 1e-6);
      EXPECT_NEAR(std::stod(row[3 + 3 * k]), p.z(), 1e-6);
      EXPECT_NEAR(std::stod(row[4 + 3 * k]), p.x(), 1e-6);
    }
  }
}

TEST(TrcWriter, BadInputNamesTheProblem) {
  EXPECT_THROW(TrcText(SmallTrack(), 0.0, "a.trc"), std::invalid_argument);
  EXPECT_THAT([] { TrcText(SmallTrack(), 30.0, "a.trc", {.units_per_metre = 12.0}); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("units_per_metre")));
  PersonTrack coco;
  coco.id = 3;
  coco.frames.push_back({Skeleton3D{3, Eigen::Matrix4Xd::Ones(4, 17)}, std::nullopt});
  EXPECT_EQ(MarkersOfPerson(coco).names[0], "Nose");
  coco.frames[0].skeleton->joints = Eigen::Matrix4Xd::Ones(4, 18);
  EXPECT_THAT([&] { MarkersOfPerson(coco); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("person 3: skeletons of 18 keypoints")));
}

}  // namespace
}  // namespace tcap::exporter
