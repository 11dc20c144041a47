#include "fusion/node/fusion_node.h"

#include <stdexcept>

#include "common/io/http_access.h"
#include "common/skeleton/layout.h"
#include "fusion/export/vmc_sender.h"
#include "fusion/node/fusion_loop.h"
#include "fusion/viewer/live_viewer.h"

namespace tcap {

void FusionNodeOptions::Validate() const {
  const SkeletonLayout* known = FindLayout(layout);
  if (!known) throw std::invalid_argument("FusionNodeOptions: layout '" + layout + "' is not BODY25, COCO17 or SHELF15");
  if (fit && known != &Body25Layout())
    throw std::invalid_argument("FusionNodeOptions: fit needs layout BODY25, not " + layout);
  if (!(idle_timeout_s > 0)) throw std::invalid_argument("FusionNodeOptions: idle_timeout_s must be > 0");
  if (!metrics_address.empty() && MetricsPort(metrics_address) != 0)  // throws naming a malformed address
    RequireTokenOffLoopback("FusionNodeOptions: metrics_address", metrics_address, metrics_token,
                            "set metrics_token (tcap-fusion --metrics-token-file FILE)");
  if (fit && out.empty()) throw std::invalid_argument("FusionNodeOptions: fit needs an output folder (out)");
  if (feedback && !fit) throw std::invalid_argument("FusionNodeOptions: feedback needs fit");
  if (!dump_masks.empty() && !feedback) throw std::invalid_argument("FusionNodeOptions: dump_masks needs feedback");
  if (!vmc.empty() && !fit) throw std::invalid_argument("FusionNodeOptions: vmc streams the fitted bodies: it needs fit");
  if (!vmc.empty()) exporter::ParseVmcAddress(vmc);  // throws naming a malformed address
  if (!viewer.empty()) viewer::ViewerServerOptions{viewer, viewer_three_dir, viewer_token}.Validate();
  if (feedback) occupancy.Validate();
  if (!(final_parts_wait_ms >= 0)) throw std::invalid_argument("FusionNodeOptions: final_parts_wait_ms must be >= 0");
  if (!(late_warning_fraction > 0 && late_warning_fraction <= 1))
    throw std::invalid_argument("FusionNodeOptions: late_warning_fraction must be in (0, 1]");
  if (!(late_window_s > 0)) throw std::invalid_argument("FusionNodeOptions: late_window_s must be > 0");
  if (check_calibration) calibration_check.Validate();
  association.Validate();
}

FusionNode::FusionNode(FusionNodeOptions options, std::vector<Camera> cameras)
    : options_(std::move(options)), cameras_(std::move(cameras)) {
  if (cameras_.empty()) throw std::invalid_argument("FusionNode: the rig has no camera");
  options_.assembly.camera_count = static_cast<int>(cameras_.size());
  options_.assembly.complete_frames = options_.recorded;
  if (options_.recorded) options_.idle_timeout_s = std::max(options_.idle_timeout_s, options_.assembly.stall_ms / 1000);
  options_.Validate();
  options_.assembly.Validate();
}

FusionRunSummary FusionNode::Run(const std::atomic<bool>& stop) {
  fusion_node_internal::FusionLoop loop(options_, cameras_);
  return loop.Run(stop);
}

}  // namespace tcap
