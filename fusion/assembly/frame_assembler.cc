#include "fusion/assembly/frame_assembler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {

void FrameAssemblerOptions::Validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("FrameAssemblerOptions: ") + what);
  };
  require(camera_count >= 1, "camera_count must be >= 1");
  require(deadline_ms >= 0, "deadline_ms must be >= 0");
  require(drop_after_missed >= 1, "drop_after_missed must be >= 1");
  require(max_pending_frames >= 1, "max_pending_frames must be >= 1");
  require(stall_ms > 0, "stall_ms must be > 0");
  frame_ids.Validate();
}

FrameAssembler::FrameAssembler(const FrameAssemblerOptions& options, const SkeletonLayout& layout)
    : options_(options),
      layout_(&layout),
      delivery_(options.camera_count),
      last_heard_(options.camera_count),
      guard_(std::max(options.camera_count, 1), options.frame_ids) {
  options_.Validate();
  layout.Validate();
}

namespace {

/// Shaped for the layout, and every number finite (a sample off the wire can be anything).
bool Acceptable(const ViewDetections& d, const SkeletonLayout& layout) {
  if (DetectionsShapeError(d, layout)) return false;
  for (const Eigen::MatrixXd& paf : d.pafs)
    if (!paf.allFinite()) return false;
  for (const auto& joint : d.candidates)
    for (const JointCandidate& c : joint)
      if (!c.pixel.allFinite() || !std::isfinite(c.score)) return false;
  return true;
}

}  // namespace

SampleVerdict FrameAssembler::Add(int camera, int64_t frame_id, ViewDetections detections, Clock::time_point now) {
  if (camera < 0 || camera >= options_.camera_count) return SampleVerdict::kBadCamera;
  CameraDelivery& cam = delivery_[camera];
  last_heard_[camera] = now;
  if (!guard_.Inside(camera, frame_id, last_assembled_)) {
    const std::optional<int64_t> jump = guard_.Jump();
    if (!jump) {
      ++cam.out_of_window;
      return SampleVerdict::kOutOfWindow;
    }
    JumpTo(*jump);
  }
  if (frame_id <= last_assembled_) {
    ++cam.late;
    return SampleVerdict::kLate;
  }
  if (!Acceptable(detections, *layout_)) {
    ++cam.rejected;
    return SampleVerdict::kMalformed;
  }
  auto it = std::lower_bound(pending_.begin(), pending_.end(), frame_id,
                             [](const Pending& p, int64_t id) { return p.frame_id < id; });
  if (it == pending_.end() || it->frame_id != frame_id) {
    const auto deadline = now + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double, std::milli>(options_.deadline_ms));
    it = pending_.insert(
        it, Pending{frame_id, deadline, now, std::vector<std::optional<ViewDetections>>(options_.camera_count)});
  }
  if (it->views[camera]) {
    ++cam.rejected;
    return SampleVerdict::kDuplicate;
  }
  it->views[camera] = std::move(detections);
  if (!cam.expected) cam.expected = true;  // a dropped camera is back
  return SampleVerdict::kAccepted;
}

bool FrameAssembler::Complete(const Pending& p) const {
  for (int c = 0; c < options_.camera_count; ++c)
    if (delivery_[c].expected && !p.views[c]) return false;
  return true;
}

AssembledFrame FrameAssembler::Assemble(Pending&& p) {
  AssembledFrame frame;
  frame.frame_id = p.frame_id;
  frame.complete = true;
  frame.present.assign(options_.camera_count, false);
  frame.views.reserve(options_.camera_count);
  for (int c = 0; c < options_.camera_count; ++c) {
    CameraDelivery& cam = delivery_[c];
    if (p.views[c]) {
      frame.views.push_back(std::move(*p.views[c]));
      frame.present[c] = true;
      ++cam.received;
      cam.consecutive_missed = 0;
    } else {
      frame.views.push_back(ViewDetections::Empty(layout_->joint_count(), layout_->limb_count()));
      ++cam.missing;
      if (cam.expected) frame.complete = false;
      if (++cam.consecutive_missed >= options_.drop_after_missed) cam.expected = false;
    }
  }
  last_assembled_ = p.frame_id;
  return frame;
}

FrameAssembler::Clock::time_point FrameAssembler::StallTime(const Pending& p, int c) const {
  // Silent since its last sample, whatever it was; a camera never heard since the frame began.
  const Clock::time_point heard = last_heard_[c] ? *last_heard_[c] : p.created;
  return heard + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(options_.stall_ms));
}

void FrameAssembler::DropStalled(const Pending& p, Clock::time_point now) {
  for (int c = 0; c < options_.camera_count; ++c) {
    CameraDelivery& cam = delivery_[c];
    if (cam.expected && !p.views[c] && now >= StallTime(p, c)) {
      cam.expected = false;
      ++cam.stalls;
    }
  }
}

void FrameAssembler::JumpTo(int64_t frame_id) {
  for (Pending& p : pending_) jumped_.push_back(Assemble(std::move(p)));
  pending_.clear();
  last_assembled_ = frame_id - 1;
  ++clock_jumps_;
}

bool FrameAssembler::DiscardImplausibleOldest() {
  const Pending& oldest = pending_.front();
  if (guard_.Near(oldest.frame_id, last_assembled_)) return false;
  for (int c = 0; c < options_.camera_count; ++c)
    if (oldest.views[c]) ++delivery_[c].out_of_window;
  pending_.pop_front();
  return true;
}

std::vector<AssembledFrame> FrameAssembler::Poll(Clock::time_point now) {
  std::vector<AssembledFrame> ready = std::move(jumped_);
  jumped_.clear();
  while (!pending_.empty()) {
    if (DiscardImplausibleOldest()) continue;
    Pending& oldest = pending_.front();
    const bool overfull = static_cast<int>(pending_.size()) > options_.max_pending_frames;
    if (options_.complete_frames) DropStalled(oldest, now);
    const bool timed_out = !options_.complete_frames && now >= oldest.deadline;
    if (!Complete(oldest) && !timed_out && !overfull) break;
    ready.push_back(Assemble(std::move(oldest)));
    pending_.pop_front();
  }
  return ready;
}

std::vector<AssembledFrame> FrameAssembler::Flush() {
  std::vector<AssembledFrame> ready = std::move(jumped_);
  jumped_.clear();
  while (!pending_.empty()) {
    if (DiscardImplausibleOldest()) continue;
    ready.push_back(Assemble(std::move(pending_.front())));
    pending_.pop_front();
  }
  return ready;
}

std::optional<FrameAssembler::Clock::time_point> FrameAssembler::NextDeadline() const {
  if (pending_.empty()) return std::nullopt;
  const Pending& oldest = pending_.front();
  if (!options_.complete_frames) return oldest.deadline;
  std::optional<Clock::time_point> earliest;
  for (int c = 0; c < options_.camera_count; ++c)
    if (delivery_[c].expected && !oldest.views[c]) {
      const Clock::time_point t = StallTime(oldest, c);
      if (!earliest || t < *earliest) earliest = t;
    }
  return earliest;
}

}  // namespace tcap
