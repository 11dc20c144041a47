#include "fusion/export/fbx_fixup.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace tcap::exporter {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void Put(std::string* out, uint64_t v, int bytes) { out->append(reinterpret_cast<const char*>(&v), bytes); }

std::string StringProperty(const std::string& s) {
  std::string p = "S";
  Put(&p, s.size(), 4);
  return p + s;
}

std::string DoubleProperty(double d) {
  std::string p = "D";
  p.append(reinterpret_cast<const char*>(&d), 8);
  return p;
}

/// A version-7500 node: 64-bit header, name, properties, children as given (a writer's
/// null record is the caller's to append to `children`).
std::string Node(size_t at, const std::string& name, const std::string& properties, int count,
                 const std::string& children) {
  std::string n;
  Put(&n, at + 25 + name.size() + properties.size() + children.size(), 8);
  Put(&n, count, 8);
  Put(&n, properties.size(), 8);
  n += static_cast<char>(name.size());
  return n + name + properties + children;
}

/// GlobalSettings { P: "UnitScaleFactor", "double", "Number", "", 1 } as Assimp 5.2 writes
/// it: no null record after the children; then the top-level null record and a footer.
std::string AssimpFile(bool null_records) {
  const std::string header =
      std::string("Kaydara FBX Binary  ") + '\0' + "\x1a" + '\0' + std::string("\x4c\x1d\0\0", 4);  // version 7500
  const std::string properties = StringProperty("UnitScaleFactor") + StringProperty("double") +
                                 StringProperty("Number") + StringProperty("") + DoubleProperty(1.0);
  const size_t p_at = 27 + 25 + 14;  // after GlobalSettings' header and name
  const std::string p = Node(p_at, "P", properties, 5, "");
  const std::string settings = Node(27, "GlobalSettings", "", 0, p + (null_records ? std::string(25, '\0') : ""));
  return header + settings + std::string(25, '\0') + "footer";
}

TEST(FbxFixup, AddsTheNullRecordsAssimp52LeavesOutAndSetsMetres) {
  const std::string fixed = FixAssimpFbx(AssimpFile(false), {60.0, 1.5});
  EXPECT_EQ(fixed.size(), AssimpFile(false).size() + 25);  // one list of children to close
  uint64_t end = 0;
  std::memcpy(&end, fixed.data() + 27, 8);
  EXPECT_EQ(end, fixed.size() - 25 - 6);                      // GlobalSettings ends after its null record
  EXPECT_EQ(fixed.substr(end - 25, 25), std::string(25, '\0'));
  double unit = 0;
  std::memcpy(&unit, fixed.data() + end - 25 - 8, 8);
  EXPECT_EQ(unit, 100.0);  // FBX units of 100 cm: metres
  EXPECT_EQ(fixed.substr(fixed.size() - 6), "footer");
  // A file that has its null records (a fixed Assimp) comes out the same.
  EXPECT_EQ(FixAssimpFbx(AssimpFile(true), {60.0, 1.5}), fixed);
  EXPECT_EQ(FixAssimpFbx(fixed, {60.0, 1.5}), fixed);
}

TEST(FbxFixup, RefusesWhatIsNotABinaryFbx) {
  EXPECT_THAT([] { FixAssimpFbx("; FBX 7.4.0 project file", {30.0, 0.0}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("not a binary FBX")));
  std::string cut = AssimpFile(false).substr(0, 60);
  EXPECT_THAT([&] { FixAssimpFbx(cut, {30.0, 0.0}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("node at byte 27")));
  EXPECT_THAT([] { FixAssimpFbx(AssimpFile(false), {0.0, 0.0}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("FbxSceneSettings.fps must be > 0")));
}

}  // namespace
}  // namespace tcap::exporter
