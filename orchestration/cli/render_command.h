#pragma once
/// @file `tcap render RUN`: pictures of a capture run to look at. For every camera of the
/// run (RUN/inputs.json) its video with the run's results drawn over it (RUN/run.tcaprec:
/// rig, tracked skeletons, hands and faces; RUN/keypoints3d/, RUN/smpl/: skeletons and
/// fitted bodies, see fusion/output/overlay_drawing.h), a mosaic video of all cameras,
/// and a PNG contact sheet of a few mosaic frames:
///
///   <out>/<camera>.mp4     one per camera (MPEG-4 part 2; MJPG .avi when the FFmpeg
///                          writer is missing)
///   <out>/mosaic.mp4       all cameras tiled within 1920 x 1080, names and frame numbers
///   <out>/contact_sheet.png
///
/// Videos play at the inputs' frame rate; frame i of every video is run frame
/// first_frame + i.

#include <ostream>
#include <string>

#include "orchestration/cli/command.h"

namespace CLI {
class App;
}

namespace tcap {

/// Arguments of RunRender.
struct RenderArgs {
  std::string run_dir;       ///< the run folder (written by tcap process or tcap cluster)
  std::string out_dir;       ///< where the pictures go; empty: <run_dir>/render
  double scale = 0.5;        ///< overlay pixels per camera pixel (OverlayOptions::scale)
  std::string mesh = "shade";  ///< fitted meshes: "shade", "wire" or "off"
  int sheet_frames = 6;      ///< frames on the contact sheet (0: no sheet)
  bool per_camera = true;    ///< write <camera>.mp4 (the mosaic is always written)
  bool detections = false;   ///< also draw the recorded 2D body candidates
};

/// Renders the run (see the file comment), printing what it wrote on `out`. Returns 0 on
/// success; 2 for bad input, with a message on `err` naming the file: a missing
/// inputs.json or run.tcaprec, an unreadable or inconsistent one (cameras of the manifest
/// and the recording differ), a corrupt keypoints3d or smpl file, invalid arguments, or
/// no camera whose frames can be read. A camera whose video cannot be opened is reported
/// and drawn as a labelled blank tile in the mosaic; the others are rendered. Frames a
/// video lacks are black, counted and reported per camera.
int RunRender(const RenderArgs& args, std::ostream& out, std::ostream& err);

/// Adds `tcap render RUN [--out DIR] [--scale S] [--mesh wire|shade|off] [--sheet-frames N]
/// [--no-per-camera] [--detections]` (command.h).
void AddRenderCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
