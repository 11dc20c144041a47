#include "fusion/association/shared_limbs.h"

namespace tcap {
namespace {

bool Coincide(const TriangulatedSkeleton& a, const TriangulatedSkeleton& b, int joint, double distance) {
  return a.valid[joint] && b.valid[joint] && (a.position.col(joint) - b.position.col(joint)).norm() < distance;
}

// `observed` without the joints `drop` marks.
TriangulatedSkeleton Without(const TriangulatedSkeleton& observed, const std::vector<bool>& drop) {
  TriangulatedSkeleton out = observed;
  for (size_t j = 0; j < drop.size(); ++j)
    if (drop[j]) DropJoint(static_cast<int>(j), &out);
  return out;
}

// The joints of `loser` that `other` holds at the same place with their bone (the joint and
// its parent or a child both within `distance`).
std::vector<bool> HeldByOther(const TriangulatedSkeleton& loser, const TriangulatedSkeleton& other,
                              const std::vector<int>& parents, double distance) {
  const int joints = static_cast<int>(parents.size());
  std::vector<bool> held(joints, false);
  for (int j = 0; j < joints; ++j) {
    if (!Coincide(loser, other, j, distance)) continue;
    bool bone = parents[j] >= 0 && Coincide(loser, other, parents[j], distance);
    for (int k = 0; k < joints && !bone; ++k) bone = parents[k] == j && Coincide(loser, other, k, distance);
    held[j] = bone;
  }
  return held;
}

}  // namespace

std::vector<std::vector<bool>> FindDoublyHeldJoints(const std::vector<TriangulatedSkeleton>& observed,
                                                   const std::vector<bool>& considered, const std::vector<int>& parents,
                                                   double distance) {
  const size_t n = observed.size();
  const size_t joints = parents.size();
  // held[x][y]: the joints x lets go of to y (x the less complete of the two).
  std::vector<std::vector<std::vector<bool>>> held(n, std::vector<std::vector<bool>>(n, std::vector<bool>(joints, false)));
  std::vector<std::vector<bool>> follow(n, std::vector<bool>(n, false));
  for (size_t a = 0; a < n; ++a) {
    for (size_t b = a + 1; b < n; ++b) {
      if (!considered[a] || !considered[b]) continue;
      follow[a][b] = follow[b][a] = FollowOnePerson(observed[a], observed[b], distance);
      if (follow[a][b]) continue;
      const size_t loser = observed[b].valid_count <= observed[a].valid_count ? b : a;
      const size_t winner = loser == a ? b : a;
      held[loser][winner] = HeldByOther(observed[loser], observed[winner], parents, distance);
    }
  }
  // Parts x and y of one person: each without what it lets go of to everybody else.
  const auto release_apart_from = [&](size_t x, size_t y) {
    std::vector<bool> out(joints, false);
    for (size_t z = 0; z < n; ++z)
      if (z != y)
        for (size_t j = 0; j < joints; ++j) out[j] = out[j] || held[x][z][j];
    return out;
  };
  std::vector<std::vector<bool>> release(n, std::vector<bool>(joints, false));
  for (size_t x = 0; x < n; ++x) {
    for (size_t y = x + 1; y < n; ++y) {
      if (!considered[x] || !considered[y] || follow[x][y]) continue;
      const std::vector<bool> rx = release_apart_from(x, y), ry = release_apart_from(y, x);
      if (!FollowOnePerson(Without(observed[x], rx), Without(observed[y], ry), distance)) continue;
      for (size_t j = 0; j < joints; ++j) {
        release[x][j] = release[x][j] || rx[j];
        release[y][j] = release[y][j] || ry[j];
      }
    }
  }
  return release;
}

}  // namespace tcap
