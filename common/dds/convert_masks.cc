// Visibility masks <-> tcap_VisibilityMask (declared in convert.h).

#include <cmath>
#include <limits>
#include <string>

#include "common/dds/convert.h"

namespace tcap::dds {
namespace {

// A label byte names person index + 1, so 255 people at most.
constexpr size_t kMaxMaskPersons = 255;
// The wire's uint16 width and height.
constexpr int kMaxMaskSide = std::numeric_limits<uint16_t>::max();

/// Throws MalformedSample "<type>: <what>".
[[noreturn]] void Malformed(const std::string& type, const std::string& what) {
  throw MalformedSample(type + ": " + what);
}

/// "VisibilityMask (camera C, frame F)", the prefix of every error about a mask.
std::string TypeOf(const Header& header) {
  return "VisibilityMask (camera " + std::to_string(header.camera_id) + ", frame " + std::to_string(header.frame_id) +
         ")";
}

/// The full image size the receiver will compute from a mask side and the wire's scale.
int RecoveredFull(int side, float scale) { return static_cast<int>(std::lround(side / static_cast<double>(scale))); }

}  // namespace

std::vector<uint8_t> EncodeMaskRle(const std::vector<uint8_t>& labels) {
  std::vector<uint8_t> out;
  for (size_t i = 0; i < labels.size();) {
    const uint8_t value = labels[i];
    size_t run = 1;
    while (i + run < labels.size() && labels[i + run] == value && run < 255) ++run;
    out.push_back(value);
    out.push_back(static_cast<uint8_t>(run));
    i += run;
  }
  return out;
}

std::vector<uint8_t> DecodeMaskRle(const uint8_t* bytes, size_t count, size_t expected, const std::string& type) {
  if (count % 2 != 0) Malformed(type, "labels: " + std::to_string(count) + " RLE bytes, expected (value, run) pairs");
  // Each pair decodes to at most 255 labels: a size the bytes cannot fill is refused before
  // anything is allocated for it (a forged 65535 x 65535 mask would ask for 4 GiB).
  if (expected > count / 2 * 255)
    Malformed(type, "labels: " + std::to_string(count / 2) + " RLE pairs decode to at most " +
                        std::to_string(count / 2 * 255) + " labels, expected width * height = " + std::to_string(expected));
  std::vector<uint8_t> out;
  out.reserve(expected);
  for (size_t i = 0; i < count; i += 2) {
    const uint8_t value = bytes[i];
    const size_t run = bytes[i + 1];
    if (run == 0) Malformed(type, "labels: RLE pair " + std::to_string(i / 2) + " has a zero run");
    if (out.size() + run > expected)
      Malformed(type, "labels: RLE decodes to more than width * height = " + std::to_string(expected) + " labels");
    out.insert(out.end(), run, value);
  }
  if (out.size() != expected)
    Malformed(type, "labels: RLE decodes to " + std::to_string(out.size()) + " labels, expected width * height = " +
                        std::to_string(expected));
  return out;
}

void ValidateMask(const MaskMessage& m) {
  const std::string type = TypeOf(m.header);
  if (m.width < 1 || m.width > kMaxMaskSide)
    Malformed(type, "width: " + std::to_string(m.width) + " is outside [1, 65535]");
  if (m.height < 1 || m.height > kMaxMaskSide)
    Malformed(type, "height: " + std::to_string(m.height) + " is outside [1, 65535]");
  if (m.full_width < m.width)
    Malformed(type, "full_width: " + std::to_string(m.full_width) + " is below the mask width " + std::to_string(m.width));
  if (m.full_height < m.height)
    Malformed(type,
              "full_height: " + std::to_string(m.full_height) + " is below the mask height " + std::to_string(m.height));
  if (m.person_ids.size() > kMaxMaskPersons)
    Malformed(type, "person_ids: " + std::to_string(m.person_ids.size()) + " people, at most 255");
  if (!std::isfinite(m.falloff_px) || !(m.falloff_px > 0) || !std::isfinite(static_cast<float>(m.falloff_px)))
    Malformed(type, "falloff_px: " + std::to_string(m.falloff_px) + " is not a finite positive number");
  const size_t expected = static_cast<size_t>(m.width) * static_cast<size_t>(m.height);
  if (m.labels.size() != expected)
    Malformed(type, "labels: " + std::to_string(m.labels.size()) + " labels, expected width * height = " +
                        std::to_string(expected));
  for (size_t i = 0; i < m.labels.size(); ++i)
    if (m.labels[i] > m.person_ids.size())
      Malformed(type, "labels: label " + std::to_string(m.labels[i]) + " at pixel " + std::to_string(i) + " names no person (" +
                          std::to_string(m.person_ids.size()) + " in person_ids)");
}

Owned<tcap_VisibilityMask> ToWire(const MaskMessage& m) {
  ValidateMask(m);
  const std::string type = TypeOf(m.header);
  const float scale = static_cast<float>(static_cast<double>(m.width) / m.full_width);
  if (RecoveredFull(m.width, scale) != m.full_width)
    Malformed(type, "full_width: " + std::to_string(m.full_width) + " does not survive the wire's scale");
  if (RecoveredFull(m.height, scale) != m.full_height)
    Malformed(type, "full_height: " + std::to_string(m.full_height) + " is not height / scale (" +
                        std::to_string(RecoveredFull(m.height, scale)) + ") for the width's scale");
  Owned<tcap_VisibilityMask> out;
  ToWire(m.header, &out->header);
  out->width = static_cast<uint16_t>(m.width);
  out->height = static_cast<uint16_t>(m.height);
  out->scale = scale;
  out->encoding = tcap_MASK_RLE;
  int32_t* ids = AllocSequence(&out->person_ids, m.person_ids.size());
  for (size_t i = 0; i < m.person_ids.size(); ++i) ids[i] = m.person_ids[i];
  const std::vector<uint8_t> rle = EncodeMaskRle(m.labels);
  uint8_t* labels = AllocSequence(&out->labels, rle.size());
  for (size_t i = 0; i < rle.size(); ++i) labels[i] = rle[i];
  out->falloff_radius = static_cast<float>(m.falloff_px * scale);
  out->falloff_power = 1.0f;
  return out;
}

MaskMessage FromWire(const tcap_VisibilityMask& s) {
  MaskMessage m;
  m.header = FromWire(s.header);
  const std::string type = TypeOf(m.header);
  m.width = s.width;
  m.height = s.height;
  if (m.width < 1) Malformed(type, "width: 0");
  if (m.height < 1) Malformed(type, "height: 0");
  if (!std::isfinite(s.scale) || !(s.scale > 0) || s.scale > 1)
    Malformed(type, "scale: " + std::to_string(s.scale) + " is outside (0, 1]");
  m.full_width = RecoveredFull(m.width, s.scale);
  m.full_height = RecoveredFull(m.height, s.scale);
  if (!std::isfinite(s.falloff_radius) || !(s.falloff_radius > 0))
    Malformed(type, "falloff_radius: " + std::to_string(s.falloff_radius) + " is not a finite positive number");
  if (s.falloff_power != 1.0f)
    Malformed(type, "falloff_power: " + std::to_string(s.falloff_power) + ", only the linear fall-off (1) is supported");
  m.falloff_px = static_cast<double>(s.falloff_radius) / static_cast<double>(s.scale);
  const auto ids = View(s.person_ids);
  if (ids.size() > kMaxMaskPersons)
    Malformed(type, "person_ids: " + std::to_string(ids.size()) + " people, at most 255");
  m.person_ids.assign(ids.begin(), ids.end());
  const auto bytes = View(s.labels);
  const size_t expected = static_cast<size_t>(m.width) * static_cast<size_t>(m.height);
  switch (s.encoding) {
    case tcap_MASK_RLE: m.labels = DecodeMaskRle(bytes.data(), bytes.size(), expected, type); break;
    case tcap_MASK_RAW:
      if (bytes.size() != expected)
        Malformed(type, "labels: " + std::to_string(bytes.size()) + " raw labels, expected width * height = " +
                            std::to_string(expected));
      m.labels.assign(bytes.begin(), bytes.end());
      break;
    default:
      Malformed(type, "encoding: " + std::to_string(static_cast<int>(s.encoding)) +
                          " is not supported (MASK_RAW or MASK_RLE)");
  }
  ValidateMask(m);
  return m;
}

}  // namespace tcap::dds
