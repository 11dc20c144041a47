#include "orchestration/bench/bench_interaction.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/body_model/builtin_model.h"

namespace tcap {
namespace {

/// Every person followed by one track all along, with a limb of noise at most.
void ExpectEverybodyFollowed(const InteractionScore& s) {
  EXPECT_EQ(s.identity_switches, 0);
  EXPECT_EQ(s.missed, 0);
  EXPECT_LT(s.wrong_limb_rate, 0.005);
}

/// The crowd at five views, 60 frames, `seed`: every track follows somebody, with and
/// without feedback, and feedback is no worse.
void ExpectNoGhostInTheCrowd(uint64_t seed) {
  const InteractionAblationRow row =
      RunInteractionAblation(BuiltinBodyModel(), {"crowd"}, {5}, 60, seed, CloseInteractionDetector()).at(0);
  EXPECT_EQ(row.off.extra_tracks, 0);
  EXPECT_EQ(row.on.extra_tracks, 0);
  EXPECT_EQ(row.on.TrackingErrors(), 0);
  EXPECT_LE(row.on.wrong_limb_rate, row.off.wrong_limb_rate + 0.001);  // a limb of noise
}

/// One scenario at Shelf's five views, 60 frames, with and without feedback, the detector
/// continuing hidden limbs onto the partner with probability `takeover`.
InteractionAblationRow AtFiveViews(const std::string& scenario, uint64_t seed, double takeover) {
  DetectorErrorModel detector = CloseInteractionDetector();
  detector.hidden_limb_takeover_rate = takeover;
  return RunInteractionAblation(BuiltinBodyModel(), {scenario}, {5}, 60, seed, detector).at(0);
}

TEST(BenchInteraction, ScoresAssociationWithAndWithoutFeedback) {
  TotalWorldOptions world;
  world.scenario = "hug";
  world.frame_count = 15;
  const InteractionScore off = RunInteraction(BuiltinBodyModel(), world, false);
  const InteractionScore on = RunInteraction(BuiltinBodyModel(), world, true);
  for (const InteractionScore& s : {off, on}) {
    EXPECT_EQ(s.person_frames, 2 * 10);  // two people, 15 frames minus 5 of warm-up
    EXPECT_EQ(s.missed, 0);
    EXPECT_EQ(s.identity_switches, 0);
    EXPECT_LT(s.joint_mm, 15.0);
    EXPECT_LT(s.wrong_limb_rate, 0.02);
  }
  EXPECT_EQ(off.feedback_ms, 0.0);
  EXPECT_GT(on.feedback_ms, 0.0);
}

// The feedback ablation (Zhang et al., ICCV 2021, Section 6) on close interaction at
// Shelf's 5 views, with a detector that confuses limbs across people and continues every
// hidden limb onto the partner: with feedback, association must be strictly better over the
// scenes (tracking errors: misses, extra tracks and identity switches; and wrong limbs), and
// no scene clearly worse. (At 6 and 8 views association alone now gets these scenes nearly
// right, with exchanged crossed limbs and merged duplicate tracks, and there is little left
// for the masks.)
TEST(BenchInteraction, FeedbackIsStrictlyBetterOnCloseInteraction) {
  std::vector<InteractionAblationRow> rows;
  for (uint64_t seed : {1, 2})
    for (const char* scenario : {"hug", "interaction", "handshake"}) rows.push_back(AtFiveViews(scenario, seed, 1.0));
  long errors_off = 0, errors_on = 0;
  double wrong_off = 0, wrong_on = 0;
  for (const InteractionAblationRow& row : rows) {
    SCOPED_TRACE(row.scenario + " with " + std::to_string(row.views) + " views");
    errors_off += row.off.TrackingErrors();
    errors_on += row.on.TrackingErrors();
    wrong_off += row.off.wrong_limb_rate;
    wrong_on += row.on.wrong_limb_rate;
    EXPECT_LE(row.on.TrackingErrors(), row.off.TrackingErrors());
    EXPECT_LE(row.on.wrong_limb_rate, row.off.wrong_limb_rate + 0.002);  // a limb or two of noise
    EXPECT_EQ(row.on.missed, 0);
  }
  EXPECT_LE(errors_on, errors_off);
  EXPECT_LT(wrong_on + errors_on, wrong_off + errors_off);
  EXPECT_LT(wrong_on, 0.5 * wrong_off) << "feedback should remove most wrong limbs";
}

// Association alone, at 6 and 8 views with the confusing detector, follows everybody in
// close interaction: births that stitched two people together (a fifth person made of parts
// of others, a torso 0.86 m long, a partial proposal born beside the complete one) cost
// "interaction" 9.4 % wrong limbs and 10 identity switches at 6 views, 1.7 % at 8.
TEST(BenchInteraction, AssociationAloneFollowsEverybodyAtSixAndEightViews) {
  const std::vector<InteractionAblationRow> rows = RunInteractionAblation(
      BuiltinBodyModel(), {"hug", "interaction", "handshake"}, {6, 8}, 60, 1, CloseInteractionDetector());
  for (const InteractionAblationRow& row : rows) {
    SCOPED_TRACE(row.scenario + " with " + std::to_string(row.views) + " views");
    ExpectEverybodyFollowed(row.off);
    ExpectEverybodyFollowed(row.on);
  }
}

// Feedback is never worse than without (the paper's claim), on scenes association already
// gets right at Shelf's five views: a hug (wrists seen against the partner's back) and the
// crowd. Masks that divided every candidate among all the people around it took wrists from
// their own tracks there (hug 0.23 % wrong limbs against 0, crowd 2.7 % against 1.7 %).
// "enter" (150 frames: a person walks in beside another and reaches across them) as well.
TEST(BenchInteraction, FeedbackIsNoWorseWhereAssociationIsAlreadyRight) {
  std::vector<InteractionAblationRow> rows =
      RunInteractionAblation(BuiltinBodyModel(), {"hug", "crowd"}, {5}, 60, 1, CloseInteractionDetector());
  for (const InteractionAblationRow& row :
       RunInteractionAblation(BuiltinBodyModel(), {"enter"}, {5}, 150, 1, CloseInteractionDetector()))
    rows.push_back(row);
  for (const InteractionAblationRow& row : rows) {
    SCOPED_TRACE(row.scenario + " with " + std::to_string(row.views) + " views");
    EXPECT_LE(row.on.identity_switches, row.off.identity_switches);
    EXPECT_LE(row.on.wrong_limb_rate, row.off.wrong_limb_rate + 0.001);  // a limb of noise
    EXPECT_LT(row.on.joint_mm, row.off.joint_mm + 0.5);
    EXPECT_EQ(row.on.missed, 0);
  }
}

// The crowd, seed 2: two views' 2D people of two different persons matched (their rays met
// 60-75 cm from anybody) and a ghost head and shoulders was born. Without feedback it died
// within frames; with feedback its fitted body's masks kept its candidates for it (7 extra
// track-frames, against 1). The three other views see that place empty, and deny the birth.
TEST(BenchInteraction, AGhostThatOtherViewsShowEmptyIsNotBorn) { ExpectNoGhostInTheCrowd(2); }

// Crowd, seed 9, five views: rays of three views' joints of different people crossed at
// head height, 35-95 cm from anybody, and a head, shoulders and arms were born there in the
// first frames. Each of its candidates was somebody else's, whose ray also passes through
// that person's joint. Without feedback it lived 9 frames; with feedback its fitted body's
// masks kept the candidates for it all 55 scored frames. It is forgotten (FindGhosts).
TEST(BenchInteraction, AGhostMadeOfOtherPeoplesDetectionsIsForgotten) { ExpectNoGhostInTheCrowd(9); }

// Two people first seen inside a hug (seed 14, no limb taken over): mixed 2D parses gave
// three newborns, and tracking sorted them into one whole person and the other cut in two,
// an upper body and a lower body that met at the mid-hip, each a track of its own for all 55
// scored frames (25 % wrong limbs without feedback, 3 identity switches with). The two
// parts have the mid-hip in common (FollowOnePerson) and are merged within 17 frames.
TEST(BenchInteraction, APersonCutIntoUpperAndLowerBodyTracksIsJoinedBack) {
  const InteractionAblationRow row = AtFiveViews("hug", 14, 0.0);
  EXPECT_LT(row.off.wrong_limb_rate, 0.10);
  EXPECT_LT(row.off.extra_tracks, 20);
  EXPECT_EQ(row.off.identity_switches, 0);
  EXPECT_LT(row.on.wrong_limb_rate, 0.01);
  EXPECT_LE(row.on.TrackingErrors(), 2);
}

// People crossing (seed 11, half the hidden limbs taken over): one of them was followed as
// an upper body and, from frame 0, a lower body that also held a shoulder and an elbow of
// somebody else. Most of what the two have in common coincides, and they are one person.
TEST(BenchInteraction, TwoPartsOfOnePersonJoinThoughOneHoldsAFewJointsOfSomebodyElse) {
  ExpectEverybodyFollowed(AtFiveViews("cross", 11, 0.5).off);
}

// A hug (seed 27, every hidden limb taken over) without feedback: a birth inside the hug
// cut one person into two tracks, and each part also held a limb of the partner, which the
// partner's own track held too, so the parts never followed one person and stayed apart
// (5.2 % wrong limbs, 29 extra track-frames). The parts let go of the partner's limbs
// (FindDoublyHeldJoints) and are merged.
TEST(BenchInteraction, PartsOfOnePersonThatEachHoldAPartnersLimbAreJoined) {
  const InteractionAblationRow row = AtFiveViews("hug", 27, 1.0);
  EXPECT_LT(row.off.wrong_limb_rate, 0.01);
  EXPECT_LE(row.off.extra_tracks, 2);
  EXPECT_EQ(row.off.identity_switches, 0);
  EXPECT_LT(row.on.wrong_limb_rate, 0.01);
  EXPECT_EQ(row.on.TrackingErrors(), 0);
}

// The crowd, seed 16, five views: feet a person had never been seen with stayed unestimated
// though two to four views detected them. Their ankle was detected in two other views, where
// its PAF placed the toe in one view at most, and without a prediction nothing else could.
// CompleteUnpredictedJoints triangulates them from the views that missed the ankle once the
// ankle is established: wrong limbs (most of them limbs with a joint missing) fall from
// 1.45 % to 1.14 %, both ways.
TEST(BenchInteraction, FeetSeenByViewsThatMissedTheAnkleAreEstimated) {
  const InteractionAblationRow row = AtFiveViews("crowd", 16, 0.0);
  EXPECT_LT(row.off.wrong_limb_rate, 0.0125);
  EXPECT_LT(row.on.wrong_limb_rate, 0.0125);
  EXPECT_EQ(row.off.TrackingErrors(), 0);
  EXPECT_EQ(row.on.TrackingErrors(), 0);
}

// A detector that continues a hidden limb onto the other person's joint nearby, with a real
// limb's PAF (OpenPose in close interaction; Shelf's A2 wrist): at Shelf's five views, the
// four people of "interaction" are each followed by one track. With half the hidden limbs
// taken over, one actor's head and arm and another's leg made a fifth person, who kept the
// arm (4.8 % wrong limbs without feedback).
TEST(BenchInteraction, HiddenLimbsTakenOverByAnotherPersonDoNotMakeAFifthPerson) {
  const InteractionAblationRow row = AtFiveViews("interaction", 1, 0.5);
  ExpectEverybodyFollowed(row.off);
  ExpectEverybodyFollowed(row.on);
}

// Two people first seen inside a hug (seed 3) were born with each other's right foot, from
// the ankle down, and tracking kept it: 16.7 % wrong limbs without feedback. The PAFs of
// every view that sees both feet link each knee to the other's ankle, and the feet are
// exchanged (SwapCrossedLimbs): everybody is followed without masks too.
TEST(BenchInteraction, PeopleBornInsideAHugWithEachOthersFootGetTheirOwnBack) {
  const InteractionAblationRow row = AtFiveViews("hug", 3, 0.0);
  ExpectEverybodyFollowed(row.off);
  ExpectEverybodyFollowed(row.on);
}

// Every hidden limb taken over, hug, seed 2: the second person was followed by two tracks
// from split views, one of which also held some garbage joints of the takeover's links; the
// mean distance over those kept the two apart and the scorer's match flipped between them
// (16 identity switches with feedback). Counting coinciding joints merges them.
TEST(BenchInteraction, APersonFollowedTwiceFromSplitViewsIsMergedThoughSomeJointsAreOff) {
  const InteractionAblationRow row = AtFiveViews("hug", 2, 1.0);
  ExpectEverybodyFollowed(row.on);
  EXPECT_EQ(row.off.identity_switches, 0);
}

// The same detector on a hug, every hidden limb taken over: without masks association lost
// whole limbs to the partner (45 % wrong limbs, 10 identity switches); the masks of the
// fitted bodies (Zhang et al., ICCV 2021, Eq. 6) keep most of them with their owner (8 %).
TEST(BenchInteraction, FeedbackKeepsLimbsThatTheDetectorGaveToThePartner) {
  const InteractionAblationRow row = AtFiveViews("hug", 1, 1.0);
  EXPECT_LT(row.on.wrong_limb_rate, 0.12);
  EXPECT_LE(row.on.wrong_limb_rate, row.off.wrong_limb_rate);
  EXPECT_LE(row.on.TrackingErrors(), row.off.TrackingErrors());
}

}  // namespace
}  // namespace tcap
