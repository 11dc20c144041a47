#pragma once
/// @file The hand detector in RoI_alpha (HandDetector, Zhang et al., ICCV 2021, Section 4.1)
/// on MediaPipe's palm detector (palm_decoder.h): the RoI is cropped square, run through
/// the network, and each palm becomes a hand box (RoI_beta).
///
/// Palm -> hand box: MediaPipe grows a palm into its hand crop by shifting the palm box
/// half its size toward the fingers (wrist -> middle-finger MCP) and scaling it 2.6 times;
/// that crop includes the landmark network's margin (1.3, hand_landmark_network.h), so the
/// tight hand box here is the same square at 2.6 / 1.3 = 2 palm sizes, axis-aligned (the
/// bounding square of the rotated one would overstate a tilted hand).

#include "edge/bootstrap/part_backends.h"
#include "edge/detectors/network_model.h"
#include "edge/detectors/palm_decoder.h"

namespace tcap {

/// Where the palm model is and how palms become hand boxes.
struct PalmDetectorOptions {
  std::string model_dir;  ///< the folder tcap models import wrote (required)
  std::string model = "handdetect-128";  ///< or "handdetect-192", "handdetect" (256; HandBackendOptions::palm_model)
  /// The RoI is cropped as a square of its longer side times this. The detector was trained
  /// on whole frames where a palm is small; a RoI_alpha (0.3 m) filled by a hand hides it.
  /// Measured on samples.jpg's group photo (12 wrist RoIs): 1 palm found at 1.0, 10 at 2.0.
  double roi_margin = 2.0;
  double hand_scale = 2.0;    ///< hand box side in palm sizes (see the file comment)
  double finger_shift = 0.5;  ///< palm sizes from the palm centre toward the fingers
  PalmDecoderOptions decoder;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// The hand box of a palm (input pixels in, same units out; see the file comment).
PixelBox HandBoxOfPalm(const Palm& palm, double hand_scale, double finger_shift);

/// HandDetector on the palm model. Not thread safe (one network per instance).
class PalmHandDetector : public HandDetector {
 public:
  /// @throws std::invalid_argument for invalid options; std::runtime_error for a missing or
  /// corrupt model.
  explicit PalmHandDetector(PalmDetectorOptions options);
  /// Hand boxes (image pixels) of the palms found in `roi`, highest score first; empty for
  /// a RoI off the image or empty.
  /// @throws std::invalid_argument when frame.image is null or not 8-bit.
  std::vector<DetectedBox> Detect(const ViewFrame& frame, const PixelBox& roi) override;

 private:
  PalmDetectorOptions options_;
  NetworkModel network_;
  std::vector<PalmAnchor> anchors_;
};

}  // namespace tcap
