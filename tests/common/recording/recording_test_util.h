#pragma once
/// @file Helpers shared by the recording tests: a scratch folder, the Shelf data loaded
/// once, recordings written from it, byte-level file surgery and bit-exact comparisons.

#include "tests/support/io_test_util.h"
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <iterator>
#include <string>
#include <vector>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "common/io/io_error.h"
#include "common/recording/recording_format.h"
#include "common/recording/recording_reader.h"
#include "common/recording/recording_writer.h"
#include "tests/support/error_message.h"

namespace tcap::testing_rec {

/// The message of the IoError `f` throws ("" when it throws none).
template <typename F>
std::string IoErrorOf(F&& f) {
  return tcap::testing::ErrorMessage<IoError>(f);
}

/// Scratch folders: the one helper of the I/O tests.
using testing_io::ScratchDir;

/// The Shelf rig and its 301 x 5 detections, loaded once per test binary (the load is the
/// slowest part of these tests).
struct ShelfData {
  std::vector<Camera> cameras;
  std::vector<FrameDetections> frames;
};
inline const ShelfData& Shelf() {
  static const ShelfData data = [] {
    const std::string dir = std::string(TCAP_SHARED_DIR) + "/data/shelf";
    ShelfData d;
    d.cameras = LoadCalibration(dir + "/calibration.json");
    d.frames = LoadDetectionSequence(dir + "/detection", d.cameras);
    return d;
  }();
  return data;
}

/// Deterministic sample times: 25 fps capture, a per-camera send delay.
inline std::int64_t CaptureNs(std::int64_t frame) { return 1'700'000'000'000'000'000 + frame * 40'000'000; }
inline std::int64_t SendNs(std::int64_t frame, int camera) { return CaptureNs(frame) + 3'000'000 + 17 * camera; }

/// A skeleton per frame with values that must survive bit for bit.
inline std::vector<Skeleton3D> TestPeople(std::int64_t frame) {
  std::vector<Skeleton3D> people(2);
  for (int p = 0; p < 2; ++p) {
    people[p].id = static_cast<int>(frame) * 2 + p;
    people[p].joints.resize(4, 25);
    for (int j = 0; j < 25; ++j) {
      people[p].joints.col(j) << 0.1 * j + p, -1.0 / (3 + j), frame * 1e-3 + 1.0 / 7, j % 3 ? 0.25 * j : 0.0;
    }
  }
  return people;
}

/// Writes frames [0, frame_count) of Shelf: per frame all cameras, then a skeletons sample.
inline void WriteShelf(const std::string& path, int frame_count, bool close = true, bool sync = false) {
  const ShelfData& shelf = Shelf();
  RecordingWriter writer(path, shelf.cameras, Body25Layout(), {sync});
  for (int f = 0; f < frame_count; ++f) {
    for (int c = 0; c < static_cast<int>(shelf.cameras.size()); ++c)
      writer.Append(c, f, CaptureNs(f), SendNs(f, c), shelf.frames[f][c]);
    writer.Append(f, CaptureNs(f), CaptureNs(f) + 9'000'000, TestPeople(f));
  }
  if (close) writer.Close();
}

/// The whole file as bytes.
inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
/// Writes `bytes` as the whole file `path`.
inline void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// The bits of a double, so that comparisons tell -0.0 from 0.0 and NaN payloads apart.
inline std::uint64_t Bits(double d) { return std::bit_cast<std::uint64_t>(d); }

/// Expects two views to be identical bit for bit (candidates, scores, PAF shape and values).
inline void ExpectSameView(const ViewDetections& a, const ViewDetections& b, const std::string& what) {
  ASSERT_EQ(a.candidates.size(), b.candidates.size()) << what;
  for (std::size_t j = 0; j < a.candidates.size(); ++j) {
    ASSERT_EQ(a.candidates[j].size(), b.candidates[j].size()) << what << " joint " << j;
    for (std::size_t i = 0; i < a.candidates[j].size(); ++i) {
      EXPECT_EQ(Bits(a.candidates[j][i].pixel.x()), Bits(b.candidates[j][i].pixel.x())) << what << " joint " << j;
      EXPECT_EQ(Bits(a.candidates[j][i].pixel.y()), Bits(b.candidates[j][i].pixel.y())) << what << " joint " << j;
      EXPECT_EQ(Bits(a.candidates[j][i].score), Bits(b.candidates[j][i].score)) << what << " joint " << j;
    }
  }
  ASSERT_EQ(a.pafs.size(), b.pafs.size()) << what;
  for (std::size_t k = 0; k < a.pafs.size(); ++k) {
    ASSERT_EQ(a.pafs[k].rows(), b.pafs[k].rows()) << what << " PAF " << k;
    ASSERT_EQ(a.pafs[k].cols(), b.pafs[k].cols()) << what << " PAF " << k;
    for (Eigen::Index r = 0; r < a.pafs[k].rows(); ++r)
      for (Eigen::Index c = 0; c < a.pafs[k].cols(); ++c)
        ASSERT_EQ(Bits(a.pafs[k](r, c)), Bits(b.pafs[k](r, c)))
            << what << " PAF " << k << " (" << r << ", " << c << ")";
  }
}

/// Expects two skeleton lists to be identical bit for bit.
inline void ExpectSamePeople(const std::vector<Skeleton3D>& a, const std::vector<Skeleton3D>& b,
                             const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t p = 0; p < a.size(); ++p) {
    EXPECT_EQ(a[p].id, b[p].id) << what;
    ASSERT_EQ(a[p].joints.cols(), b[p].joints.cols()) << what;
    for (Eigen::Index i = 0; i < a[p].joints.size(); ++i)
      ASSERT_EQ(Bits(a[p].joints.data()[i]), Bits(b[p].joints.data()[i])) << what << " person " << p << " value " << i;
  }
}

