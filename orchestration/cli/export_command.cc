#include "orchestration/cli/export_command.h"
#include "orchestration/nodes/option_checks.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "common/body_model/builtin_model.h"
#include "common/body_model/smplx_file.h"
#include "fusion/export/run_export.h"
#include "orchestration/process/run_manifest.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

/// --fps, else the run manifest's.
double FrameRate(const ExportArgs& args) {
  if (!fs::is_directory(args.run_dir))
    throw std::invalid_argument(args.run_dir +
                                ": no such run folder (give the --out folder of tcap process, replay or cluster)");
  if (args.fps > 0) return args.fps;
  const std::string path = RunManifestPath(args.run_dir);
  if (fs::exists(path)) {
    const double fps = ReadRunManifest(path).fps;
    if (fps > 0) return fps;
    throw std::invalid_argument(path + " does not know the frame rate: give --fps HZ");
  }
  throw std::invalid_argument(path + " is missing (a tcap replay run has none): give the frame rate with --fps HZ");
}

/// Length units per metre of --units; 0 for the format's default.
double UnitsPerMetre(const std::string& units) {
  if (units.empty()) return 0.0;
  if (units == "m") return 1.0;
  if (units == "cm") return 100.0;
  throw std::invalid_argument("--units " + units + ": expected m or cm");
}

std::string Describe(const exporter::ExportedFile& f, exporter::ExportFormat format) {
  std::string text = fmt::format("wrote {}: person {}, frames {}-{} ({})", f.path, f.person_id, f.first_frame,
                                 f.first_frame + f.frames - 1, f.frames);
  if (format == exporter::ExportFormat::kTrc) return text + fmt::format(", {} markers", f.channels);
  text += fmt::format(", {} joints", f.channels);
  if (format != exporter::ExportFormat::kBvh)
    text += fmt::format(", a mesh of {} vertices with {} expression morph targets", f.mesh_vertices, f.morph_targets);
  return text + fmt::format("; {} fitted, {} fitted here to the skeleton, {} held (person absent)", f.fitted_frames,
                            f.skeleton_frames, f.held_frames);
}

}  // namespace

int RunExport(const ExportArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const auto start = std::chrono::steady_clock::now();
    exporter::RunExportOptions options;
    options.run_dir = args.run_dir;
    options.out_dir = args.out_dir;
    options.format = exporter::ParseExportFormat(args.format);
    options.person = args.person;
    options.units_per_metre = UnitsPerMetre(args.units);
    options.fps = FrameRate(args);
    std::unique_ptr<BodyModel> smplx;  // the user's official model, else the built-in one
    if (!args.smplx_model.empty()) smplx = std::make_unique<BodyModel>(LoadSmplxBodyModel(args.smplx_model));
    const std::vector<exporter::ExportedFile> files = exporter::ExportRun(smplx ? *smplx : BuiltinBodyModel(), options);
    for (const exporter::ExportedFile& f : files) out << Describe(f, options.format) << "\n";
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out << fmt::format("exported {} {} file{} at {:g} fps in {:.2f} s\n", files.size(),
                       exporter::ExportFormatName(options.format), files.size() == 1 ? "" : "s", options.fps, seconds);
    return 0;
  } catch (const std::exception& e) {
    err << "tcap export: " << e.what() << "\n";
    return 2;
  }
}

void AddExportCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export", "A run's people as BVH animations, GLB or FBX skinned meshes with their animation, or TRC markers");
  cmd->add_option("--in", args->run_dir, "Run folder of tcap process, replay or cluster")->required();
  cmd->add_option("--format", args->format,
                  "bvh (animated skeleton), glb or fbx (skinned mesh, skeleton, animation) or trc (3D keypoints "
                  "as markers)")
      ->required();
  cmd->add_option("--out", args->out_dir, "Output folder (default RUN/export)");
  cmd->add_option("--person", args->person, "Only this track id (default: everyone)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--units", args->units, "m or cm (default: cm for BVH, m for TRC; GLB and FBX: m only)");
  cmd->add_option("--fps", args->fps, "Frame rate (Hz; default RUN/inputs.json's)")->check(CLI::PositiveNumber);
  cmd->add_option("--smplx-model", args->smplx_model,
                  "An official SMPL-X .npz (the model the run was fitted with) for posing and the mesh "
                  "(default: the built-in model)");
  cmd->callback([args, action] { *action = [args] {
      if (!args->out_dir.empty()) PrepareOutputFolder(args->out_dir, "--out");
      return RunExport(*args, std::cout, std::cerr);
    }; });
}

}  // namespace tcap
