#include "orchestration/eval_shelf.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/io/io_error.h"
#include "common/io/keypoints3d_io.h"
#include "common/io/shelf_gt_io.h"
#include "common/metrics/shelf_pcp.h"

namespace tcap {
namespace {

nlohmann::json FitToJson(const HeadModelFit& fit) {
  nlohmann::json by_blend = nlohmann::json::array();
  for (const auto& [w, rms] : fit.rms_by_blend) by_blend.push_back({{"up_blend", w}, {"rms_m", rms}});
  return {{"up_blend", fit.model.up_blend},         {"bottom_up", fit.model.bottom_up},
          {"bottom_forward", fit.model.bottom_forward}, {"top_up", fit.model.top_up},
          {"top_forward", fit.model.top_forward},   {"samples", fit.samples},
          {"rms_bottom_m", fit.rms_bottom},         {"rms_top_m", fit.rms_top},
          {"rms_by_blend", by_blend}};
}

void PrintFit(const HeadModelFit& fit, const ShelfReport& refit, std::ostream& out) {
  const HeadModel& m = fit.model;
  out << fmt::format("\nFitted head-frame model ({} matched person-frames):\n", fit.samples);
  out << fmt::format("  HeadModel{{up_blend = {:.2f}, bottom_up = {:.4f}, bottom_forward = {:.4f}, top_up = {:.4f}, "
                     "top_forward = {:.4f}}}\n",
                     m.up_blend, m.bottom_up, m.bottom_forward, m.top_up, m.top_forward);
  out << fmt::format("  RMS residual: bottom of head {:.4f} m, top of head {:.4f} m\n", fit.rms_bottom, fit.rms_top);
  out << "  RMS over both head joints by up_blend:";
  for (const auto& [w, rms] : fit.rms_by_blend) out << fmt::format("  {:.2f}: {:.4f}", w, rms);
  out << "\n  A1-A3 mean with the fitted model (fitted on these same frames, so optimistic):";
  for (const PcpTable& t : refit.tables) out << fmt::format("  {} {:.4f}", PcpRuleName(t.rule), t.a123_mean);
  out << "\n";
}

}  // namespace

int RunEvalShelf(const EvalShelfArgs& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.first_frame < 0) throw std::invalid_argument(fmt::format("first frame {} is negative", args.first_frame));
    if (args.last_frame >= 0 && args.last_frame < args.first_frame)
      throw std::invalid_argument(fmt::format("empty frame range {}:{}", args.first_frame, args.last_frame));
    const ShelfGroundTruth gt = LoadShelfGroundTruth(args.gt_path);
    const std::vector<std::vector<Skeleton3D>> pred = ReadKeypoints3DFolder(args.pred_dir);
    if (pred.empty()) throw IoError(args.pred_dir + ": no prediction frames (expected 000000.json, 000001.json, ...)");

    ShelfEvalOptions options;
    options.first_frame = args.first_frame;
    options.last_frame = args.last_frame;
    options.head = args.head;
    const ShelfReport report = EvaluateShelf(gt, pred, options);
    if (report.frames_scored == 0)
      throw std::invalid_argument(fmt::format("no frame to score: requested {}:{}, GT has {} frames, predictions {}",
                                              args.first_frame, args.last_frame, gt.size(), pred.size()));
    PrintShelfReport(report, out);

    nlohmann::json json = nlohmann::json::parse(ShelfReportToJson(report));
    if (args.fit_head) {
      const HeadModelFit fit = FitHeadModelDetailed(CollectShelfMatches(gt, pred, options));
      ShelfEvalOptions refit_options = options;
      refit_options.head = HeadModelKind::kHeadFrame;
      refit_options.head_model = fit.model;
      PrintFit(fit, EvaluateShelf(gt, pred, refit_options), out);
      json["head_fit"] = FitToJson(fit);
    }
    if (!args.json_out.empty()) {
      std::ofstream file(args.json_out);
      file << json.dump(2) << "\n";
      if (!file) throw IoError(args.json_out + ": cannot write the JSON report");
      out << "\nJSON report written to " << args.json_out << "\n";
    }
    return 0;
  } catch (const IoError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tcap
