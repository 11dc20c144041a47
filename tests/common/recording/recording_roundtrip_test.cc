#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/io/io_error.h"
#include "common/recording/recording_format.h"
#include "tests/common/recording/recording_test_util.h"

namespace tcap {
namespace {

using ::testing::HasSubstr;
using testing_rec::Bits;
using testing_rec::ExpectSamePeople;
using testing_rec::ExpectSameView;
using testing_rec::ScratchDir;
using testing_rec::Shelf;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void ExpectSameCamera(const Camera& a, const Camera& b) {
  EXPECT_EQ(a.name(), b.name());
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  for (int i = 0; i < 9; ++i) EXPECT_EQ(Bits(a.K().data()[i]), Bits(b.K().data()[i])) << a.name();
  for (int i = 0; i < 9; ++i) EXPECT_EQ(Bits(a.R().data()[i]), Bits(b.R().data()[i])) << a.name();
  for (int i = 0; i < 3; ++i) EXPECT_EQ(Bits(a.t()[i]), Bits(b.t()[i])) << a.name();
  ASSERT_EQ(a.distortion().size(), b.distortion().size());
  for (std::size_t i = 0; i < a.distortion().size(); ++i) EXPECT_EQ(Bits(a.distortion()[i]), Bits(b.distortion()[i]));
}

// The whole Shelf sequence (301 frames x 5 cameras) written and read back: every
// candidate, score and PAF entry bit for bit. Written without a disk sync per record: on a
// busy disk 1505 fdatasyncs alone can take seconds, and durability is not what this checks.
TEST(RecordingRoundTrip, ShelfDetectionsAreBitExact) {
  const auto& shelf = Shelf();
  ASSERT_EQ(shelf.frames.size(), 301u);
  ASSERT_EQ(shelf.cameras.size(), 5u);
  ScratchDir dir;
  const std::string path = dir.Path("shelf.tcaprec");

  auto t0 = std::chrono::steady_clock::now();
  {
    RecordingWriter writer(path, shelf.cameras, Body25Layout(), {.sync_every_record = false});
    for (int f = 0; f < 301; ++f)
      for (int c = 0; c < 5; ++c)
        writer.Append(c, f, testing_rec::CaptureNs(f), testing_rec::SendNs(f, c), shelf.frames[f][c]);
    EXPECT_EQ(writer.sample_count(), 1505u);
    EXPECT_TRUE(std::filesystem::exists(path + ".index-part"));  // the index waits on disk, not in memory
    writer.Close();
    EXPECT_FALSE(writer.is_open());
    EXPECT_FALSE(std::filesystem::exists(path + ".index-part"));
  }
  const double write_s = Seconds(t0);
  const double mb = std::filesystem::file_size(path) / 1e6;

  t0 = std::chrono::steady_clock::now();
  const RecordingReader reader(path);
  const std::vector<FrameDetections> frames = reader.DetectionsByFrame();
  const double read_s = Seconds(t0);
  std::printf("[ shelf    ] %.2f MB, write %.3f s (%.1f MB/s, no per-record sync), read %.3f s (%.1f MB/s)\n", mb,
              write_s, mb / write_s, read_s, mb / read_s);

  EXPECT_TRUE(reader.used_index());
  EXPECT_TRUE(reader.warnings().empty());
  EXPECT_EQ(reader.format_version(), kRecordingFormatVersion);
  EXPECT_FALSE(reader.tcap_version().empty());
  EXPECT_GT(reader.creation_time_ns(), 0);
  EXPECT_EQ(reader.layout().name, "BODY25");
  EXPECT_EQ(reader.layout().joint_names, Body25Layout().joint_names);
  EXPECT_EQ(reader.layout().limbs, Body25Layout().limbs);
  EXPECT_EQ(reader.layout().parents, Body25Layout().parents);
  ASSERT_EQ(reader.cameras().size(), 5u);
  for (int c = 0; c < 5; ++c) ExpectSameCamera(reader.cameras()[c], shelf.cameras[c]);

  ASSERT_EQ(frames.size(), 301u);
  const std::vector<std::int64_t> ids = reader.DetectionFrameIds();
  for (int f = 0; f < 301; ++f) {
    ASSERT_EQ(ids[f], f);
    ASSERT_EQ(frames[f].size(), 5u);
    for (int c = 0; c < 5; ++c)
      ExpectSameView(frames[f][c], shelf.frames[f][c], "frame " + std::to_string(f) + " camera " + std::to_string(c));
  }

  const std::vector<RecordedSampleInfo> samples = reader.Samples();
  ASSERT_EQ(samples.size(), 1505u);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int f = static_cast<int>(i / 5), c = static_cast<int>(i % 5);
    EXPECT_EQ(samples[i].kind, RecordedSampleKind::kBodyDetections);
    EXPECT_EQ(samples[i].frame_id, f);
    EXPECT_EQ(samples[i].camera_index, c);
    EXPECT_EQ(samples[i].capture_time_ns, testing_rec::CaptureNs(f));
    EXPECT_EQ(samples[i].send_time_ns, testing_rec::SendNs(f, c));
    if (i > 0) {
      EXPECT_EQ(samples[i].byte_offset, samples[i - 1].byte_offset + samples[i - 1].byte_size);
    }
  }
  ExpectSameView(reader.DetectionsOfFrame(150)[3], shelf.frames[150][3], "random access frame 150");

