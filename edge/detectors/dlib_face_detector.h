#pragma once
/// @file The 68-landmark face backend on dlib (King, "Dlib-ml", JMLR 2009): the HOG frontal
/// face detector (Dalal & Triggs, CVPR 2005) finds the face box inside the head's RoI_alpha,
/// and the ensemble of regression trees (Kazemi & Sullivan, CVPR 2014) trained on iBUG 300-W
/// places the 68 landmarks in iBUG order, the layout tcap uses for faces (part_observation.h;
/// Zhang et al., ICCV 2021, Section 4 use the same 68 points). The model is Debian's
/// libdlib-data file shape_predictor_68_face_landmarks.dat.
///
/// Tracking (DlibFaceOptions::track): HOG is most of the cost (about 10 ms a face; the
/// predictor about 1 ms). A face HOG found in a view's previous frame, centred in this
/// frame's RoI, gives the box from its landmarks instead: HOG's box kept where it was
/// relative to the landmarks' extent when HOG found it, as MediaPipe crops each frame from
/// the last frame's face landmarks.

#include <memory>
#include <string>

#include "edge/bootstrap/part_backends.h"

namespace tcap {

/// How the dlib face backend looks at a RoI.
struct DlibFaceOptions {
  /// The shape predictor model (iBUG 300-W, 68 points). Debian: `apt-get install libdlib-data`.
  std::string predictor_path = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
  /// Added around the RoI on each side, as a fraction of its size, before HOG runs: a
  /// RoI_alpha from a slightly off skeleton may cut the face, and HOG needs the face's edges.
  double roi_margin = 0.25;
  /// The RoI is resized to this side (px) for HOG, up or down: HOG's window is 80 x 80 px,
  /// so small RoIs (distant people) must be upsampled to be found, and large ones are shrunk
  /// so that the cost per face stays bounded.
  double hog_roi_px = 200.0;
  /// Added to the HOG detector's SVM threshold (dlib's adjust_threshold): below 0 finds more
  /// faces, including false ones.
  double hog_threshold = 0.0;
  /// Where HOG finds no face, use a box derived from the RoI itself. The head RoI_alpha is
  /// a sphere of 0.15 m around the head centre (Eq. 1), so a centred square of about 0.6 of it
  /// spans a face (about 0.18 m), a usable box for the shape predictor, which refines it.
  bool fallback_to_roi = true;
  /// Side of the fallback box as a fraction of the RoI's shorter side.
  double fallback_box_scale = 0.6;
  /// Landmark confidence when HOG found the face. dlib's regression trees give no score per
  /// landmark, so every landmark in the image gets the confidence of how its box was found.
  double hog_confidence = 0.9;
  /// Landmark confidence on a fallback box: lower, as nothing confirmed there is a face.
  double fallback_confidence = 0.4;
  /// Track faces found by HOG into the next frame (see the file comment). Faces on a
  /// fallback box are not tracked: the next frame runs HOG again.
  bool track = true;
  /// With track, a RoI where HOG found no face is searched again after this many frames
  /// (search_schedule.h); in between it gets the fallback box (or nothing without
  /// fallback_to_roi). 1: HOG every frame.
  int hog_search_interval = 2;

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// FaceLandmarkDetector on dlib. The 100 MB predictor (about 0.7 s to load) is loaded once
/// per path and shared by every instance; it is const-callable from any thread. Each
/// instance has its own HOG detector, which is not thread safe: use one instance per thread.
class DlibFaceLandmarkDetector : public FaceLandmarkDetector {
 public:
  /// @throws std::invalid_argument for invalid options; std::runtime_error when the
  /// predictor file is missing or corrupt, naming it and the fix.
  explicit DlibFaceLandmarkDetector(DlibFaceOptions options = {});
  ~DlibFaceLandmarkDetector() override;

  /// The face inside `roi` of frame.image (8-bit BGR or grayscale): 68 landmarks (3 x 68:
  /// full-image pixels x, y, confidence; 0 for landmarks outside the image) and as box their
  /// extent in the image, jaw to brows, as the synthetic face detector reports it (HOG's own
  /// box is tighter and cuts the jaw). Of several faces HOG finds, the one centred in the RoI
  /// nearest its centre. Empty when the RoI lies off the image, or when HOG finds no face
  /// and fallback_to_roi is off.
  /// @throws std::invalid_argument when frame.image is null or not 8-bit 1 or 3 channel.
  std::optional<FaceDetection> Detect(const ViewFrame& frame, const PixelBox& roi) override;

  int hog_runs() const { return hog_runs_; }          ///< RoIs HOG searched so far
  int tracked_faces() const { return tracked_faces_; }  ///< faces placed from tracking so far

  const DlibFaceOptions& options() const { return options_; }

 private:
  struct Impl;
  DlibFaceOptions options_;
  std::unique_ptr<Impl> impl_;
  int hog_runs_ = 0, tracked_faces_ = 0;
};

}  // namespace tcap