/// The records of a recording's bytes, in file order (header, samples, index).
inline std::vector<recording::Record> RecordsOf(const std::string& bytes) {
  google::protobuf::io::ArrayInputStream in(
      bytes.data() + kRecordingMagic.size(),
      static_cast<int>(bytes.size() - kRecordingMagic.size() - kRecordingFooterBytes));
  std::vector<recording::Record> records;
  // ParseDelimited* merges into the message, hence a fresh one per record.
  for (recording::Record r; google::protobuf::util::ParseDelimitedFromZeroCopyStream(&r, &in, nullptr); r.Clear()) {
    records.push_back(r);
  }
  return records;
}

/// A recording made of `records` (header and samples) with an index computed from them,
/// then passed through `tamper`, and the footer: a way to forge files the writer refuses
/// to make. Returns the bytes and, in `offsets`, where each sample record starts.
inline std::string Forge(const std::vector<recording::Record>& records, std::vector<std::uint64_t>* offsets,
                  const std::function<void(recording::Index*)>& tamper = {}) {
  std::string b(kRecordingMagic);
  recording::Record index;
  std::map<std::int64_t, recording::FrameIndex> frames;
  for (const recording::Record& r : records) {
    const std::uint64_t at = b.size();
    google::protobuf::io::StringOutputStream out(&b);
    google::protobuf::util::SerializeDelimitedToZeroCopyStream(r, &out);
    if (r.has_header()) continue;
    offsets->push_back(at);
    std::int64_t id = 0;
    if (r.has_body_detections()) id = r.body_detections().frame_id();
    if (r.has_skeletons()) id = r.skeletons().frame_id();
    if (r.has_part_observations()) id = r.part_observations().frame_id();
    recording::FrameIndex& f = frames[id];
    f.set_frame_id(id);
    if (r.has_body_detections()) f.add_detection_offsets(at);
    if (r.has_skeletons()) f.add_skeleton_offsets(at);
    if (r.has_part_observations()) f.add_part_offsets(at);
  }
  for (const auto& [id, f] : frames) *index.mutable_index()->add_frames() = f;
  index.mutable_index()->set_sample_count(offsets->size());
  if (tamper) tamper(index.mutable_index());
  const std::uint64_t index_at = b.size();
  google::protobuf::io::StringOutputStream out(&b);
  google::protobuf::util::SerializeDelimitedToZeroCopyStream(index, &out);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<char>((index_at >> (8 * i)) & 0xff));
  return b + std::string(kRecordingFooterMagic);
}

}  // namespace tcap::testing_rec
