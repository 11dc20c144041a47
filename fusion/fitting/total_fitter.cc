#include "fusion/fitting/total_fitter.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <stdexcept>
#include <thread>

#include "common/skeleton/body25.h"

namespace tcap {

TotalFitter::TotalFitter(const BodyModel& model, std::vector<Camera> cameras, FittingOptions options)
    : model_(model), cameras_(std::move(cameras)), options_(options) {
  options_.Validate();
  if (cameras_.empty()) throw std::invalid_argument("TotalFitter: empty camera rig");
  const int workers = options_.threads > 0 ? options_.threads : std::max(1u, std::thread::hardware_concurrency());
  for (int i = 0; i < workers; ++i) fitters_.push_back(std::make_unique<PersonFitter>(model_, cameras_, options_));
}

TotalFitter::~TotalFitter() = default;

std::vector<FittedBody> TotalFitter::Fit(const std::vector<Skeleton3D>& skeletons,
                                         const std::vector<PartObservation>& parts) {
  ++frame_;
  const int n = static_cast<int>(skeletons.size());
  std::vector<PersonFitInput> inputs(n);
  for (int i = 0; i < n; ++i) {
    inputs[i].skeleton = &skeletons[i];
    const auto it = previous_.find(skeletons[i].id);
    if (it != previous_.end() && frame_ - it->second.last_frame <= forget_after_frames) {
      inputs[i].previous = &it->second.params;
    }
    for (const PartObservation& part : parts) {
      if (part.person_id == skeletons[i].id) inputs[i].parts.push_back(&part);
    }
  }
  std::vector<FittedBody> out(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<int> next{0};
  const auto work = [&](PersonFitter* fitter) {
    for (int i = next++; i < n; i = next++) {
      try {
        const PersonFitResult r = fitter->Fit(inputs[i]);
        out[i] = {skeletons[i].id, r.params, r.stage1_ms, r.stage2_ms, r.hand_views, r.left_hand_views, r.face_views};
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const int workers = std::min<int>(static_cast<int>(fitters_.size()), n);
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(work, fitters_[w].get());
  if (n > 0) work(fitters_[0].get());
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  for (const FittedBody& body : out) previous_[body.id] = {body.params, frame_};
  for (auto it = previous_.begin(); it != previous_.end();) {
    it = frame_ - it->second.last_frame > forget_after_frames ? previous_.erase(it) : std::next(it);
  }
  return out;
}

std::pair<Eigen::Matrix3Xd, std::vector<bool>> RefinedExtremities(const BodyModel& model, const FittedBody& body) {
  const std::vector<ModelPoint>& body25 = model.keypoints().body25;
  if (body25.size() != 25) throw std::invalid_argument("RefinedExtremities: model " + model.name() + " has no BODY_25 keypoints");
  std::vector<bool> refine(25, false);
  refine[body25::kLWrist] = body.left_hand_views > 0;
  refine[body25::kRWrist] = body.hand_views > body.left_hand_views;
  if (body.face_views > 0) {
    for (int j : body25::kHeadJoints) refine[j] = true;
  }
  return {model.Points(body.params, body25), refine};
}

}  // namespace tcap
