#pragma once
// The chaos run's schedule (chaos_cluster_test.cc): which edges and fusion runs are killed
// and restarted, and which edge links are cut, when; drawn from one seed so that a failing
// run can be repeated exactly.
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace tcap::testing_chaos {

/// What the chaos run does at one moment.
struct ChaosEvent {
  enum class Kind { kKillEdge, kRestartEdge, kKillFusion, kRestartFusion, kCutLink, kRestoreLink };
  double at_s = 0;  ///< seconds after the rig's first frame
  Kind kind = Kind::kKillEdge;
  int edge = -1;  ///< camera index; -1 for fusion
};

/// The schedule's size: per 10 s of rig time 2 or 3 edge kills and 2 link cuts, and one
/// fusion kill per started 40 s (at least one).
struct ChaosPlan {
  int edges = 6;
  double seconds = 10;  ///< rig time: frames / fps
};

/// "kill edge 3", "restore link of edge 1", ...
inline std::string Describe(const ChaosEvent& e) {
  const std::string edge = "edge " + std::to_string(e.edge);
  switch (e.kind) {
    case ChaosEvent::Kind::kKillEdge: return "SIGKILL " + edge;
    case ChaosEvent::Kind::kRestartEdge: return "restart " + edge;
    case ChaosEvent::Kind::kKillFusion: return "SIGKILL fusion";
    case ChaosEvent::Kind::kRestartFusion: return "restart fusion";
    case ChaosEvent::Kind::kCutLink: return "cut link of " + edge;
    case ChaosEvent::Kind::kRestoreLink: return "restore link of " + edge;
  }
  return "?";
}

namespace detail {

/// An edge out of the rig (killed or cut) from `from` to `to` seconds.
struct Outage {
  int edge;
  double from, to;
};

/// How many of `outages` cover some moment of [from, to] at most (each padded by half a
/// second either side), and whether one of them is `edge`'s.
inline int MostOutAtOnce(const std::vector<Outage>& outages, int edge, double from, double to, bool* same_edge) {
  auto out_at = [&](double t) {
    int n = 0;
    for (const Outage& o : outages) n += o.from - 0.5 <= t && t <= o.to + 0.5;
    return n;
  };
  int most = out_at(from);  // the count only rises where an outage begins
  for (const Outage& o : outages) {
    if (o.from - 0.5 > from && o.from - 0.5 <= to) most = std::max(most, out_at(o.from - 0.5));
    *same_edge |= o.edge == edge && o.from - 0.5 <= to && from <= o.to + 0.5;
  }
  return most;
}

/// Places one outage of `length` seconds within [0.1, 0.8] of the run on a random edge: never
/// overlapping another outage of that edge (with half a second between), and with fewer
/// than half of the edges out at once, so that every frame has views. False when no place
/// was found in 200 draws.
inline bool PlaceOutage(std::mt19937_64& rng, const ChaosPlan& plan, double length, std::vector<Outage>* outages) {
  std::uniform_real_distribution<double> when(0.1 * plan.seconds, std::max(0.1, 0.8 * plan.seconds - length));
  std::uniform_int_distribution<int> which(0, plan.edges - 1);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const int edge = which(rng);
    const double from = when(rng), to = from + length;
    bool same_edge = false;
    const int most = MostOutAtOnce(*outages, edge, from, to, &same_edge);
    if (same_edge || 2 * (most + 1) >= plan.edges) continue;
    outages->push_back({edge, from, to});
    return true;
  }
  return false;
}

}  // namespace detail

/// The events of a chaos run in time order. Edge kills last about a second before the restart
/// (0.8 .. 1.5 s), link cuts 1 .. 2 s; fusion kills are spread evenly over the middle of the
/// run and restarted after 1 s, the last one well before the end so that its run reaches
/// the final frame.
inline std::vector<ChaosEvent> ChaosSchedule(const ChaosPlan& plan, std::uint64_t seed) {
  using Kind = ChaosEvent::Kind;
  std::mt19937_64 rng(seed);
  std::vector<ChaosEvent> events;
  const int tens = std::max(1, static_cast<int>(plan.seconds / 10));
  const int fusion_kills = std::max(1, static_cast<int>((plan.seconds + 39) / 40));
  std::uniform_real_distribution<double> jitter(-0.1, 0.1), kill_length(0.8, 1.5), cut_length(1.0, 2.0);
  for (int k = 0; k < fusion_kills; ++k) {
    const double at = plan.seconds * (k + 1 + jitter(rng)) / (fusion_kills + 1) * 0.8;
    events.push_back({at, Kind::kKillFusion, -1});
    events.push_back({at + 1.0, Kind::kRestartFusion, -1});
  }
  std::vector<detail::Outage> kills, cuts, all;
  const int edge_kills = tens * std::uniform_int_distribution<int>(2, 3)(rng);
  for (int k = 0; k < edge_kills; ++k)
    if (detail::PlaceOutage(rng, plan, kill_length(rng), &all)) kills.push_back(all.back());
  for (int k = 0; k < 2 * tens; ++k)
    if (detail::PlaceOutage(rng, plan, cut_length(rng), &all)) cuts.push_back(all.back());
  for (const auto& o : kills) {
    events.push_back({o.from, Kind::kKillEdge, o.edge});
    events.push_back({o.to, Kind::kRestartEdge, o.edge});
  }
  for (const auto& o : cuts) {
    events.push_back({o.from, Kind::kCutLink, o.edge});
    events.push_back({o.to, Kind::kRestoreLink, o.edge});
  }
  std::stable_sort(events.begin(), events.end(), [](const ChaosEvent& a, const ChaosEvent& b) { return a.at_s < b.at_s; });
  return events;
}

}  // namespace tcap::testing_chaos
