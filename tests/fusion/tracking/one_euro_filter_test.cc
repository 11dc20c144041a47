#include "fusion/tracking/one_euro_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.04;  // 25 Hz

/// The exponential low-pass factor of the 1-euro paper: alpha = 1 / (1 + tau / dt).
double ExpectedAlpha(double cutoff_hz, double dt) {
  const double tau = 1.0 / (2.0 * kPi * cutoff_hz);
  return 1.0 / (1.0 + tau / dt);
}

/// Steady-state lag (metres) of the filter following x = speed * t, after `steps` samples.
double RampLag(double beta, double speed, int steps) {
  OneEuroOptions o;
  o.beta = beta;
  OneEuroFilter f;
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int i = 0; i <= steps; ++i) {
    x = Eigen::Vector3d(speed * kDt * i, 0, 0);
    y = f.Filter(x, kDt, o);
  }
  return (x - y).norm();
}

TEST(UnitOneEuroFilter, FirstSamplePassesThroughUnchanged) {
  OneEuroFilter f;
  const Eigen::Vector3d x(1.25, -3.5, 0.75);
  EXPECT_EQ(f.Filter(x, kDt, OneEuroOptions{}), x);
}

TEST(UnitOneEuroFilter, ConstantInputStaysPutAndAStepConvergesToTheNewValue) {
  OneEuroFilter f;
  const OneEuroOptions o;
  const Eigen::Vector3d a(0.5, 0.5, 1.0), b(1.5, -0.5, 2.0);
  for (int i = 0; i < 10; ++i) EXPECT_LT((f.Filter(a, kDt, o) - a).norm(), 1e-12);
  Eigen::Vector3d y;
  for (int i = 0; i < 300; ++i) y = f.Filter(b, kDt, o);
  EXPECT_LT((y - b).norm(), 1e-6);
}

TEST(UnitOneEuroFilter, WithoutBetaAStepFollowsTheExponentialLowPass) {
  OneEuroOptions o;
  o.beta = 0.0;
  o.min_cutoff_hz = 1.5;
  const double alpha = ExpectedAlpha(1.5, kDt);
  ASSERT_NEAR(alpha, 0.2737, 1e-4);  // 1 / (1 + 1 / (2 pi 1.5 0.04))
  OneEuroFilter f;
  f.Filter(Eigen::Vector3d::Zero(), kDt, o);
  const Eigen::Vector3d x(1.0, -2.0, 4.0);
  // First step: y1 = alpha x; then y_n = x (1 - (1 - alpha)^n) for a constant cutoff.
  EXPECT_LT((f.Filter(x, kDt, o) - alpha * x).norm(), 1e-12);
  for (int n = 2; n <= 5; ++n) {
    const Eigen::Vector3d expected = x * (1.0 - std::pow(1.0 - alpha, n));
    EXPECT_LT((f.Filter(x, kDt, o) - expected).norm(), 1e-12) << "step " << n;
  }
}

TEST(UnitOneEuroFilter, TheCutoffDependsOnTheSamplePeriod) {
  OneEuroOptions o;
  o.beta = 0.0;
  OneEuroFilter f;
  f.Filter(Eigen::Vector3d::Zero(), 0.1, o);
  const Eigen::Vector3d x(1, 0, 0);
  EXPECT_NEAR(f.Filter(x, 0.1, o).x(), ExpectedAlpha(o.min_cutoff_hz, 0.1), 1e-12);
}

TEST(UnitOneEuroFilter, BetaRaisesTheCutoffWithTheFilteredSpeed) {
  OneEuroOptions o;
  o.beta = 2.0;
  o.min_cutoff_hz = 1.0;
  o.derivative_cutoff_hz = 1.0;
  OneEuroFilter f;
  f.Filter(Eigen::Vector3d::Zero(), kDt, o);
  const Eigen::Vector3d x(0.3, 0.4, 0.0);  // 0.5 m in one frame
  // dx = alpha_d * raw speed; cutoff = min_cutoff + beta |dx|; y = alpha(cutoff) x.
  const double speed = ExpectedAlpha(o.derivative_cutoff_hz, kDt) * x.norm() / kDt;
  const double cutoff = o.min_cutoff_hz + o.beta * speed;
  EXPECT_LT((f.Filter(x, kDt, o) - ExpectedAlpha(cutoff, kDt) * x).norm(), 1e-12);
}

