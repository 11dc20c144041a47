#include "calibration/check/calibration_checker.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "calibration/check/leave_one_out.h"
#include "fusion/quality/sample_statistics.h"

namespace tcap {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The per-axis median of residual vectors.
Eigen::Vector2d MedianShift(const std::vector<Eigen::Vector2d>& residuals) {
  std::vector<double> x, y;
  for (const Eigen::Vector2d& r : residuals) {
    x.push_back(r.x());
    y.push_back(r.y());
  }
  return {Median(x), Median(y)};
}

ResidualStats Summarise(const std::vector<Eigen::Vector2d>& residuals) {
  std::vector<double> length;
  for (const Eigen::Vector2d& r : residuals) length.push_back(r.norm());
  ResidualStats s;
  s.median_px = Median(length);
  s.p90_px = Quantile(length, 0.9);
  s.count = residuals.size();
  s.shift = MedianShift(residuals);
  s.shift_px = s.shift.norm();
  return s;
}

}  // namespace

std::string DescribeMove(const CameraCheck& c) {
  if (c.against_rig)
    return fmt::format("camera {} moved at about frame {}: residual shift {:.1f} px where the other cameras show "
                       "{:.1f} px (off from its first frames)",
                       c.camera, c.moved_at_frame, c.after_px, c.before_px);
  return fmt::format("camera {} moved at about frame {}: residual shift {:.1f} px -> {:.1f} px", c.camera,
                     c.moved_at_frame, c.before_px, c.after_px);
}

CalibrationChecker::CalibrationChecker(std::vector<Camera> cameras, CalibrationCheckOptions options)
    : cameras_(std::move(cameras)), options_(options), progress_(cameras_.size()) {
  options_.Validate();
  if (cameras_.size() < 3)
    throw std::invalid_argument("CalibrationChecker: the check needs at least 3 cameras (leaving one out must leave "
                                "two), the rig has " + std::to_string(cameras_.size()));
  for (const Camera& camera : cameras_) {
    CameraCheck s;
    s.camera = camera.name();
    s.latest = Summarise({});
    s.baseline_px = s.before_px = s.after_px = kNaN;
    state_.push_back(s);
  }
}

std::optional<CheckWindow> CalibrationChecker::AddFrame(std::int64_t frame_id, const FrameDetections& views,
                                                        const std::vector<Skeleton3D>& people) {
  std::vector<bool> moved;
  for (const CameraCheck& s : state_) moved.push_back(s.moved);
  return AddResiduals(frame_id, LeaveOneOutResiduals(cameras_, views, people, options_, moved));
}

std::optional<CheckWindow> CalibrationChecker::AddResiduals(
    std::int64_t frame_id, const std::vector<std::vector<Eigen::Vector2d>>& residuals) {
  if (residuals.size() != cameras_.size())
    throw std::invalid_argument("CalibrationChecker: " + std::to_string(residuals.size()) + " residual lists for " +
                                std::to_string(cameras_.size()) + " cameras");
  if (origin_ && frame_id < last_frame_)
    throw std::invalid_argument("CalibrationChecker: frame " + std::to_string(frame_id) + " after frame " +
                                std::to_string(last_frame_) + " (frames must come in increasing order)");
  if (!origin_) origin_ = frame_id;
  std::optional<CheckWindow> closed;
  const std::int64_t index = (frame_id - *origin_) / options_.window_frames;
  if (index != open_index_) {
    if (open_frames_ > 0) closed = Close();
    open_index_ = index;
  }
  for (size_t c = 0; c < cameras_.size(); ++c) {
    if (residuals[c].empty()) continue;
    Progress& p = progress_[c];
    p.open.insert(p.open.end(), residuals[c].begin(), residuals[c].end());
    p.recent.push_back({frame_id, MedianShift(residuals[c])});
  }
  ++open_frames_;
  last_frame_ = frame_id;
  return closed;
}

std::optional<CheckWindow> CalibrationChecker::Finish() {
  if (open_frames_ == 0) return std::nullopt;
  return Close();
}

CheckWindow CalibrationChecker::Close() {
  CheckWindow window;
  window.first_frame = *origin_ + open_index_ * options_.window_frames;
  window.last_frame = window.first_frame + options_.window_frames - 1;
  window.frames = open_frames_;
  for (Progress& p : progress_) {
    window.cameras.push_back(Summarise(p.open));
    p.open.clear();
  }
  open_frames_ = 0;
  Judge(&window);
  // Keep the frames ShiftOnset may need: this window and the persist_windows before it.
  const std::int64_t keep_from = window.first_frame - std::int64_t{options_.persist_windows} * options_.window_frames;
  for (Progress& p : progress_)
    while (!p.recent.empty() && p.recent.front().frame < keep_from) p.recent.pop_front();
  return window;
}

