#pragma once
/// @file Serialized samples of the tcap types through the path a received sample takes in
/// Cyclone DDS: its validation (dds_stream_normalize) and deserialiser
/// (dds_stream_read_sample), driven by the type's idlc descriptor as its default serdata
/// does. For the CDR validation tests and the dds_samples fuzz harness, which both need
/// the bytes a hostile writer could send, not a well-behaved writer's samples.

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata_default.h>

#include <cstdint>
#include <cstdlib>
#include <optional>
#include <vector>

#include "common/dds/convert.h"
#include "common/skeleton/layout.h"

namespace tcap::dds::cdr {

/// What Cyclone builds from an idlc descriptor for its own readers, reduced to the fields
/// normalize/read/write use (ops, size, flags); no memcpy shortcut, as for any type with
/// sequences or strings.
inline ddsi_sertype_default SertypeOf(const dds_topic_descriptor_t& desc) {
  ddsi_sertype_default type{};
  type.type.size = desc.m_size;
  type.type.align = desc.m_align;
  type.type.flagset = desc.m_flagset;
  type.type.ops.nops = dds_stream_countops(desc.m_ops, desc.m_nkeys, desc.m_keys);
  type.type.ops.ops = const_cast<uint32_t*>(desc.m_ops);
  return type;
}

/// Whether the type is @appendable: serialized with a delimiter header (DHEADER) and sent
/// as D_CDR2, the encoding tcap's topic types use (idl/dds/tcap.idl).
inline bool Delimited(const dds_topic_descriptor_t& desc) { return DDS_OP(desc.m_ops[0]) == DDS_OP_DLC; }

/// The XCDR version and byte order of an RTPS encapsulation identifier (the first two
/// bytes of serialized data, big-endian) that a reader of a type accepts: D_CDR2_BE (8) or
/// D_CDR2_LE (9) for a delimited type; CDR_BE/LE (0, 1) or CDR2_BE/LE (6, 7) for a final
/// one; nothing for any other (Cyclone drops those samples).
struct Encapsulation {
  uint32_t xcdr = 2;
  bool little_endian = true;
};
inline std::optional<Encapsulation> EncapsulationOf(uint8_t byte0, uint8_t byte1, bool delimited) {
  const unsigned id = (unsigned{byte0} << 8) | byte1;
  if (delimited) return id == 8 || id == 9 ? std::optional<Encapsulation>({2, id == 9}) : std::nullopt;
  if (id == 0 || id == 1) return Encapsulation{1, id == 1};
  if (id == 6 || id == 7) return Encapsulation{2, id == 7};
  return std::nullopt;
}

/// `sample` as a writer sends it: the 4-byte encapsulation header, then XCDR2 (little-endian).
template <TopicType T>
std::vector<uint8_t> Serialize(const T& sample) {
  const dds_topic_descriptor_t& desc = TopicTraits<T>::Descriptor();
  const ddsi_sertype_default type = SertypeOf(desc);
  dds_ostreamLE_t os;
  dds_ostreamLE_init(&os, 0, 2);
  if (!dds_stream_write_sampleLE(&os, &sample, &type)) std::abort();
  std::vector<uint8_t> bytes = {0, static_cast<uint8_t>(Delimited(desc) ? 9 : 7), 0, 0};
  bytes.insert(bytes.end(), os.x.m_buffer, os.x.m_buffer + os.x.m_index);
  dds_ostreamLE_fini(&os);
  return bytes;
}

/// Zero bytes after the received data in Receive's buffer: Cyclone 0.10.2's deserialiser
/// can read past what its own validation accepted (found by tests/fuzz/dds_samples_fuzz.cc:
/// up to 80 bytes for a hostile calibration sample), and Receive reports that instead of
/// letting it read another allocation.
inline constexpr size_t kReadSlack = 64 * 1024;

/// Receives `size` bytes (encapsulation header, then CDR) as Cyclone does: false when its
/// validation refuses them (or the header names an encoding the type's readers refuse);
/// otherwise deserialises them into `*out` (a zeroed sample) and sets `*read_end` to the
/// offset, from the start of the CDR, where the deserialiser stopped: beyond size - 4, it
/// read past the sample (into kReadSlack).
template <TopicType T>
bool Receive(const uint8_t* bytes, size_t size, Owned<T>* out, uint32_t* read_end) {
  if (size <= 4) return false;
  const dds_topic_descriptor_t& desc = TopicTraits<T>::Descriptor();
  const std::optional<Encapsulation> enc = EncapsulationOf(bytes[0], bytes[1], Delimited(desc));
  if (!enc) return false;
  const ddsi_sertype_default type = SertypeOf(desc);
  std::vector<uint8_t> data(bytes + 4, bytes + size);  // normalize swaps in place
  data.resize(data.size() + kReadSlack);
  uint32_t valid = 0;
  const bool swap = enc->little_endian != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
  if (!dds_stream_normalize(data.data(), static_cast<uint32_t>(size - 4), swap, enc->xcdr, &type, false, &valid))
    return false;
  dds_istream_t in;
  dds_istream_init(&in, valid, data.data(), enc->xcdr);
  dds_stream_read_sample(&in, out->get(), &type);
  *read_end = in.m_index;
  dds_istream_fini(&in);
  return true;
}

/// Valid samples of every topic a node reads, with every sequence non-empty.
inline Header ExampleHeader(int camera) { return {camera, 12, 1000, 2000, "edge-cam0"}; }

inline Owned<tcap_CameraCalibration> ExampleCalibration() {
  Eigen::Matrix3d K;
  K << 1000, 0, 640, 0, 1000, 360, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> cam_from_world = Eigen::Matrix<double, 3, 4>::Identity();
  cam_from_world(2, 3) = 4;
  return ToWire(Camera("cam0", K, cam_from_world, 1280, 720, {0.1, -0.05, 0, 0, 0}), ExampleHeader(0));
}

inline Owned<tcap_BodyDetections> ExampleDetections() {
  const SkeletonLayout& layout = *FindLayout("BODY25");
  DetectionsMessage m{ExampleHeader(0), "BODY25", ViewDetections::Empty(layout.joint_count(), layout.limb_count())};
  m.view.tau_person_ids = {4};
  for (auto& joint : m.view.candidates) joint.push_back({Eigen::Vector2d(320, 240), 0.8, {0.5f}});
  for (auto& paf : m.view.pafs) paf = Eigen::MatrixXd::Constant(1, 1, 0.5);
  return ToWire(m);
}

inline Owned<tcap_Skeletons> ExampleSkeletons() {
  return ToWire(SkeletonsMessage{ExampleHeader(-1), "BODY25", {Skeleton3D{3, Eigen::Matrix4Xd::Constant(4, 25, 0.5)}}});
}

inline Owned<tcap_PartObservations> ExampleParts() {
  PartObservation hand;
  hand.view = 0;
  hand.person_id = 1;
  hand.box = {10, 20, 64, 64};
  hand.keypoints = Eigen::Matrix3Xd::Constant(3, 21, 0.5);
  hand.regressed_pose = Eigen::VectorXd::Zero(45);
  hand.zeta = hand.xi = 0.5;
  return ToWire(PartObservationsMessage{ExampleHeader(0), {hand}});
}

inline Owned<tcap_VisibilityMask> ExampleMask() {
  return ToWire(MaskMessage{ExampleHeader(1), 4, 2, 8, 4, 24.0, {7}, {0, 0, 1, 1, 0, 1, 1, 0}});
}

inline Owned<tcap_NodeHealth> ExampleHealth() {
  return ToWire(HealthReport{"fusion", "fusion", 5, 12, 13, 25.0, {{"assemble", 1, 2, 3, 4, 13}}, {{"pending", 2}}, 0, 1,
                             {{"late_cam0", 1}}, {{"cam0", 0.5, 0.9, 0.1, 40, false, -1}}, 3});
}

}  // namespace tcap::dds::cdr
