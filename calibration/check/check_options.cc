#include "calibration/check/check_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {

void CalibrationCheckOptions::Validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("CalibrationCheckOptions: ") + what);
  };
  require(min_score >= 0, "min_score must be >= 0");
  require(min_views >= 3, "min_views must be >= 3 (leaving one view out must leave two)");
  require(gate_fraction > 0 && std::isfinite(gate_fraction), "gate_fraction must be > 0");
  require(gate_min_px >= 0 && std::isfinite(gate_min_px), "gate_min_px must be >= 0 (pixels)");
  require(support_outlier_px > 0, "support_outlier_px must be > 0 (pixels)");
  require(window_frames >= 1, "window_frames must be >= 1");
  require(min_samples >= 1, "min_samples must be >= 1");
  require(baseline_windows >= 1, "baseline_windows must be >= 1");
  require(baseline_min_px > 0, "baseline_min_px must be > 0 (pixels)");
  require(min_shift_px >= 0, "min_shift_px must be >= 0 (pixels)");
  require(rig_ratio > 1, "rig_ratio must be > 1");
  require(persist_windows >= 1, "persist_windows must be >= 1");
}

}  // namespace tcap
