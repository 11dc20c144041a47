#pragma once
/// @file A run folder made from known motion, for the export tests: the synthetic
/// total-capture "gestures" scene (two people waving, pointing, counting; synthetic/
/// total_motion.h) written as a run writes it, RUN/smpl/ fits posed with the built-in
/// model and RUN/keypoints3d/ BODY_25 skeletons of those bodies, so every exported value
/// has a known answer.

#include <Eigen/Core>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "common/body_model/builtin_model.h"
#include "common/io/keypoints3d_io.h"
#include "fusion/output/smpl_writer.h"
#include "synthetic/total_motion.h"

namespace tcap::testing_export {

/// What the fixture writes.
struct SyntheticRunOptions {
  int frames = 24;
  double fps = 30.0;
  std::set<int> frames_without_fit = {};  ///< person 0 has a skeleton and no fit here (as a --no-fit run)
  std::set<int> frames_absent = {};     ///< person 0 is in neither folder here
  /// Amplitude of a slow change of person 0's fitted betas over the run (a fit's shape
  /// settling); the skeletons stay those of the true shape.
  double betas_drift = 0.0;
};

/// The written run: every person's parameters per frame as written to smpl/ ([person][frame]).
struct SyntheticRun {
  std::vector<std::vector<BodyModelParams>> params;
  double fps = 0.0;
};

/// Frame `frame`'s parameters of person `p`, with the betas drift applied to person 0.
inline BodyModelParams FittedParams(const TotalMotion& motion, int p, int frame, const SyntheticRunOptions& o) {
  BodyModelParams q = motion.Params(p, frame);
  if (p == 0) q.betas.head<5>().array() += o.betas_drift * std::sin(0.3 * frame);
  return q;
}

/// Writes RUN/keypoints3d/NNNNNN.json and RUN/smpl/NNNNNN.json for every frame.
inline SyntheticRun WriteSyntheticRun(const std::string& run_dir, const SyntheticRunOptions& o = {}) {
  const BodyModel& model = BuiltinBodyModel();
  const TotalMotion motion(model, MakeTotalScenario("gestures", 7), o.frames, o.fps);
  SyntheticRun run;
  run.fps = o.fps;
  run.params.resize(motion.person_count());
  for (int f = 0; f < o.frames; ++f) {
    std::vector<Skeleton3D> skeletons;
    std::vector<FittedPerson> fits;
    for (int p = 0; p < motion.person_count(); ++p) {
      const BodyModelParams q = FittedParams(motion, p, f, o);
      run.params[p].push_back(q);
      if (p == 0 && o.frames_absent.count(f)) continue;
      Skeleton3D s;
      s.id = p;
      s.joints = Eigen::Matrix4Xd::Ones(4, 25);
      s.joints.topRows<3>() = model.Points(motion.Params(p, f), model.keypoints().body25);
      skeletons.push_back(s);
      if (p == 0 && o.frames_without_fit.count(f)) continue;
      FittedPerson fit;
      fit.id = p;
      fit.params = q;
      fit.joints = model.Pose(q, false).joints;
      fits.push_back(fit);
    }
    WriteKeypoints3D(run_dir + "/keypoints3d/" + Keypoints3DFileName(f), skeletons);
    WriteSmplFrame(run_dir, f, fits);
  }
  return run;
}

/// Posed SMPL-X joint `joint` (world, m) of `params` with the built-in model.
inline Eigen::Vector3d PosedJoint(const BodyModelParams& params, int joint) {
  return BuiltinBodyModel().Pose(params, false).joints.col(joint);
}

}  // namespace tcap::testing_export
