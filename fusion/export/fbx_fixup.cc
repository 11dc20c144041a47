#include "fusion/export/fbx_fixup.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace tcap::exporter {
namespace {

constexpr size_t kHeaderSize = 27;               // "Kaydara FBX Binary  \0", 0x1a 0x00, version
constexpr int64_t kKTimePerSecond = 46186158000;  // FBX time unit

/// Reads the node tree of a binary FBX and writes it back with null records.
class FbxRebuilder {
 public:
  FbxRebuilder(const std::string& in, const FbxSceneSettings& settings) : in_(in), settings_(settings) {
    if (in.size() < kHeaderSize || in.compare(0, 18, "Kaydara FBX Binary") != 0)
      throw std::invalid_argument("FixAssimpFbx: not a binary FBX file");
    uint32_t version = 0;
    std::memcpy(&version, in.data() + 23, 4);
    width_ = version >= 7500 ? 8 : 4;
  }

  std::string Run() {
    std::string out = in_.substr(0, kHeaderSize);
    size_t p = kHeaderSize;
    while (p + NullSize() <= in_.size() && Offset(p) != 0) p = Node(p, &out);
    out.append(NullSize(), '\0');                          // the top-level list's end
    if (p + NullSize() <= in_.size() && Offset(p) == 0) p += NullSize();  // a written one
    out += in_.substr(p);                                  // the footer, as written
    return out;
  }

 private:
  size_t NullSize() const { return 3 * width_ + 1; }

  uint64_t Offset(size_t p) const {
    if (p + width_ > in_.size()) Fail(p, "runs past the end of the file");
    uint64_t v = 0;
    std::memcpy(&v, in_.data() + p, width_);  // little-endian, as FBX and x86
    return v;
  }

  void PutOffset(std::string* out, size_t at, uint64_t v) const { std::memcpy(out->data() + at, &v, width_); }

  [[noreturn]] void Fail(size_t p, const std::string& what) const {
    throw std::invalid_argument("FixAssimpFbx: node at byte " + std::to_string(p) + " " + what);
  }

  /// Copies the node at `p` (and its subtree) to `out`; returns where the next node starts.
  size_t Node(size_t p, std::string* out) {
    const uint64_t end = Offset(p), property_bytes = Offset(p + 2 * width_);
    const size_t name_at = p + 3 * width_;
    if (name_at >= in_.size()) Fail(p, "has no name");
    const size_t properties_at = name_at + 1 + static_cast<unsigned char>(in_[name_at]);
    const size_t children_at = properties_at + property_bytes;
    if (end > in_.size() || children_at > end) Fail(p, "has offsets past its end or the file's");
    const size_t start = out->size();
    out->append(in_, p, children_at - p);
    if (in_.compare(name_at + 1, properties_at - name_at - 1, "P") == 0)
      PatchSetting(out->data() + start + (properties_at - p), property_bytes);
    size_t c = children_at;
    bool children = false;
    while (c < end) {
      if (Offset(c) == 0) {  // a null record the writer did write
        c += NullSize();
        break;
      }
      c = Node(c, out);
      children = true;
    }
    if (children) out->append(NullSize(), '\0');
    PutOffset(out, start, out->size());
    return end;
  }

  /// Rewrites the value of a GlobalSettings property "P" (name, type, label, flags, value)
  /// that FbxSceneSettings corrects; leaves every other property as it is.
  void PatchSetting(char* properties, uint64_t size) const {
    if (size < 5 || properties[0] != 'S') return;
    uint32_t length = 0;
    std::memcpy(&length, properties + 1, 4);
    const std::string name(properties + 5, std::min<uint64_t>(length, size - 5));
    char* value = properties + size;  // the last property: its type and data end the list
    if ((name == "UnitScaleFactor" || name == "OriginalUnitScaleFactor") && value[-9] == 'D') {
      const double metres = 100.0;  // FBX units are centimetres times this factor
      std::memcpy(value - 8, &metres, 8);
    } else if (name == "CustomFrameRate" && value[-9] == 'D') {
      std::memcpy(value - 8, &settings_.fps, 8);
    } else if (name == "TimeMode" && value[-5] == 'I') {
      const int32_t custom = 14;  // eCustom: the rate is CustomFrameRate
      std::memcpy(value - 4, &custom, 4);
    } else if (name == "TimeSpanStop" && value[-9] == 'L') {
      const int64_t stop = static_cast<int64_t>(settings_.duration_s * kKTimePerSecond + 0.5);
      std::memcpy(value - 8, &stop, 8);
    }
  }

  const std::string& in_;
  const FbxSceneSettings settings_;
  size_t width_ = 8;
};

}  // namespace

void FbxSceneSettings::Validate() const {
  if (!(fps > 0)) throw std::invalid_argument("FbxSceneSettings.fps must be > 0, found " + std::to_string(fps));
  if (!(duration_s >= 0))
    throw std::invalid_argument("FbxSceneSettings.duration_s must be >= 0, found " + std::to_string(duration_s));
}

std::string FixAssimpFbx(const std::string& fbx, const FbxSceneSettings& settings) {
  settings.Validate();
  return FbxRebuilder(fbx, settings).Run();
}

}  // namespace tcap::exporter
