// Text and JSON output of the Shelf PCP report (declared in shelf_pcp.h).
#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "eval/shelf_pcp.h"

namespace tcap {
namespace {

constexpr const char* kShelfJointShort[15] = {"RAnk", "RKne", "RHip", "LHip", "LKne", "LAnk", "RWri", "RElb",
                                               "RSho", "LSho", "LElb", "LWri", "HdBot", "HdTop", "Pelv"};

// Actors 0-2 are the paper's A1-A3 (FORMAT.md 5); name them so tables read like the paper.
std::string ActorLabel(int id) { return id >= 0 && id <= 2 ? fmt::format("A{} ({})", id + 1, id) : fmt::format("{}", id); }

std::string Num(double v, int width, int digits) {
  return std::isnan(v) ? fmt::format("{:>{}}", "-", width) : fmt::format("{:>{}.{}f}", v, width, digits);
}

const char* RuleTitle(PcpRule rule) {
  switch (rule) {
    case PcpRule::kLenient: return "lenient rule (mean endpoint error < 0.5 limb length; unmatched GT skipped) = reference";
    case PcpRule::kStrict: return "strict rule (both endpoint errors < 0.5 limb length; unmatched GT skipped)";
    case PcpRule::kMissedCounts: return "missed counts (lenient rule; an unmatched GT person = 10 wrong limbs)";
  }
  return "?";
}

// Runs of equal prediction ids as "id[first-last]", so a switch is visible at a glance.
std::string IdRuns(const std::vector<std::pair<int, int>>& ids) {
  std::string out;
  int runs = 0;
  for (size_t k = 0; k < ids.size();) {
    size_t e = k;
    while (e + 1 < ids.size() && ids[e + 1].second == ids[k].second) ++e;
    if (runs < 10) out += fmt::format("{}{}[{}-{}]", runs ? " " : "", ids[k].second, ids[k].first, ids[e].first);
    ++runs;
    k = e + 1;
  }
  if (runs > 10) out += fmt::format(" ... ({} runs in all)", runs);
  return out.empty() ? "-" : out;
}

nlohmann::json NumOrNull(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

}  // namespace

void PrintShelfReport(const ShelfReport& r, std::ostream& out) {
  const HeadModel& m = r.head_model;
  out << fmt::format("Shelf PCP: frames {}-{} ({} scored), head model: {}", r.first_frame, r.last_frame, r.frames_scored,
                     HeadModelKindName(r.head));
  if (r.head == HeadModelKind::kHeadFrame)
    out << fmt::format(" (up_blend {:.2f}; bottom up {:+.3f} fwd {:+.3f}; top up {:+.3f} fwd {:+.3f} m)", m.up_blend,
                       m.bottom_up, m.bottom_forward, m.top_up, m.top_forward);
  out << "\n";
  for (const std::string& note : r.notes) out << "note: " << note << "\n";

  for (const PcpTable& t : r.tables) {
    out << "\nPCP, " << RuleTitle(t.rule) << "\n";
    out << fmt::format("{:<8} {:>5}", "actor", "n");
    for (const char* name : ShelfPcpLimbNames()) out << fmt::format(" {:>6}", name);
    out << fmt::format(" {:>7}\n", "Avg");
    for (const ActorPcp& a : t.actors) {
      out << fmt::format("{:<8} {:>5}", ActorLabel(a.actor_id), a.count);
      for (double rate : a.rate) out << " " << Num(rate, 6, 3);
      out << " " << Num(a.average, 7, 4) << "\n";
    }
  }

  out << "\nA1-A3 mean:";
  for (const PcpTable& t : r.tables) out << fmt::format("  {} {}", PcpRuleName(t.rule), Num(t.a123_mean, 6, 4).substr(0));
  out << "\n";
  // The left-out actors usually agree across rules; say it once then.
  bool same = true;
  for (const PcpTable& t : r.tables) same &= t.a123_left_out == r.tables[0].a123_left_out;
  for (const PcpTable& t : r.tables) {
    if (t.a123_left_out.empty()) continue;
    out << (same ? std::string("  (left out of the mean, no scored frames:")
                 : fmt::format("  ({}: left out of the mean, no scored frames:", PcpRuleName(t.rule)));
    for (int id : t.a123_left_out) out << " A" << id + 1;
    out << ")\n";
    if (same) break;
  }

  out << fmt::format("\nIdentity: matched prediction ids per GT actor (total switches {})\n", r.total_id_switches);
  for (const ActorDiagnostics& d : r.actors)
    out << fmt::format("{:<8} matched {:>3}/{:<3} switches {:>2}  ids {}\n", ActorLabel(d.actor_id), d.matched_frames,
                       d.gt_frames, d.id_switches, IdRuns(d.matched_ids));

  out << "\nMedian joint error (cm) over matched frames\n" << fmt::format("{:<8}", "actor");
  for (const char* name : kShelfJointShort) out << fmt::format(" {:>5}", name);
  out << "\n";
  for (const ActorDiagnostics& d : r.actors) {
    out << fmt::format("{:<8}", ActorLabel(d.actor_id));
    for (double e : d.median_joint_error) out << " " << Num(e * 100.0, 5, 1);
    out << "\n";
  }
}

std::string ShelfReportToJson(const ShelfReport& r) {
  using nlohmann::json;
  json j;
  j["frames"] = {{"first", r.first_frame}, {"last", r.last_frame}, {"scored", r.frames_scored}};
  j["head_model"] = {{"kind", HeadModelKindName(r.head)},
                     {"up_blend", r.head_model.up_blend},
                     {"bottom_up", r.head_model.bottom_up},
                     {"bottom_forward", r.head_model.bottom_forward},
                     {"top_up", r.head_model.top_up},
                     {"top_forward", r.head_model.top_forward}};
  json pcp = json::object();
  for (const PcpTable& t : r.tables) {
    json actors = json::array();
    for (const ActorPcp& a : t.actors) {
      json rates = json::object(), correct = json::object();
      for (int l = 0; l < kShelfLimbCount; ++l) {
        rates[ShelfPcpLimbNames()[l]] = NumOrNull(a.rate[l]);
        correct[ShelfPcpLimbNames()[l]] = a.correct[l];
      }
      actors.push_back({{"id", a.actor_id}, {"count", a.count}, {"correct", correct}, {"rates", rates},
                        {"average", NumOrNull(a.average)}});
    }
    pcp[PcpRuleName(t.rule)] = {{"actors", actors}, {"a123_mean", NumOrNull(t.a123_mean)}, {"a123_left_out", t.a123_left_out}};
  }
  j["pcp"] = pcp;
  json actors = json::array();
  for (const ActorDiagnostics& d : r.actors) {
    json ids = json::array(), errors = json::object();
    for (const auto& [frame, id] : d.matched_ids) ids.push_back({frame, id});
    for (int k = 0; k < 15; ++k) errors[kShelfJointShort[k]] = NumOrNull(d.median_joint_error[k]);
    actors.push_back({{"id", d.actor_id}, {"gt_frames", d.gt_frames}, {"matched_frames", d.matched_frames},
                      {"id_switches", d.id_switches}, {"matched_ids", ids}, {"median_joint_error_m", errors}});
  }
  j["actors"] = actors;
  j["total_id_switches"] = r.total_id_switches;
  j["notes"] = r.notes;
  return j.dump(2);
}

}  // namespace tcap
