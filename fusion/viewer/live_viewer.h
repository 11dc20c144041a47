#pragma once
/// @file The live 3D view of a running fusion node (FusionNodeOptions::viewer): a
/// ViewerServer whose scene is the rig's cameras, fed each processed frame's skeletons
/// with the newest fitted body of each person (fits run one frame behind the skeletons, so
/// a mesh is a frame older than its skeleton) and the node's own figures.

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "common/body_model/body_model.h"
#include "fusion/viewer/viewer_frame.h"
#include "fusion/viewer/viewer_server.h"

namespace tcap::viewer {

/// A viewer of live frames. ShowFrame from one thread; SetFits from any.
class LiveViewer {
 public:
  /// Starts serving (ViewerServer's exceptions). `node_name` names the figures' row.
  LiveViewer(const ViewerServerOptions& options, const std::vector<Camera>& cameras, const BodyModel& model,
             std::string node_name);

  /// Broadcasts frame `frame`: `skeletons` with the kept fit of the same id (its mesh, and
  /// its keypoints when they hold hands and face), the node's `latency_ms` and its frame
  /// rate over the last frames. Returns at once (ViewerServer::Broadcast).
  void ShowFrame(int64_t frame, const std::vector<Skeleton3D>& skeletons, double latency_ms);
  /// Keeps the fitted people (posed here, on the caller's thread) for the next frames.
  void SetFits(const std::vector<FittedPerson>& fitted);

  const ViewerServer& server() const { return server_; }

 private:
  const BodyModel& model_;
  ViewerServer server_;
  std::string node_name_;
  std::mutex mutex_;  // guards fits_
  std::vector<ViewerPerson> fits_;
  std::chrono::steady_clock::time_point last_frame_{};
  double interval_s_ = -1;  // smoothed time between frames (-1 until two frames)
};

}  // namespace tcap::viewer