TEST(UnitOneEuroFilter, ARampLagsLessWithALargerBeta) {
  const double speed = 1.0;  // m/s
  const double lag0 = RampLag(0.0, speed, 200);
  const double lag10 = RampLag(10.0, speed, 200);
  const double lag50 = RampLag(50.0, speed, 200);
  // With beta = 0 the steady lag of an exponential low-pass on a ramp is v dt (1 - a) / a.
  const double alpha = ExpectedAlpha(OneEuroOptions{}.min_cutoff_hz, kDt);
  EXPECT_NEAR(lag0, speed * kDt * (1 - alpha) / alpha, 1e-9);
  EXPECT_LT(lag10, 0.5 * lag0);
  EXPECT_LT(lag50, lag10);
  EXPECT_GT(lag50, 0.0);
}

TEST(UnitOneEuroFilter, ResetForgetsTheHistory) {
  OneEuroFilter f;
  const OneEuroOptions o;
  for (int i = 0; i < 20; ++i) f.Filter(Eigen::Vector3d(0.1 * i, 0, 0), kDt, o);
  f.Reset();
  const Eigen::Vector3d z(-7, 8, 9);
  EXPECT_EQ(f.Filter(z, kDt, o), z);
  // And the velocity went too: a constant input after the reset stays exactly constant.
  EXPECT_LT((f.Filter(z, kDt, o) - z).norm(), 1e-12);
}

TEST(UnitOneEuroFilter, AfterResetItBehavesLikeAFreshFilter) {
  const OneEuroOptions o;
  OneEuroFilter used, fresh;
  for (int i = 0; i < 20; ++i) used.Filter(Eigen::Vector3d(0.2 * i, 0, 0), kDt, o);  // 5 m/s: a large derivative
  used.Reset();
  const Eigen::Vector3d inputs[] = {{1, 1, 1}, {1.05, 1, 1}, {1.1, 1.02, 1}, {1.1, 1.02, 1}};
  for (const Eigen::Vector3d& x : inputs) EXPECT_LT((used.Filter(x, kDt, o) - fresh.Filter(x, kDt, o)).norm(), 1e-12);
}

TEST(UnitOneEuroFilter, ValidateAcceptsTheDefaultsAndNamesTheBadField) {
  EXPECT_NO_THROW(OneEuroOptions{}.Validate());
  OneEuroOptions zero_beta;
  zero_beta.beta = 0.0;
  EXPECT_NO_THROW(zero_beta.Validate());

  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    double min_cutoff, beta, derivative_cutoff;
    const char* field;
  };
  for (const Case& c : {Case{0.0, 1.0, 1.0, "min_cutoff_hz"}, Case{-1.0, 1.0, 1.0, "min_cutoff_hz"},
                        Case{nan, 1.0, 1.0, "min_cutoff_hz"}, Case{1.0, -0.1, 1.0, "beta"},
                        Case{1.0, nan, 1.0, "beta"}, Case{1.0, 1.0, 0.0, "derivative_cutoff_hz"},
                        Case{1.0, 1.0, nan, "derivative_cutoff_hz"}}) {
    OneEuroOptions o;
    o.min_cutoff_hz = c.min_cutoff;
    o.beta = c.beta;
    o.derivative_cutoff_hz = c.derivative_cutoff;
    const std::string message = unit::InvalidArgumentMessage([&] { o.Validate(); });
    EXPECT_NE(message.find(c.field), std::string::npos) << "'" << message << "' should name " << c.field;
  }
}

}  // namespace
}  // namespace tcap
