#include "orchestration/cli/eval_shelf.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/io/io_error.h"
#include "common/io/keypoints3d_io.h"
#include "eval/shelf_gt_io.h"
#include "eval/shelf_pcp.h"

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

// `tcap replay --out DIR` writes DIR/keypoints3d/NNNNNN.json; accept DIR or DIR/keypoints3d.
std::string ResolvePredictionFolder(const std::string& dir) {
  const std::filesystem::path nested = std::filesystem::path(dir) / "keypoints3d";
  if (std::filesystem::is_directory(nested)) return nested.string();
  if (!std::filesystem::is_directory(dir)) throw IoError(dir + ": prediction folder not found");
  return dir;
}

// Reads the prediction files of frames [first, last], indexed by frame (earlier frames stay
// empty and are not scored). A replay of a sub-range starts at its first frame, so the run of
// files may begin after `first`; it ends at the first missing file. Notes what was clipped.
std::vector<std::vector<Skeleton3D>> ReadPredictions(const std::string& dir, int first, int last,
                                                     int* start, std::vector<std::string>* notes) {
  namespace fs = std::filesystem;
  auto file = [&](int f) { return (fs::path(dir) / Keypoints3DFileName(f)).string(); };
  *start = first;
  while (*start <= last && !fs::exists(file(*start))) ++*start;
  if (*start > last)
    throw IoError(fmt::format("{}: no prediction file for frames {}-{} (expected {} ...)", dir, first, last, file(first)));
  if (*start > first)
    notes->push_back(fmt::format("the predictions start at frame {} (requested {}); scoring from there", *start, first));
  std::vector<std::vector<Skeleton3D>> pred(*start);
  for (int f = *start; f <= last && fs::exists(file(f)); ++f) pred.push_back(ReadKeypoints3D(file(f)));
  return pred;
}

}  // namespace

int RunEvalShelf(const EvalShelfArgs& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.first_frame < 0) throw std::invalid_argument(fmt::format("first frame {} is negative", args.first_frame));
    if (args.last_frame >= 0 && args.last_frame < args.first_frame)
      throw std::invalid_argument(fmt::format("empty frame range {}:{}", args.first_frame, args.last_frame));
    const ShelfGroundTruth gt = LoadShelfGroundTruth(args.gt_path);
    const int gt_last = static_cast<int>(gt.size()) - 1;
    if (args.first_frame > gt_last)
      throw std::invalid_argument(fmt::format("first frame {} is past the last GT frame {}", args.first_frame, gt_last));
    std::vector<std::string> notes;
    int start = 0;
    const std::vector<std::vector<Skeleton3D>> pred = ReadPredictions(
        ResolvePredictionFolder(args.pred_dir), args.first_frame,
        args.last_frame < 0 ? gt_last : std::min(args.last_frame, gt_last), &start, &notes);

    ShelfEvalOptions options;
    options.first_frame = start;
    options.last_frame = args.last_frame;
    options.head = args.head;
    ShelfReport report = EvaluateShelf(gt, pred, options);
    report.notes.insert(report.notes.begin(), notes.begin(), notes.end());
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

namespace {

/// Sets the frames of "A:B" (either side may be empty: from 0, to the end) on `shelf`;
/// false when `text` is not such a range. An empty text keeps all frames.
bool ParseFrameRange(const std::string& text, EvalShelfArgs* shelf) {
  if (text.empty()) return true;
  const auto colon = text.find(':');
  if (colon == std::string::npos) return false;
  try {
    shelf->first_frame = colon == 0 ? 0 : std::stoi(text.substr(0, colon));
    shelf->last_frame = colon + 1 == text.size() ? -1 : std::stoi(text.substr(colon + 1));
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

}  // namespace

void AddEvalCommand(CLI::App& app, CommandAction* action) {
  struct Args {
    EvalShelfArgs shelf;
    std::string frames, head = "frame";
  };
  auto args = std::make_shared<Args>();
  CLI::App* eval = app.add_subcommand("eval", "Score predictions against ground truth");
  eval->require_subcommand(1);
  CLI::App* cmd = eval->add_subcommand("shelf", "PCP on the Shelf benchmark (lenient, strict, missed-counts)");
  cmd->add_option("--gt", args->shelf.gt_path, "Shelf ground truth (gt.txt layout)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--pred", args->shelf.pred_dir, "Prediction folder (keypoints3d/ or the folder holding it)")
      ->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--frames", args->frames, "Frame range A:B (inclusive), default all ground-truth frames");
  cmd->add_option("--head", args->head, "Head-top model: frame (fitted head frame) or reference (FORMAT.md 7)")
      ->check(CLI::IsMember({"frame", "reference"}))->capture_default_str();
  cmd->add_option("--json", args->shelf.json_out, "Also write the report as JSON to this file");
  cmd->add_flag("--fit-head", args->shelf.fit_head, "Fit the head-frame model on these frames and print it");
  cmd->callback([action, args] {
    *action = [args] {
      EvalShelfArgs shelf = args->shelf;
      if (!ParseFrameRange(args->frames, &shelf)) {
        std::cerr << "tcap eval shelf: --frames expects A:B (e.g. 0:149), got '" << args->frames << "'\n";
        return 2;
      }
      shelf.head = args->head == "reference" ? HeadModelKind::kReference : HeadModelKind::kHeadFrame;
      return RunEvalShelf(shelf, std::cout, std::cerr);
    };
  });
}

}  // namespace tcap
