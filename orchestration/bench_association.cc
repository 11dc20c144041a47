#include "orchestration/bench_association.h"

#include <algorithm>
#include <fmt/format.h>

#include "fusion/association/four_d_associator.h"
#include "orchestration/recorded_sequence.h"

namespace tcap {
namespace {

struct Summary {
  double median, p90, max;
};

Summary Summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))]; };
  return {at(0.5), at(0.9), v.back()};
}

}  // namespace

int RunBenchAssociation(const BenchAssociationArgs& args, std::ostream& out, std::ostream& err) {
  std::optional<RecordedSequence> sequence = LoadRecordedSequence(args.calibration, args.detections, "tcap bench association", err);
  if (!sequence) return 2;
  const std::vector<Camera>& cameras = sequence->cameras;
  const std::vector<FrameDetections>& frames = sequence->frames;
  if (frames.empty() || args.repeats < 1) {
    err << "tcap bench association: nothing to run (no frames or --repeats < 1)\n";
    return 2;
  }
  std::vector<double> association, triangulation, tracking, total, pass_means;
  for (int r = 0; r < args.repeats; ++r) {
    FourDAssociator associator(cameras, Body25Layout(), args.options);
    double pass_total = 0;
    for (const FrameDetections& frame : frames) {
      AssociationStats stats;
      associator.Process(frame, &stats);
      association.push_back(stats.association_ms);
      triangulation.push_back(stats.triangulation_ms);
      tracking.push_back(stats.tracking_ms);
      const double sum = stats.association_ms + stats.triangulation_ms + stats.tracking_ms;
      total.push_back(sum);
      pass_total += sum;
    }
    pass_means.push_back(pass_total / frames.size());
  }
  out << fmt::format("bench association: {} frames x {} passes, {} cameras, single thread\n", frames.size(),
                     args.repeats, cameras.size());
  out << fmt::format("{:<15} {:>10} {:>10} {:>10}\n", "stage (ms)", "median", "p90", "max");
  for (const auto& [name, values] : {std::pair<const char*, const std::vector<double>*>{"association", &association},
                                     {"triangulation", &triangulation},
                                     {"tracking", &tracking},
                                     {"total", &total}}) {
    const Summary s = Summarise(*values);
    out << fmt::format("{:<15} {:>10.3f} {:>10.3f} {:>10.3f}\n", name, s.median, s.p90, s.max);
  }
  out << fmt::format("mean total per frame, median over passes: {:.3f} ms\n", Summarise(pass_means).median);
  return 0;
}

}  // namespace tcap
