#include "eval/shelf_gt_io.h"

#include <algorithm>

#include "common/io/io_error.h"
#include "common/io/text_reader.h"

namespace tcap {
namespace {

constexpr int kShelfJoints = 15;
constexpr int kMaxPersons = 64;  // Shelf has at most 4 actors; more means a misaligned file
constexpr const char* kRowNames[4] = {"x", "y", "z", "valid-flag"};

}  // namespace

ShelfGroundTruth LoadShelfGroundTruth(const std::string& path) {
  detail::TokenReader r(path);
  const long long joints = r.ReadInt([] { return std::string("header: expected the joint count (an integer)"); });
  if (joints != kShelfJoints) {
    r.Fail("header: joint count " + std::to_string(joints) + " is not supported; Shelf ground truth has 15 joints (SHELF15)");
  }
  const long long frames = r.ReadInt([] { return std::string("header: expected the frame count (an integer)"); });
  if (frames < 0 || frames > 10'000'000) r.Fail("header: frame count " + std::to_string(frames) + " is outside 0..10000000");
  ShelfGroundTruth gt;
  gt.reserve(static_cast<size_t>(std::min<long long>(frames, 100000)));
  for (int f = 0; f < frames; ++f) {
    const std::string fctx = "frame " + std::to_string(f);
    const long long count = r.ReadInt([&] { return fctx + ": expected the person count (an integer)"; });
    if (count < 0 || count > kMaxPersons) {
      r.Fail(fctx + ": person count " + std::to_string(count) + " is outside 0.." + std::to_string(kMaxPersons));
    }
    std::vector<ShelfPerson>& persons = gt.emplace_back(static_cast<size_t>(count));
    for (int p = 0; p < count; ++p) {
      const std::string pctx = fctx + ", person " + std::to_string(p);
      const long long id = r.ReadInt([&] { return pctx + ": expected the actor id (an integer)"; });
      if (id < 0 || id > 1'000'000) r.Fail(pctx + ": actor id " + std::to_string(id) + " is outside 0..1000000");
      for (int q = 0; q < p; ++q)
        if (persons[q].id == id) r.Fail(pctx + ": actor id " + std::to_string(id) + " appears twice in the frame");
      persons[p].id = static_cast<int>(id);
      // 4 x 15 row-major: x row, y row, z row, then the valid flags (ignored).
      for (int row = 0; row < 4; ++row) {
        for (int j = 0; j < kShelfJoints; ++j) {
          const double v = r.ReadDouble([&] {
            return pctx + " (id " + std::to_string(id) + "): expected 15 " + kRowNames[row] + " values (row " +
                   std::to_string(row) + " of the 4 x 15 matrix), at joint " + std::to_string(j);
          });
          if (row < 3) persons[p].joints(row, j) = v;
        }
      }
    }
  }
  r.ExpectEnd(std::to_string(frames) + " frames (the count in the header)");
  return gt;
}

}  // namespace tcap
