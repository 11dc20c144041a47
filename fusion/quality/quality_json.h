#pragma once
/// @file The quality report as JSON (the file `tcap report` writes). Unknown figures
/// (NaN: nothing measured, no fps, no parts recorded) are JSON null; ratios are fractions
/// in [0, 1], lengths metres, errors pixels, accelerations m/s^2.

#include <string>

#include "fusion/quality/quality_report.h"

namespace tcap::quality {

/// The report as an indented JSON document: "frames" (counts, main id), "summary" (the
/// acceptance figures), "reprojection" (overall, per camera x joint, per joint),
/// "people" (per id: timeline runs, bones, symmetry, joint motion, part rates) and the
/// "options" used.
std::string QualityReportJson(const QualityReport& report);

/// Writes QualityReportJson to `path`, creating missing parent folders.
/// @throws IoError naming the file when it cannot be written.
void WriteQualityReportJson(const std::string& path, const QualityReport& report);

}  // namespace tcap::quality
