#include "fusion/export/run_export.h"

#include <cctype>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <system_error>

#include "common/io/io_error.h"
#include "fusion/export/bvh_writer.h"
#include "fusion/export/fbx_writer.h"
#include "fusion/export/gltf_writer.h"
#include "fusion/export/marker_track.h"
#include "fusion/export/run_outputs.h"
#include "fusion/export/skinned_mesh.h"
#include "fusion/export/trc_writer.h"

namespace tcap::exporter {
namespace {

namespace fs = std::filesystem;

/// The tracks to export: all, or the one asked for.
std::vector<const PersonTrack*> Chosen(const std::map<int, PersonTrack>& tracks, const RunExportOptions& o) {
  std::vector<const PersonTrack*> chosen;
  std::string ids;
  for (const auto& [id, track] : tracks) {
    if (o.person < 0 || o.person == id) chosen.push_back(&track);
    ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  }
  if (tracks.empty()) throw std::invalid_argument(o.run_dir + ": no person in any frame: nothing to export");
  if (chosen.empty())
    throw std::invalid_argument(o.run_dir + ": no person " + std::to_string(o.person) + " (the run has " + ids + ")");
  return chosen;
}

/// Writes the animation formats (BVH, GLB, FBX) of `track` to `file->path`.
void WriteAnimation(const BodyModel& model, const PersonTrack& track, const RunExportOptions& o, ExportedFile* file) {
  const AnimatedSkeleton animation = AnimatePerson(model, track, o.fps, o.animation);
  if (o.format == ExportFormat::kBvh) {
    BvhOptions bvh;
    if (o.units_per_metre > 0) bvh.units_per_metre = o.units_per_metre;
    WriteBvh(file->path, animation, bvh);
  } else {
    const SkinnedMesh mesh = MakeSkinnedMesh(model, animation.betas);
    if (o.format == ExportFormat::kGlb) WriteGlb(file->path, animation, mesh);
    else WriteFbx(file->path, animation, mesh);
    file->mesh_vertices = mesh.vertex_count();
    // The FBX goes without them (fbx_writer.h).
    file->morph_targets = o.format == ExportFormat::kGlb ? static_cast<int>(mesh.morph_targets.size()) : 0;
  }
  file->frames = animation.frame_count();
  file->channels = animation.joint_count();
  file->fitted_frames = animation.CountFrames(PoseSource::kFit);
  file->skeleton_frames = animation.CountFrames(PoseSource::kSkeleton);
  file->held_frames = animation.CountFrames(PoseSource::kHeld);
}

ExportedFile WritePerson(const BodyModel& model, const PersonTrack& track, const RunExportOptions& o,
                         const std::string& path) {
  ExportedFile file;
  file.path = path;
  file.person_id = track.id;
  file.first_frame = track.first_frame;
  if (o.format != ExportFormat::kTrc) {
    WriteAnimation(model, track, o, &file);
  } else {
    const MarkerTrack markers = MarkersOfPerson(track);
    TrcOptions trc;
    if (o.units_per_metre > 0) trc.units_per_metre = o.units_per_metre;
    WriteTrc(path, markers, o.fps, trc);
    file.frames = markers.frame_count();
    file.channels = markers.marker_count();
  }
  return file;
}

}  // namespace

const char* ExportFormatName(ExportFormat format) {
  switch (format) {
    case ExportFormat::kBvh: return "bvh";
    case ExportFormat::kTrc: return "trc";
    case ExportFormat::kGlb: return "glb";
    case ExportFormat::kFbx: return "fbx";
  }
  return "?";
}

ExportFormat ParseExportFormat(const std::string& name) {
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (ExportFormat f : {ExportFormat::kBvh, ExportFormat::kTrc, ExportFormat::kGlb, ExportFormat::kFbx})
    if (lower == ExportFormatName(f)) return f;
  throw std::invalid_argument("export format '" + name + "': expected bvh, trc, glb or fbx");
}

void RunExportOptions::Validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("RunExportOptions." + what); };
  if (run_dir.empty()) fail("run_dir: empty (the run's output folder)");
  if (person < -1) fail("person must be a track id >= 0 or -1 (every person), found " + std::to_string(person));
  if (!(fps > 0)) fail("fps must be > 0, found " + std::to_string(fps));
  if (!(units_per_metre >= 0)) fail("units_per_metre must be >= 0 (0: the format's default)");
  if ((format == ExportFormat::kGlb || format == ExportFormat::kFbx) && units_per_metre != 0 && units_per_metre != 1)
    fail("units_per_metre: " + std::string(ExportFormatName(format)) + " files are in metres (give 0 or 1)");
  animation.Validate();
}

std::vector<ExportedFile> ExportRun(const BodyModel& model, const RunExportOptions& options) {
  options.Validate();
  const std::map<int, PersonTrack> tracks = ReadPersonTracks(options.run_dir);
  const std::vector<const PersonTrack*> chosen = Chosen(tracks, options);
  const fs::path out = options.out_dir.empty() ? fs::path(options.run_dir) / "export" : fs::path(options.out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw IoError(out.string() + ": cannot create the output folder: " + ec.message());
  std::vector<ExportedFile> files;
  for (const PersonTrack* track : chosen) {
    const std::string name = "person_" + std::to_string(track->id) + "." + ExportFormatName(options.format);
    files.push_back(WritePerson(model, *track, options, (out / name).string()));
  }
  return files;
}

}  // namespace tcap::exporter
