#include "fusion/export/trc_writer.h"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "fusion/export/text_file.h"

namespace tcap::exporter {
namespace {

/// TRC's name of a length unit.
std::string UnitName(double units_per_metre) {
  if (units_per_metre == 1.0) return "m";
  if (units_per_metre == 100.0) return "cm";
  if (units_per_metre == 1000.0) return "mm";
  return "";
}

/// The five header lines.
std::string Header(const MarkerTrack& m, double fps, const std::string& file_name, const std::string& units) {
  std::string text = fmt::format("PathFileType\t4\t(X/Y/Z)\t{}\n", file_name);
  text += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
  text += fmt::format("{:g}\t{:g}\t{}\t{}\t{}\t{:g}\t{}\t{}\n", fps, fps, m.frame_count(), m.marker_count(), units, fps,
                      m.first_frame + 1, m.frame_count());
  std::string names = "Frame#\tTime", axes = "\t";
  for (int k = 0; k < m.marker_count(); ++k) {
    names += "\t" + m.names[k] + "\t\t";  // a name heads its X, Y and Z columns
    axes += fmt::format("\tX{0}\tY{0}\tZ{0}", k + 1);
  }
  return text + names + "\n" + axes + "\n";
}

}  // namespace

void TrcOptions::Validate() const {
  if (UnitName(units_per_metre).empty())
    throw std::invalid_argument("TrcOptions.units_per_metre must be 1 (m), 100 (cm) or 1000 (mm), found " +
                                std::to_string(units_per_metre));
}

Eigen::Matrix3d TrcFromWorld() {
  Eigen::Matrix3d m;
  m << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  return m;
}

std::string TrcText(const MarkerTrack& m, double fps, const std::string& file_name, const TrcOptions& options) {
  options.Validate();
  if (!(fps > 0)) throw std::invalid_argument("TrcText: fps must be > 0, found " + std::to_string(fps));
  if (m.frames.empty() || m.names.empty())
    throw std::invalid_argument("TrcText: person " + std::to_string(m.person_id) + " has no frames or no markers");
  std::string text = Header(m, fps, file_name, UnitName(options.units_per_metre));
  for (int f = 0; f < m.frame_count(); ++f) {
    const Eigen::Matrix4Xd& frame = m.frames[f];
    if (frame.cols() != m.marker_count())
      throw std::invalid_argument(fmt::format("TrcText: person {} frame {}: {} markers, expected {}", m.person_id,
                                              m.first_frame + f, frame.cols(), m.marker_count()));
    const int run_frame = m.first_frame + f;
    text += fmt::format("{}\t{:.6f}", run_frame + 1, run_frame / fps);
    for (int k = 0; k < m.marker_count(); ++k) {
      if (!(frame(3, k) > 0)) {
        text += "\t\t\t";
        continue;
      }
      const Eigen::Vector3d p = options.units_per_metre * (TrcFromWorld() * frame.col(k).head<3>());
      text += fmt::format("\t{:.6f}\t{:.6f}\t{:.6f}", p.x(), p.y(), p.z());
    }
    text += "\n";
  }
  return text;
}

void WriteTrc(const std::string& path, const MarkerTrack& markers, double fps, const TrcOptions& options) {
  WriteTextFile(path, TrcText(markers, fps, std::filesystem::path(path).filename().string(), options));
}

}  // namespace tcap::exporter
