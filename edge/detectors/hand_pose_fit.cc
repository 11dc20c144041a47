#include "edge/detectors/hand_pose_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/body_model/model_point_evaluator.h"
#include "common/geometry/rotation.h"

namespace tcap {
namespace {

constexpr int kPoints = 21;
constexpr int kUnknowns = 3 + 45;  // orientation, hand pose
// The parent of each hand keypoint (OpenPose hand order): bone lengths do not depend on pose.
constexpr std::array<int, kPoints> kParent = {-1, 0, 1, 2, 3, 0, 5, 6, 7, 0, 9, 10, 11, 0, 13, 14, 15, 0, 17, 18, 19};
constexpr std::array<int, 5> kPalm = {0, 5, 9, 13, 17};

double BoneLengthSum(const Eigen::Matrix3Xd& p) {
  double sum = 0;
  for (int k = 1; k < kPoints; ++k) sum += (p.col(k) - p.col(kParent[k])).norm();
  return sum;
}

// The rotation R minimising sum |R a_i - b_i|^2 (Kabsch), both centred on their first point.
Eigen::Matrix3d Kabsch(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  const Eigen::Matrix3d cov = b * a.transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

using Params = Eigen::Matrix<double, smplx::kParamCount, 1>;

/// The target: wrist-relative landmarks at the model's hand size (`model_points`' bone lengths).
Eigen::Matrix3Xd HandTarget(const Eigen::Matrix3Xd& landmarks, const Eigen::Matrix3Xd& model_points) {
  const double observed = BoneLengthSum(landmarks);
  const double scale = observed > 1e-9 ? BoneLengthSum(model_points) / observed : 1.0;
  return scale * (landmarks.colwise() - landmarks.col(0));
}

/// The start orientation: the palm's rotation (axis-angle) from the model's keypoints (mean
/// pose, no orientation) to the target.
Eigen::Vector3d PalmRotation(const Eigen::Matrix3Xd& model_points, const Eigen::Matrix3Xd& target) {
  Eigen::Matrix3Xd model_palm(3, kPalm.size()), target_palm(3, kPalm.size());
  for (size_t i = 0; i < kPalm.size(); ++i) {
    model_palm.col(i) = model_points.col(kPalm[i]) - model_points.col(0);
    target_palm.col(i) = target.col(kPalm[i]);
  }
  return MatrixToAxisAngle(Kabsch(model_palm, target_palm));
}

/// The fit's residuals: the model's wrist-relative keypoints minus the target's, then the
/// prior pulling the hand pose to the mean; their Jacobian in the unknowns (orientation, pose).
class HandResiduals {
 public:
  HandResiduals(ModelPointEvaluator& evaluator, const Eigen::Matrix3Xd& target,
                const Eigen::Matrix<double, 45, 1>& mean, int first, double prior_weight)
      : orient(smplx::kPoseOffset),
        hand(smplx::kPoseOffset + 3 * first),
        evaluator_(evaluator),
        target_(target),
        mean_(mean),
        prior_weight_(prior_weight) {}

  /// The residuals at `v` in `*r`, and their Jacobian in `*J` unless it is null.
  void operator()(const Params& v, Eigen::VectorXd* r, Eigen::MatrixXd* J) {
    evaluator_.Evaluate(v.data(), &p_, J ? &jacobian_ : nullptr);
    r->resize(3 * (kPoints - 1) + 45);
    if (J) J->setZero(r->size(), kUnknowns);
    for (int k = 1; k < kPoints; ++k) {
      r->segment<3>(3 * (k - 1)) = p_.col(k) - p_.col(0) - target_.col(k);
      if (!J) continue;
      for (int a = 0; a < 3; ++a) {
        const int row = 3 * (k - 1) + a;
        for (int c = 0; c < 3; ++c) (*J)(row, c) = jacobian_(3 * k + a, orient + c) - jacobian_(a, orient + c);
        for (int c = 0; c < 45; ++c) (*J)(row, 3 + c) = jacobian_(3 * k + a, hand + c) - jacobian_(a, hand + c);
      }
    }
    r->tail<45>() = prior_weight_ * (v.segment<45>(hand) - mean_);
    if (J) J->bottomRightCorner(45, 45).diagonal().setConstant(prior_weight_);
  }

  const int orient, hand;  // the unknowns' offsets in the parameter vector

 private:
  ModelPointEvaluator& evaluator_;
  const Eigen::Matrix3Xd& target_;
  const Eigen::Matrix<double, 45, 1>& mean_;
  const double prior_weight_;
  Eigen::Matrix3Xd p_;
  ModelPointEvaluator::Jacobian jacobian_;
};

/// Levenberg-Marquardt on the orientation and hand pose of `*x`, from `*x`; leaves in `*r` the
/// residuals at the result.
void Minimise(HandResiduals& residuals, const HandPoseFitOptions& options, Params* x, Eigen::VectorXd* r) {
  Eigen::VectorXd r_try;
  Eigen::MatrixXd J;
  residuals(*x, r, &J);
  double cost = r->squaredNorm();
  double lambda = -1;
  for (int it = 0; it < options.iterations; ++it) {
    const Eigen::MatrixXd H = J.transpose() * J;
    if (lambda < 0) lambda = options.initial_damping * H.diagonal().mean();
    const Eigen::VectorXd g = J.transpose() * *r;
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Eigen::MatrixXd A = H;
      A.diagonal().array() += lambda;
      const Eigen::VectorXd step = A.ldlt().solve(-g);
      Params x_try = *x;
      x_try.segment<3>(residuals.orient) += step.head<3>();
      x_try.segment<45>(residuals.hand) += step.tail<45>();
      residuals(x_try, &r_try, nullptr);
      if (r_try.squaredNorm() < cost) {
        *x = x_try;
        improved = true;
        lambda *= 0.3;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
    residuals(*x, r, &J);
    const double previous = cost;
    cost = r->squaredNorm();
    if (previous - cost < 1e-10 * previous) break;
  }
}

}  // namespace

void HandPoseFitOptions::Validate() const {
  const auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("HandPoseFitOptions.") + field + " is out of range");
  };
  require(iterations >= 1, "iterations (>= 1)");
  require(prior_weight >= 0, "prior_weight (>= 0)");
  require(initial_damping > 0, "initial_damping (> 0)");
}

HandPoseFit FitHandPose(const BodyModel& model, bool left, const Eigen::Matrix3Xd& landmarks,
                        const HandPoseFitOptions& options) {
  options.Validate();
  if (landmarks.rows() != 3 || landmarks.cols() != kPoints) {
    throw std::invalid_argument("FitHandPose: landmarks must be 3 x 21, got " + std::to_string(landmarks.rows()) +
                                " x " + std::to_string(landmarks.cols()));
  }
  const std::vector<ModelPoint>& points = left ? model.keypoints().left_hand : model.keypoints().right_hand;
  if (points.size() != kPoints)
    throw std::invalid_argument("FitHandPose: model '" + model.name() + "' has no hand keypoints");
  const int first = left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint;
  const Eigen::Matrix<double, 45, 1>& mean = left ? model.data().left_hand_mean : model.data().right_hand_mean;
  ModelPointEvaluator evaluator(model, points);

  BodyModelParams params;
  params.SetJoints(first, mean);
  Params x = params.ToVector();
  Eigen::Matrix3Xd p;
  evaluator.Evaluate(x.data(), &p, nullptr);
  const Eigen::Matrix3Xd target = HandTarget(landmarks, p);
  x.segment<3>(smplx::kPoseOffset) = PalmRotation(p, target);

  HandResiduals residuals(evaluator, target, mean, first, options.prior_weight);
  Eigen::VectorXd r;
  Minimise(residuals, options, &x, &r);

  HandPoseFit fit;
  fit.regression.orientation = x.segment<3>(residuals.orient);
  fit.regression.pose = x.segment<45>(residuals.hand);
  fit.rms_error_m = std::sqrt(r.head(3 * (kPoints - 1)).squaredNorm() / (kPoints - 1));
  return fit;
}

}  // namespace tcap
