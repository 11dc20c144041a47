#pragma once
/// @file `tcap eval shelf`: scores BODY_25 3D predictions against the Shelf ground truth
/// with the PCP protocol of FORMAT.md 7 (eval/shelf_pcp.h).

#include <iostream>
#include <string>

#include "eval/shelf_convert.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// Arguments of `tcap eval shelf --gt FILE --pred DIR [--frames A:B] [--head reference|frame]
/// [--json FILE] [--fit-head]`.
struct EvalShelfArgs {
  std::string gt_path;   ///< Shelf GT text file (FORMAT.md 5)
  std::string pred_dir;  ///< EasyMocap keypoints3d folder, BODY_25, 000000.json ...
  int first_frame = 0;
  int last_frame = -1;  ///< inclusive; -1 = all GT frames
  HeadModelKind head = HeadModelKind::kHeadFrame;
  std::string json_out;  ///< if not empty, the report as JSON is written here
  bool fit_head = false;  ///< also fit and print HeadModel coefficients on the scored frames
};

/// Loads GT and predictions, scores frames [first, last] intersected with the frames both
/// have (saying so when the predictions are shorter), prints the report to `out` and
/// optionally writes the JSON. With fit_head, also prints the fitted head-frame model and
/// the A1-A3 means it would give (optimistic: fitted and scored on the same frames).
/// @returns 0 on success; 2 with the error message on `err` for unreadable or invalid files,
/// an empty frame range or an unwritable JSON path.
int RunEvalShelf(const EvalShelfArgs& args, std::ostream& out, std::ostream& err = std::cerr);

/// Registers `tcap eval shelf` (command.h).
void AddEvalCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
