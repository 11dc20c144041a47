#pragma once
/// @file tcap's built-in body model: an SMPL-X-layout model (body_model.h) generated in
/// code from published body proportions (anthropometry.h). It is the default model of the
/// synthetic world and of fitting when no official SMPL-X file is given (those files are
/// licensed and cannot ship with tcap).
///
/// What it is: the SMPL-X joint tree (smplx::Parents()) with a rest skeleton placed from
/// Drillis & Contini / Winter segment proportions at a 1.75 m stature; a hand-designed
/// linear shape space of 10 betas; a coarse closed mesh (tubes around the trunk, limbs and
/// fingers, ellipsoids for the head, rounded boxes for palms and feet) with linear blend
/// skinning; marker vertices for the OpenPose BODY_25, hand and iBUG face keypoints that
/// are not joints; 10 hand-designed expression directions on the face landmarks.
///
/// What it is not: not a scanned or learned surface (the mesh is only good for silhouettes
/// and occlusion, centimetre-level); no pose correctives (pose_dirs is empty, so
/// BodyModel::Pose and ModelPointEvaluator agree exactly); the shape space is not a PCA of
/// real bodies, and its betas mean something else than an official SMPL-X file's; the face
/// and hands are schematic (plausible adult sizes, no individual detail); expressions move
/// only the face landmarks, not the mesh.
///
/// Frame and rest pose (SMPL-X canonical): metres; x = the person's left, y = up, z =
/// forward (the person faces +z). T-pose: arms along +-x (left arm toward +x), palms down,
/// fingers straight along the arm, thumbs forward, legs straight down; every joint frame
/// aligned with the model frame. The floor is y = 0: for betas = 0 the soles touch it and
/// the top of the head is at 1.75 m.
///
/// Vertex array = mesh vertices (those the faces use), then marker vertices (used by no
/// face; BuiltinMarkerBegin() is the first). Markers, in order: OpenPose eyes (left,
/// right; the pupils), ears (left, right), big toes, small toes, heels (left, right each),
/// fingertips (left thumb, index, middle, ring, pinky, then the right hand's), then the 68
/// iBUG 300-W face landmarks; BODY_25's nose is face landmark 30 (the nose tip).
///
/// Shape coefficients (betas), linear, each meant for |beta| <= 3:
///   beta0  stature: uniform scale about the floor point (0, 0, 0), +4 cm of stature per unit.
///   beta1  leg-to-trunk ratio: +1.5 cm of leg (hip height) per unit, the trunk (MidHip to
///          neck) 1.5 cm shorter; stature unchanged.
///   beta2  shoulder breadth: +2 cm biacromial breadth per unit (1 cm per side); the arms
///          and the upper chest follow.
///   beta3  hip breadth: +1.6 cm between the hips per unit (0.8 cm per side); the legs and
///          the pelvis follow.
///   beta4  arm length: upper arm and forearm +3% per unit (~1.7 cm wrist reach).
///   beta5  girth: trunk, neck and limb radii +8% per unit; mesh only, joints unchanged.
///   beta6  head size: head, face, eyes and jaw scaled +4% per unit about the head joint
///          (stature +0.6 cm per unit).
///   beta7  hand size: hands scaled +5% per unit about the wrists.
///   beta8  neck length: head +1 cm per unit above the neck joint (stature too).
///   beta9  foot length: feet +5% per unit along z about the ankles (heels back, toes forward).
///
/// Expression coefficients (face landmarks only; about the full expression at 1):
///   0 smile (corners out and up)     1 mouth open (lips apart; the jaw joint opens the jaw)
///   2 pucker (lips together, forward) 3 brow raise
///   4 brow furrow (inner brows down and together)
///   5 blink left (the person's left eye closes)  6 blink right
///   7 frown (mouth corners down)     8 cheek puff (cheek contour out)
///   9 mouth shift toward the person's left (+x)
///
/// Keypoints: BODY_25 uses joints where SMPL-X has them (neck, shoulders, elbows, wrists,
/// MidHip = pelvis, hips, knees, ankles) and markers otherwise; the hands use the wrist
/// and the 15 finger joints (OpenPose order: thumb1-3, index1-3, ...) plus fingertip
/// markers; the face uses the 68 landmarks, the lower contour, chin, lower lip and lower
/// inner lip following the jaw joint (rotating smplx::kJaw about +x opens the mouth).
///
/// Hand means: a relaxed slight curl (flexion is a rotation about the model z axis,
/// negative for the left hand, positive for the right).

#include "common/body_model/body_model.h"

namespace tcap {

namespace builtin {
inline constexpr double kMeanStature = 1.75;  ///< m, for betas = 0
inline constexpr int kMarkerCount = 88;        ///< marker vertices after the mesh
inline constexpr int kEyeMarker = 0;           ///< + 0 left, + 1 right (OpenPose eye: the pupil)
inline constexpr int kEarMarker = 2;           ///< + side
inline constexpr int kBigToeMarker = 4;        ///< + side
inline constexpr int kSmallToeMarker = 6;      ///< + side
inline constexpr int kHeelMarker = 8;          ///< + side
inline constexpr int kFingertipMarker = 10;    ///< + 5 side + finger (0 thumb .. 4 pinky)
inline constexpr int kFaceMarker = 20;         ///< + iBUG index 0..67
}  // namespace builtin

/// Generates the built-in model's data (a few milliseconds). Deterministic.
BodyModelData MakeBuiltinBodyModelData();

/// The built-in model, built once on first use (thread-safe) and shared.
const BodyModel& BuiltinBodyModel();

/// Index of the first marker vertex of the built-in model (= the number of mesh vertices).
/// Marker m (builtin::k...Marker) is vertex BuiltinMarkerBegin() + m.
int BuiltinMarkerBegin();

}  // namespace tcap
