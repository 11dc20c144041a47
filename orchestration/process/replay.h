#pragma once
/// @file `tcap replay`: the body pipeline over a recorded sequence.

#include <ostream>
#include <string>

#include "fusion/association/association_options.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// Arguments of RunReplay.
struct ReplayArgs {
  std::string calibration;  ///< 4D-association JSON or OpenCV YAML calibration
  std::string detections;   ///< folder: <camera>.txt (4D-association text) or <camera>/ of OpenPose JSON
  std::string recording;    ///< or a tcap recording (rig included): then calibration/detections are unused
  std::string out;          ///< output folder; keypoints3d/NNNNNN.json are written in it
  int first_frame = 0;
  int last_frame = -1;      ///< inclusive; -1 = the last frame
  AssociationOptions options;
  /// Feedback (Zhang et al., ICCV 2021, Section 6): fit the built-in body model to each
  /// frame's people, render their visibility masks and weigh the next frame's tracking
  /// edges with them (Eq. 6).
  bool feedback = false;
  /// With feedback: write every frame's masks as OpenEXR (WriteMaskExr, tau per person) to
  /// <dump_masks>/<frame 6 digits>_<camera index>.exr. Empty: no dumps.
  std::string dump_masks;
};

/// Loads the sequence, runs 4D association and tracking frame by frame and writes one
/// EasyMocap keypoints3d file per frame (BODY_25, metres, world frame). Shows a progress
/// bar on a terminal and prints a one-line summary to `out`. Returns the exit code:
/// 0 on success, 2 on unreadable input (the message names the file and the fix).
int RunReplay(const ReplayArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap replay` (command.h).
void AddReplayCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
