#pragma once
/// @file TRC (track row column) marker files as OpenSim reads them and Pose2Sim writes
/// them, for one person:
///
///   PathFileType  4  (X/Y/Z)  <file name>
///   DataRate  CameraRate  NumFrames  NumMarkers  Units  OrigDataRate  OrigDataStartFrame  OrigNumFrames
///   <fps>  <fps>  <N>  <M>  m  <fps>  <first Frame#>  <N>
///   Frame#  Time  <name 1>  ""  ""  <name 2> ...
///   ""  ""  X1  Y1  Z1  X2 ...
///   one tab-separated line per frame
///
/// Frame# is the run frame + 1 (TRC counts from 1) and Time the run frame / fps, so the
/// files of people who appear at different times share one clock. Axes: y up as Pose2Sim
/// writes (its zup2yup): TRC's (X, Y, Z) is tcap's (y, z, x). A marker not measured in a
/// frame (confidence 0, or the person absent) has three empty fields, which OpenSim reads
/// as missing.

#include <Eigen/Core>
#include <string>

#include "fusion/export/marker_track.h"

namespace tcap::exporter {

/// Options of WriteTrc.
struct TrcOptions {
  /// Length unit per metre: 1 (m, Pose2Sim's and the default), 100 (cm) or 1000 (mm).
  double units_per_metre = 1.0;

  /// @throws std::invalid_argument naming the field for another unit.
  void Validate() const;
};

/// TRC's axes from tcap's world: (x, y, z) -> (y, z, x), Pose2Sim's Z-up to Y-up.
Eigen::Matrix3d TrcFromWorld();

/// The TRC text of `markers` at `fps`; `file_name` goes in the first line.
/// @throws std::invalid_argument for fps <= 0, invalid options or an empty track.
std::string TrcText(const MarkerTrack& markers, double fps, const std::string& file_name,
                    const TrcOptions& options = {});

/// Writes TrcText to `path` (its folder must exist; its file name goes in the header).
/// @throws IoError naming the file when it cannot be written; std::invalid_argument as TrcText.
void WriteTrc(const std::string& path, const MarkerTrack& markers, double fps, const TrcOptions& options = {});

}  // namespace tcap::exporter