double CalibrationChecker::RelativeShift(std::size_t c, const ResidualStats& stats) const {
  const double baseline = state_[c].baseline_px;  // from earlier windows only
  return stats.shift_px / std::max(options_.baseline_min_px, std::isnan(baseline) ? 0.0 : baseline);
}

void CalibrationChecker::Judge(CheckWindow* window) {
  const size_t n = cameras_.size();
  window->judged.assign(n, false);
  window->suspect.assign(n, false);
  std::vector<double> relative(n, kNaN);
  for (size_t c = 0; c < n; ++c) {
    window->judged[c] = window->cameras[c].count >= static_cast<size_t>(options_.min_samples);
    if (window->judged[c]) relative[c] = RelativeShift(c, window->cameras[c]);
  }
  // The other cameras are the judged ones not flagged yet: a moved camera is not the rig.
  std::vector<double> others_shift(n, kNaN);
  int worst = -1;  // of the cameras not flagged yet, the one standing out most
  for (size_t c = 0; c < n; ++c) {
    std::vector<double> others, others_px;
    for (size_t o = 0; o < n; ++o) {
      if (o == c || !window->judged[o] || state_[o].moved) continue;
      others.push_back(relative[o]);
      others_px.push_back(window->cameras[o].shift_px);
    }
    others_shift[c] = Median(others_px);
    // One other camera cannot say which of the two is off.
    const bool stands_out = window->judged[c] && others.size() >= 2 &&
                            window->cameras[c].shift_px >= options_.min_shift_px &&
                            relative[c] >= options_.rig_ratio * Median(others);
    if (!stands_out) continue;
    if (state_[c].moved)
      window->suspect[c] = true;
    else if (worst < 0 || relative[c] > relative[worst])
      worst = static_cast<int>(c);
  }
  // One new suspect per window: a moved camera's error leaks into the residuals of the
  // cameras it helps triangulate, which can then stand out too, but never more than it.
  if (worst >= 0) window->suspect[worst] = true;
  for (size_t c = 0; c < n; ++c) Advance(c, *window, others_shift[c]);
}

void CalibrationChecker::Advance(std::size_t camera, const CheckWindow& window, double others_shift) {
  CameraCheck& s = state_[camera];
  Progress& p = progress_[camera];
  s.latest = window.cameras[camera];
  if (!window.judged[camera]) return;  // nobody seen well: the window says nothing either way
  const size_t wanted = static_cast<size_t>(options_.baseline_windows);
  if (!window.suspect[camera] && p.baseline_shifts.size() < wanted) {
    p.baseline_shifts.push_back(s.latest.shift_px);
    if (p.baseline_shifts.size() == wanted) s.baseline_px = Median(p.baseline_shifts);
  }
  if (!window.suspect[camera]) {
    s.suspect_windows = 0;
    return;
  }
  if (s.suspect_windows++ == 0) {
    p.run_frame = window.first_frame;
    p.run_against_rig = std::isnan(s.baseline_px);
    p.run_before_px = p.run_against_rig ? others_shift : s.baseline_px;
  }
  if (!s.moved && s.suspect_windows >= options_.persist_windows) Flag(camera);
}

void CalibrationChecker::Flag(std::size_t camera) {
  CameraCheck& s = state_[camera];
  const Progress& p = progress_[camera];
  // The change lies in the window before the run or in the run's first window; without
  // frames before the run the camera was off from its first frames on.
  std::vector<FrameShift> around;
  bool before = false;
  for (const FrameShift& f : p.recent) {
    if (f.frame < p.run_frame - options_.window_frames || f.frame >= p.run_frame + options_.window_frames) continue;
    around.push_back(f);
    before = before || f.frame < p.run_frame;
  }
  s.moved = true;
  // The flagging window lies wholly after the change: its shift is where the camera went.
  s.moved_at_frame = before ? ShiftOnset(around, s.latest.shift, p.run_frame) : p.run_frame;
  s.against_rig = p.run_against_rig;
  s.before_px = p.run_before_px;
  s.after_px = s.latest.shift_px;
}

}  // namespace tcap
