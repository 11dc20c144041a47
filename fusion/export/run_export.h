#pragma once
/// @file Exporting a run folder: per person, one file of the chosen format in the output
/// folder, named person_<id>.<extension>. Animation formats (BVH, GLB, FBX) go through the
/// shared animated skeleton (person_animation.h), the mesh formats (GLB, FBX) add the body
/// model's mesh in the person's shape (skinned_mesh.h); marker formats (TRC) go through the
/// person's marker track (marker_track.h). A new format adds a writer and a case here.

#include <string>
#include <vector>

#include "common/body_model/body_model.h"
#include "fusion/export/person_animation.h"

namespace tcap::exporter {

/// The file formats.
enum class ExportFormat {
  kBvh,  ///< animation: bvh_writer.h
  kTrc,  ///< markers: trc_writer.h
  kGlb,  ///< skinned mesh and animation: gltf_writer.h (glTF 2.0 binary)
  kFbx,  ///< skinned mesh and animation: fbx_writer.h
};

/// "bvh", "trc", "glb", "fbx".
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
  /// GLB and FBX are always in metres (glTF's unit); other values are refused.
  double units_per_metre = 0.0;
  PersonAnimationOptions animation;  ///< poses where the run has no fit

  /// @throws std::invalid_argument naming the field: empty run_dir, person < -1, fps <= 0,
  /// units_per_metre < 0 (or other than 0 or 1 for GLB and FBX), invalid animation options.
  void Validate() const;
};

/// One written file.
struct ExportedFile {
  std::string path;
  int person_id = 0;
  int first_frame = 0;      ///< run frame of the file's first frame
  int frames = 0;           ///< frames in the file (first to last appearance)
  int channels = 0;         ///< BVH, GLB, FBX: joints; TRC: markers
  int fitted_frames = 0;    ///< animations: frames posed from the run's fits
  int skeleton_frames = 0;  ///< animations: frames posed by fitting the skeleton here
  int held_frames = 0;      ///< animations: frames holding an earlier pose (person absent)
  int mesh_vertices = 0;    ///< GLB, FBX: vertices of the skinned mesh
  int morph_targets = 0;    ///< GLB: expression morph targets of the mesh (FBX: none, fbx_writer.h)
};

/// Writes one file per person (or the one `person`), in increasing id order. `model` poses
/// the people and gives the mesh: the model the run was fitted with (the built-in one, or
/// the official SMPL-X file the run used), since betas mean different shapes in each.
/// @throws IoError for a missing or bad run folder or file, or an output that cannot be
/// written; std::invalid_argument for invalid options, a `person` the run does not have
/// (the message lists the ids it has), or a person that cannot be exported.
std::vector<ExportedFile> ExportRun(const BodyModel& model, const RunExportOptions& options);

}  // namespace tcap::exporter
