#pragma once
/// @file Readers for 2D detections: the 4D-association text format (FORMAT.md 2), OpenPose
/// `*_keypoints.json` files, and a per-camera folder of either.

#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"

namespace tcap {

/// Largest per-joint candidate count accepted from a detection file; real detectors give
/// at most a handful, so anything larger means a corrupt or misaligned file.
constexpr int kMaxCandidatesPerJoint = 64;

/// Exponent applied to every PAF score on load (FORMAT.md 2: the reference reader raises
/// PAF entries to the power 0.2, and all thresholds downstream assume it).
constexpr double kPafExponent = 0.2;

/// Loads one camera's 4D-association detection file (`detection/<name>.txt`): one
/// ViewDetections per frame in the Body25Layout() (25 joints, 26 PAFs in file order).
/// Normalised coordinates become pixels (x (W-1), y (H-1)) with W, H from `camera`;
/// every PAF entry is raised to kPafExponent (zeros stay 0).
/// @throws IoError "file:line: frame f, joint j (Name): expected ..., found ..." for a
/// missing or unreadable file, a skeleton type other than 4 (BODY25), counts outside
/// 0..kMaxCandidatesPerJoint, coordinates outside [-0.05, 1.05], scores or PAF entries that
/// are non-finite or outside [0, 10], a truncated file, or data after the last frame.
std::vector<ViewDetections> LoadDetections4DA(const std::string& path, const Camera& camera);

/// Loads one OpenPose `*_keypoints.json` file (people[].pose_keypoints_2d, 3 J values
/// x, y, confidence in pixels). Every keypoint with confidence > 0 becomes a candidate.
/// OpenPose has already grouped keypoints into people, so PAF(a, b) = 1 when candidates a
/// and b belong to the same person (for every limb of `layout`) and 0 otherwise.
/// A joint found in more than kMaxCandidatesPerJoint people keeps its kMaxCandidatesPerJoint
/// most confident candidates (a crowd would make association cost explode); the number
/// dropped goes to `*dropped_candidates` when given.
/// @throws IoError naming the file and field for invalid JSON, a missing `people` or
/// `pose_keypoints_2d`, a value count other than 3 J, non-finite values, or a confidence
/// outside [0, 1].
ViewDetections LoadOpenPoseJson(const std::string& path, const SkeletonLayout& layout,
                                int* dropped_candidates = nullptr);

/// Loads every camera's detections from `dir`, each camera's stream on its own: indexed
/// [camera][frame], cameras in the order of `cameras`, frame counts as the files have them
/// (unsynchronised recordings differ). Either `dir/<camera name>.txt` exists for every camera
/// (4D-association text, see LoadDetections4DA) or `dir/<camera name>/` folders of OpenPose
/// `*_keypoints.json` files (one per frame, BODY25), in the order of the frame number in
/// their names (the last digit run: "2_keypoints.json" before "10_keypoints.json"). Candidates
/// an OpenPose frame has beyond kMaxCandidatesPerJoint are dropped with a warning on stderr
/// that counts them.
/// @throws IoError naming the expected file or folder for a missing camera; plus any error
/// of the per-file readers.
std::vector<std::vector<ViewDetections>> LoadDetectionStreams(const std::string& dir,
                                                              const std::vector<Camera>& cameras);

/// The detections of a synchronised rig (LoadDetectionStreams) indexed [frame][view].
/// @throws IoError as LoadDetectionStreams, and naming the frame counts when cameras
/// disagree on them.
std::vector<FrameDetections> LoadDetectionSequence(const std::string& dir, const std::vector<Camera>& cameras);

}  // namespace tcap
