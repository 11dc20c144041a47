#pragma once
/// @file Exporting a run folder: per person, one file of the chosen format in the output
/// folder, named person_<id>.<extension>. Animation formats (BVH) go through the shared
/// animated skeleton (person_animation.h); marker formats (TRC) through the person's
/// marker track (marker_track.h). A new format adds a writer and a case here.

#include <string>
#include <vector>

#include "common/body_model/body_model.h"
#include "fusion/export/person_animation.h"

namespace tcap::exporter {

/// The file formats.
enum class ExportFormat {
  kBvh,  ///< animation: bvh_writer.h
  kTrc,  ///< markers: trc_writer.h
};

/// "bvh", "trc".
const char* ExportFormatName(ExportFormat format);
/// The format called `name` (case-insensitive).
/// @throws std::invalid_argument listing the known names for another.
ExportFormat ParseExportFormat(const std::string& name);

/// What to export.
struct RunExportOptions {
  std::string run_dir;   ///< RUN: RUN/keypoints3d, RUN/smpl (run_outputs.h)
  std::string out_dir;   ///< where the files go (created when missing); empty: RUN/export
  ExportFormat format = ExportFormat::kBvh;
  int person = -1;       ///< the one track id to export; -1: every person
  double fps = 0.0;      ///< frame rate of the run (Hz, > 0; the CLI reads RUN/inputs.json)
  /// Length unit per metre; 0: the format's default (BVH 100, centimetres; TRC 1, metres).
  double units_per_metre = 0.0;
  PersonAnimationOptions animation;  ///< poses where the run has no fit

  /// @throws std::invalid_argument naming the field: empty run_dir, person < -1, fps <= 0,
  /// units_per_metre < 0, invalid animation options.
  void Validate() const;
};

/// One written file.
struct ExportedFile {
  std::string path;
  int person_id = 0;
  int first_frame = 0;      ///< run frame of the file's first frame
  int frames = 0;           ///< frames in the file (first to last appearance)
  int channels = 0;         ///< BVH: joints; TRC: markers
  int fitted_frames = 0;    ///< BVH: frames posed from the run's fits
  int skeleton_frames = 0;  ///< BVH: frames posed by fitting the skeleton here
  int held_frames = 0;      ///< BVH: frames holding an earlier pose (person absent)
};

/// Writes one file per person (or the one `person`), in increasing id order.
/// @throws IoError for a missing or bad run folder or file, or an output that cannot be
/// written; std::invalid_argument for invalid options, a `person` the run does not have
/// (the message lists the ids it has), or a person that cannot be exported.
std::vector<ExportedFile> ExportRun(const BodyModel& model, const RunExportOptions& options);

}  // namespace tcap::exporter
