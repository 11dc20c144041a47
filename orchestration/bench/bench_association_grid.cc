#include "orchestration/bench/bench_association_grid.h"

#include <fmt/format.h>

#include <stdexcept>

#include <time.h>

#include "common/metrics/latency.h"
#include "fusion/association/four_d_associator.h"
#include "synthetic/world.h"

namespace tcap {

int64_t CrossViewCandidatePairs(const FrameDetections& frame) {
  int64_t pairs = 0;
  if (frame.empty()) return 0;
  const size_t joints = frame.front().candidates.size();
  for (size_t j = 0; j < joints; ++j) {
    int64_t seen = 0;  // candidates of joint j in the views before v
    for (const ViewDetections& view : frame) {
      const int64_t n = j < view.candidates.size() ? static_cast<int64_t>(view.candidates[j].size()) : 0;
      pairs += seen * n;
      seen += n;
    }
  }
  return pairs;
}

namespace {

/// CPU time of the calling thread (ms): what the frame cost on its core, whatever else
/// the machine runs (the stage figures are wall-clock).
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

}  // namespace

GridCell RunGridCell(int views, int people, const BenchAssociationGridArgs& args) {
  SyntheticWorldOptions world_options;
  world_options.camera_count = views;
  world_options.person_count = people;
  world_options.frame_count = args.frames;
  world_options.seed = args.seed;
  const SyntheticWorld world(world_options);
  AssociationOptions options = args.options;
  options.frame_rate_hz = world_options.fps;
  FourDAssociator associator(world.cameras(), world.layout(), options);
  const size_t samples = static_cast<size_t>(args.frames);
  LatencyWindow association(samples), triangulation(samples), tracking(samples), total(samples), cpu(samples);
  GridCell cell{views, people};
  double pairs = 0, found = 0, cpu_sum = 0;
  for (int t = 0; t < args.frames; ++t) {
    const SyntheticFrame frame = world.Frame(t);  // generated outside the timed part
    AssociationStats stats;
    const double cpu_start = ThreadCpuMs();
    const size_t output = associator.Process(frame.detections, &stats).size();
    const double cpu_ms = ThreadCpuMs() - cpu_start;
    if (t == 0) continue;  // every person is born in the first frame: not the steady state
    association.Add(stats.association_ms);
    triangulation.Add(stats.triangulation_ms);
    tracking.Add(stats.tracking_ms);
    const double sum = stats.association_ms + stats.triangulation_ms + stats.tracking_ms;
    total.Add(sum);
    cpu.Add(cpu_ms);
    cpu_sum += cpu_ms;
    pairs += static_cast<double>(CrossViewCandidatePairs(frame.detections));
    found += static_cast<double>(output);
  }
  const double n = args.frames - 1;
  cell.candidate_pairs = pairs / n;
  cell.people_found = found / n;
  cell.association_ms = association.Summary().p50;
  cell.triangulation_ms = triangulation.Summary().p50;
  cell.tracking_ms = tracking.Summary().p50;
  cell.total_ms = total.Summary().p50;
  cell.cpu_ms = cpu.Summary().p50;
  cell.mean_cpu_ms = cpu_sum / n;
  return cell;
}

int RunBenchAssociationGrid(const BenchAssociationGridArgs& args, std::ostream& out, std::ostream& err) {
  if (args.frames < 2 || args.views.empty() || args.people.empty()) {
    err << "tcap bench association: --synthetic needs --frames >= 2 and at least one --views and --people value\n";
    return 2;
  }
  out << fmt::format("bench association (synthetic): {} frames per cell (the first left out), seed {}, single thread\n",
                     args.frames, args.seed);
  out << fmt::format("{:>5} {:>6} {:>6} {:>10} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>10}\n", "views", "people",
                     "found", "pairs", "assoc", "triang", "track", "total", "cpu", "cpu mean", "us/kpair");
  for (const int v : args.views) {
    for (const int p : args.people) {
      GridCell c;
      try {
        c = RunGridCell(v, p, args);
      } catch (const std::invalid_argument& e) {
        err << "tcap bench association: " << v << " views x " << p << " people: " << e.what() << "\n";
        return 2;
      }
      const double per_kpair = c.candidate_pairs > 0 ? 1e6 * c.mean_cpu_ms / c.candidate_pairs : 0;
      out << fmt::format("{:>5} {:>6} {:>6.1f} {:>10.0f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>10.3f}\n",
                         c.views, c.people, c.people_found, c.candidate_pairs, c.association_ms, c.triangulation_ms,
                         c.tracking_ms, c.total_ms, c.cpu_ms, c.mean_cpu_ms, per_kpair);
    }
  }
  out << "ms per frame, medians: per stage (wall clock) and their total; cpu: the thread's CPU time of the whole\n"
         "frame (median, mean); us/kpair: mean CPU time per 1000 cross-view candidate pairs\n";
  return 0;
}

}  // namespace tcap
