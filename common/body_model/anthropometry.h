#pragma once
/// @file Published human body proportions, as fractions of stature H, shared by the
/// synthetic BODY_25 body (synthetic/body.h) and the built-in body model
/// (common/body_model/builtin_model.h).
///
/// Sources: Drillis & Contini (1966), "Body segment parameters", as tabulated in Winter,
/// "Biomechanics and Motor Control of Human Movement" (4th ed., 2009), Fig. 4.1 (marked
/// [W] below); adult means of the US Army anthropometric survey ANSUR II (Gordon et al.,
/// 2014, male and female means averaged and rounded, divided by 1.75 m; marked [A]);
/// Farkas, "Anthropometry of the Head and Face" (2nd ed., 1994), adult means rounded
/// (marked [F]). Values marked [E] are estimates that no table gives directly; the comment
/// says how they were set.

namespace tcap {

/// Segment proportions as fractions of stature H (Drillis & Contini 1966, as tabulated in
/// Winter, "Biomechanics and Motor Control of Human Movement", Fig. 4.1). Heights are
/// above the floor for an upright stance; lengths are joint-to-joint. The head and foot
/// keypoint offsets are not in that table: they are set from typical adult head and foot
/// dimensions so the OpenPose keypoints sit plausibly.
struct BodyProportions {
  static constexpr double kShoulderHeight = 0.818;  ///< acromion height
  static constexpr double kNeckHeight = 0.830;      ///< OpenPose neck: just above the shoulder line
  static constexpr double kHipHeight = 0.530;       ///< hip joint (and MidHip) height
  static constexpr double kAnkleHeight = 0.039;     ///< malleolus height
  static constexpr double kShoulderWidth = 0.259;   ///< biacromial breadth
  static constexpr double kHipWidth = 0.191;        ///< hip breadth
  /// OpenPose/COCO hip keypoints lie between the joint centres and the trochanters:
  /// about 0.7 of the hip breadth apart.
  static constexpr double kHipKeypointSpacing = 0.7 * kHipWidth;
  static constexpr double kUpperArm = 0.186;  ///< shoulder to elbow
  static constexpr double kForearm = 0.146;   ///< elbow to wrist
  static constexpr double kThigh = kHipHeight - 0.285;     ///< hip to knee (knee height 0.285): 0.245
  static constexpr double kShank = 0.285 - kAnkleHeight;   ///< knee to ankle: 0.246
  static constexpr double kTrunk = kNeckHeight - kHipHeight;  ///< MidHip to neck, upright
  static constexpr double kShoulderDrop = kNeckHeight - kShoulderHeight;  ///< neck above shoulders
  static constexpr double kFootLength = 0.152;  ///< heel to toe tip
  /// Heel and toe keypoints sit this far above the floor when the foot is flat.
  static constexpr double kSoleClearance = 0.005;
};

/// Head and face proportions (fractions of H). Heights are above the floor, upright.
struct HeadProportions {
  static constexpr double kHeadHeight = 0.130;  ///< [W] chin (menton) to vertex
  static constexpr double kChinHeight = 0.870;  ///< [W] menton height
  static constexpr double kEyeHeight = 0.936;   ///< [W] eye (pupil) height
  static constexpr double kHeadBreadth = 0.087;  ///< [A] maximum head breadth, ~15.2 cm
  static constexpr double kHeadLength = 0.112;   ///< [A] glabella to opisthocranion, ~19.6 cm
  static constexpr double kBitragionBreadth = 0.082;  ///< [A] ear to ear (tragion), ~14.3 cm
  static constexpr double kInterpupillary = 0.036;    ///< [A][F] ~6.3 cm
  static constexpr double kBiocularBreadth = 0.052;   ///< [F] outer eye corners, ~9.1 cm
  static constexpr double kIntercanthal = 0.0186;     ///< [F] inner eye corners, ~3.3 cm
  static constexpr double kMouthWidth = 0.029;        ///< [F] cheilion to cheilion, ~5.1 cm
  static constexpr double kNoseLength = 0.028;        ///< [F] nasion to subnasale, ~4.9 cm
  static constexpr double kNoseProtrusion = 0.012;    ///< [F] subnasale to nose tip (depth), ~2.1 cm
  static constexpr double kLowerFaceHeight = 0.040;   ///< [F] subnasale to menton, ~7.0 cm
  /// [E] The head joint (atlanto-occipital joint, SMPL-X's "head") sits about 3 cm below the
  /// tragion, which is at about the Frankfort plane: 0.3 head heights above the chin.
  static constexpr double kHeadJointHeight = kChinHeight + 0.30 * kHeadHeight;
};

/// Hand proportions: hand length as a fraction of H, the rest as fractions of hand length.
struct HandProportions {
  static constexpr double kHandLength = 0.108;  ///< [W] wrist crease to middle fingertip
  /// [A] Hand breadth across the metacarpal heads, thumb excluded, ~8.7 cm (0.050 H);
  /// with the adducted thumb the hand is about 0.058 H wide.
  static constexpr double kPalmBreadth = 0.050 / kHandLength;
  /// [E] Middle finger (MCP to tip) about 0.52 of the hand length, the palm the rest
  /// (Buryanov & Kotiuk 2010 bone lengths plus soft tissue give 0.50-0.54).
  static constexpr double kMiddleFinger = 0.52;
};

/// Foot proportions (fractions of H unless stated).
struct FootProportions {
  static constexpr double kFootLength = 0.152;   ///< [W] heel to toe tip
  static constexpr double kFootBreadth = 0.055;  ///< [W] across the metatarsal heads
  /// [E] The ankle (malleoli) lies about 0.23 foot lengths in front of the heel's back,
  /// the ball of the foot (metatarsophalangeal joints) about 0.73.
  static constexpr double kAnkleFromHeel = 0.23;  ///< fraction of the foot length
  static constexpr double kBallFromHeel = 0.73;   ///< fraction of the foot length
  static constexpr double kBallHeight = 0.014;    ///< [E] MTP joint centres above the floor, ~2.5 cm
};

/// Trunk and limb girth proportions (fractions of H).
struct GirthProportions {
  static constexpr double kChestBreadth = 0.174;  ///< [W] chest width at the nipples
  static constexpr double kChestDepth = 0.140;    ///< [A] ~24.5 cm
  static constexpr double kWaistBreadth = 0.170;  ///< [A] ~30 cm
  static constexpr double kWaistDepth = 0.130;    ///< [A] ~23 cm
  static constexpr double kHipBreadth = 0.191;    ///< [W] = BodyProportions::kHipWidth
  static constexpr double kThighCircumference = 0.330;  ///< [A] upper thigh, ~58 cm
  static constexpr double kCalfCircumference = 0.215;   ///< [A] ~37.5 cm
  static constexpr double kKneeCircumference = 0.215;   ///< [A] ~37.5 cm (at the patella)
  static constexpr double kAnkleCircumference = 0.130;  ///< [A] ~23 cm (just above the malleoli)
  static constexpr double kUpperArmCircumference = 0.180;  ///< [A] biceps, relaxed, ~31.5 cm
  static constexpr double kForearmCircumference = 0.160;   ///< [A] ~28 cm
  static constexpr double kWristCircumference = 0.095;     ///< [A] ~16.6 cm
  static constexpr double kNeckCircumference = 0.205;      ///< [A] ~36 cm
};

}  // namespace tcap