  const RecordingSequence seq = ReadRecordingSequence(path);
  EXPECT_EQ(seq.cameras.size(), 5u);
  EXPECT_EQ(seq.frames.size(), 301u);
  EXPECT_EQ(seq.frame_ids.back(), 300);
  EXPECT_TRUE(seq.warnings.empty());
  ExpectSameView(seq.frames[300][4], shelf.frames[300][4], "sequence frame 300");
}

// The default options sync every record; a few records are enough to see that path work.
TEST(RecordingRoundTrip, DefaultSyncingWriterProducesTheSameFile) {
  ScratchDir dir;
  const std::string synced = dir.Path("synced.tcaprec"), unsynced = dir.Path("unsynced.tcaprec");
  for (const auto& [path, sync] : {std::pair{synced, true}, std::pair{unsynced, false}}) {
    RecordingWriter writer(path, Shelf().cameras, Body25Layout(),
                           sync ? RecordingWriterOptions{} : RecordingWriterOptions{false});
    for (int c = 0; c < 5; ++c) writer.Append(c, 3, 30, 31, Shelf().frames[3][c]);
    writer.Append(3, 30, 32, testing_rec::TestPeople(3));
    writer.Close();
  }
  // Identical apart from the header's creation time, so compare what a reader sees.
  const RecordingReader a(synced), b(unsynced);
  EXPECT_TRUE(a.used_index());
  EXPECT_TRUE(a.warnings().empty());
  EXPECT_EQ(std::filesystem::file_size(synced), std::filesystem::file_size(unsynced));
  for (int c = 0; c < 5; ++c) ExpectSameView(a.DetectionsOfFrame(3)[c], b.DetectionsOfFrame(3)[c], "synced");
}

TEST(RecordingRoundTrip, SkeletonsAreBitExactIncludingSpecialValues) {
  ScratchDir dir;
  const std::string path = dir.Path("skeletons.tcaprec");
  const double nan_payload = std::bit_cast<double>(std::uint64_t{0x7ff8'0000'dead'beefULL});
  std::vector<std::vector<Skeleton3D>> written;
  {
    RecordingWriter writer(path, Shelf().cameras, Body25Layout(), {false});
    for (int f = 0; f < 4; ++f) {
      std::vector<Skeleton3D> people = testing_rec::TestPeople(f);
      if (f == 1) {
        people[0].joints(0, 0) = -0.0;
        people[0].joints(1, 0) = nan_payload;
        people[0].joints(2, 0) = std::numeric_limits<double>::denorm_min();
        people[0].joints(3, 0) = -std::numeric_limits<double>::infinity();
        people[1].id = -7;
      }
      if (f == 2) people.clear();  // a frame without people is still a sample
      if (f == 3) people[1].joints.resize(4, 0);
      writer.Append(f, testing_rec::CaptureNs(f), -5 - f, people);
      written.push_back(people);
    }
  }  // the destructor closes the file
  const RecordingReader reader(path);
  EXPECT_TRUE(reader.used_index());
  const std::vector<RecordedSkeletons> read = reader.Skeletons();
  ASSERT_EQ(read.size(), 4u);
  for (int f = 0; f < 4; ++f) {
    EXPECT_EQ(read[f].frame_id, f);
    EXPECT_EQ(read[f].capture_time_ns, testing_rec::CaptureNs(f));
    EXPECT_EQ(read[f].publish_time_ns, -5 - f);
    ExpectSamePeople(read[f].people, written[f], "frame " + std::to_string(f));
  }
  EXPECT_EQ(Bits(read[1].people[0].joints(1, 0)), Bits(nan_payload));
  EXPECT_TRUE(reader.DetectionsByFrame().empty());
}

// Frames come out in frame-id order whatever the arrival order; a camera that sent nothing
// for a frame gets an empty view shaped for the layout; a repeated sample keeps the first.
TEST(RecordingRoundTrip, FramesAreOrderedAndMissingViewsAreEmpty) {
  const auto& shelf = Shelf();
  ScratchDir dir;
  const std::string path = dir.Path("gaps.tcaprec");
  {
    RecordingWriter writer(path, shelf.cameras, Body25Layout(), {false});
    writer.Append(2, 40, 1, 2, shelf.frames[40][2]);
    writer.Append(0, 10, 1, 2, shelf.frames[10][0]);
    writer.Append(4, 40, 1, 2, shelf.frames[40][4]);
    writer.Append(0, 10, 1, 2, shelf.frames[11][0]);  // repeated (frame 10, camera 0)
    writer.Close();
  }
  const RecordingReader reader(path);
  EXPECT_TRUE(reader.used_index());
  EXPECT_TRUE(reader.warnings().empty());
  const std::vector<RecordedSampleInfo> samples = reader.Samples();  // arrival order
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_EQ(samples[0].frame_id, 40);
  EXPECT_EQ(samples[1].frame_id, 10);
  EXPECT_EQ(samples[2].camera_index, 4);
  EXPECT_EQ(reader.DetectionFrameIds(), (std::vector<std::int64_t>{10, 40}));
  const auto frames = reader.DetectionsByFrame();
  ASSERT_EQ(frames.size(), 2u);
  ExpectSameView(frames[0][0], shelf.frames[10][0], "first of the repeated samples");
  ExpectSameView(frames[1][2], shelf.frames[40][2], "frame 40 camera 2");
  ExpectSameView(frames[1][4], shelf.frames[40][4], "frame 40 camera 4");
  for (int c : {1, 2, 3, 4}) ExpectSameView(frames[0][c], ViewDetections::Empty(25, 26), "empty view");
  ExpectSameView(reader.DetectionsOfFrame(40)[3], ViewDetections::Empty(25, 26), "empty view");
  ExpectSameView(reader.DetectionsOfFrame(99)[0], ViewDetections::Empty(25, 26), "frame never sent");
}

TEST(RecordingRoundTrip, WriterRejectsBadSamplesWithoutWritingThem) {
  const auto& shelf = Shelf();
  ScratchDir dir;
  const std::string path = dir.Path("bad.tcaprec");
  RecordingWriter writer(path, shelf.cameras, Body25Layout(), {false});
  EXPECT_THROW(writer.Append(5, 0, 0, 0, shelf.frames[0][0]), std::invalid_argument);
  EXPECT_THROW(writer.Append(-1, 0, 0, 0, shelf.frames[0][0]), std::invalid_argument);
  ViewDetections bad = shelf.frames[0][0];
  bad.pafs[3].resize(bad.pafs[3].rows() + 1, bad.pafs[3].cols());
  try {
    writer.Append(0, 0, 0, 0, bad);
    ADD_FAILURE() << "a misshapen PAF was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("PAF 3"));
  }
  EXPECT_THROW(writer.Append(0, 0, 0, 0, ViewDetections::Empty(18, 26)), std::invalid_argument);
  EXPECT_THROW(writer.Open(path, shelf.cameras, Body25Layout()), std::logic_error);
  writer.Append(1, 0, 0, 0, shelf.frames[0][1]);
  writer.Close();
  const RecordingReader reader(path);
  EXPECT_EQ(reader.sample_count(), 1u);
  EXPECT_TRUE(reader.warnings().empty());
  EXPECT_THROW(writer.Append(0, 0, 0, 0, shelf.frames[0][0]), std::logic_error);
}

// A recording whose writer never closed (the process died): readable up to the last
// record by scanning, with a warning, and the same content as once closed.
TEST(RecordingRoundTrip, UnclosedRecordingIsScanned) {
  ScratchDir dir;
  const std::string path = dir.Path("open.tcaprec"), snapshot = dir.Path("snapshot.tcaprec");
  {
    RecordingWriter writer(path, Shelf().cameras, Body25Layout(), {false});
    for (int c = 0; c < 5; ++c) writer.Append(c, 0, 1, 2, Shelf().frames[0][c]);
    writer.Append(0, 1, 2, testing_rec::TestPeople(0));
    std::filesystem::copy_file(path, snapshot);  // what a crash right now would leave
  }
  const RecordingReader reader(snapshot);
  EXPECT_FALSE(reader.used_index());
  ASSERT_EQ(reader.warnings().size(), 1u);
  EXPECT_THAT(reader.warnings()[0], HasSubstr(snapshot));
  EXPECT_THAT(reader.warnings()[0], HasSubstr("without an index"));
  EXPECT_THAT(reader.warnings()[0], HasSubstr("6 whole samples"));
  const auto frames = reader.DetectionsByFrame();
  ASSERT_EQ(frames.size(), 1u);
  for (int c = 0; c < 5; ++c) ExpectSameView(frames[0][c], Shelf().frames[0][c], "camera " + std::to_string(c));
  ExpectSamePeople(reader.Skeletons().at(0).people, testing_rec::TestPeople(0), "skeletons");
}

TEST(RecordingRoundTrip, ConversionHelpersAreExact) {
  const Camera& camera = Shelf().cameras[2];
  recording::Camera proto;
  CameraToProto(camera, &proto);
  ASSERT_EQ(proto.k_size(), 9);
  EXPECT_EQ(Bits(proto.k(2)), Bits(camera.K()(0, 2)));  // row-major
  EXPECT_EQ(Bits(proto.cam_from_world(3)), Bits(camera.t().x()));
  ExpectSameCamera(CameraFromProto(proto, "test"), camera);
  proto.mutable_k()->RemoveLast();
  try {
    CameraFromProto(proto, "where");
    ADD_FAILURE() << "8 K values were accepted";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("K has 8 values"));
  }

  // Shelf has no lens distortion; a camera with all 8 coefficients checks that field.
  const Camera distorted("lens", camera.K(), camera.cam_from_world(), 640, 480,
                         {-0.21, 0.07, 1e-4, -3e-4, 0.01, 1.0 / 3, -1e-17, 0.002});
  CameraToProto(distorted, &proto);
  ExpectSameCamera(CameraFromProto(proto, "test"), distorted);

  const ViewDetections& view = Shelf().frames[77][1];
  recording::BodyDetections det;
  ViewDetectionsToProto(view, &det);
  ExpectSameView(ViewDetectionsFromProto(det, Body25Layout(), "test"), view, "converted view");
  for (int k = 0; k < det.pafs_size(); ++k) {
    const Eigen::MatrixXd& m = view.pafs[k];
    if (m.rows() > 1 && m.cols() > 1) {
      EXPECT_EQ(Bits(det.pafs(k).values(1)), Bits(m(0, 1))) << "PAF values are row-major";
    }
  }
}

TEST(RecordingRoundTrip, OccupancyPriorsSurviveAndBadOnesAreRefused) {
  ViewDetections view = Shelf().frames[40][0];
  view.tau_person_ids = {7, 3};
  int candidates = 0;
  for (auto& joint : view.candidates) {
    for (JointCandidate& c : joint) {
      c.tau = {1.0f / (3 + candidates), candidates % 2 ? 1.0f : 0.0f};
      ++candidates;
    }
  }
  ASSERT_GT(candidates, 10);
  recording::BodyDetections det;
  ViewDetectionsToProto(view, &det);
  const ViewDetections back = ViewDetectionsFromProto(det, Body25Layout(), "test");
  EXPECT_EQ(back.tau_person_ids, view.tau_person_ids);
  for (size_t j = 0; j < view.candidates.size(); ++j) {
    for (size_t i = 0; i < view.candidates[j].size(); ++i) {
      EXPECT_EQ(back.candidates[j][i].tau, view.candidates[j][i].tau) << "joint " << j << " candidate " << i;
    }
  }

  // A candidate with one tau for two people, and a tau outside [0, 1], name the candidate.
  int joint = 0;
  while (det.joints(joint).candidates_size() == 0) ++joint;
  recording::BodyDetections short_tau = det;
  short_tau.mutable_joints(joint)->mutable_candidates(0)->mutable_tau()->RemoveLast();
  try {
    ViewDetectionsFromProto(short_tau, Body25Layout(), "rec");
    ADD_FAILURE() << "a candidate with one tau for two people was accepted";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("candidate 0 of " + Body25Layout().joint_names[joint] +
                                    " has 1 occupancy priors (tau) but the view names 2 persons"));
  }
  recording::BodyDetections bad_tau = det;
  bad_tau.mutable_joints(joint)->mutable_candidates(0)->set_tau(0, 1.5);
  try {
    ViewDetectionsFromProto(bad_tau, Body25Layout(), "rec");
    ADD_FAILURE() << "tau 1.5 was accepted";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("outside [0, 1]"));
  }
}

}  // namespace
}  // namespace tcap
