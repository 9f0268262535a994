#include "core/basedetect/base_detection.h"
#include "tests/core/basedetect/synthetic.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace drillcal;
using drillcal::testing::Measure;
using drillcal::testing::RandomPanel;

namespace {
Eigen::Matrix<double, 6, 1> Delta(const Rigid3& est, const Rigid3& truth) {
  const Rigid3 d = est * truth.inverse();
  Eigen::Matrix<double, 6, 1> v;
  v << d.translation(), RotationVectorFromRotation(d.linear()) * 180.0 / kPi;
  return v;
}

// Empirical covariance of [t (mm), r (deg)] over Monte Carlo trials and the predicted one.
void MonteCarlo(BaseMethod method, const HoleList& nominal, double sigma, double normal_sigma_deg,
                Eigen::Matrix<double, 6, 6>* empirical, Eigen::Matrix<double, 6, 6>* predicted,
                std::vector<double>* target_emp, std::vector<double>* target_pred) {
  std::mt19937_64 rng(99);
  const Rigid3 truth = RigidFromXyzAbc({12, -5, -12, -0.3, -0.05, -0.01});
  const std::vector<Eigen::Vector3d> targets = {nominal[0].p_mm + Eigen::Vector3d(300, 0, 0),
                                                nominal[0].p_mm + Eigen::Vector3d(-500, 0, 400)};
  BaseDetectionOptions o;
  o.method = method;
  o.hole_sigma_mm = sigma;
  o.normal_sigma_deg = normal_sigma_deg;
  o.targets_nominal = targets;
  const int trials = 3000;
  Eigen::Matrix<double, 6, 6> acc = Eigen::Matrix<double, 6, 6>::Zero();
  std::vector<double> tacc(targets.size(), 0.0);
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < trials; ++i) {
    HoleList m = Measure(nominal, truth, rng, sigma);
    if (normal_sigma_deg > 0) {
      const Eigen::Vector3d n = *m[0].normal;
      const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
      const double s = normal_sigma_deg * kPi / 180.0;
      m[0].normal = (n + s * g(rng) * u + s * g(rng) * v).normalized();
    }
    auto r = DetectBase(nominal, m, o);
    REQUIRE(r.ok());
    const auto d = Delta(r->actual_from_nominal, truth);
    acc += d * d.transpose();
    for (size_t k = 0; k < targets.size(); ++k) {
      tacc[k] += (r->actual_from_nominal * targets[k] - truth * targets[k]).squaredNorm();
    }
    if (i == 0) {
      *predicted = *r->covariance;
      target_pred->clear();
      for (const auto& te : r->target_errors) target_pred->push_back(te.sigma_norm_mm);
    }
  }
  *empirical = acc / trials;
  target_emp->clear();
  for (double t : tacc) target_emp->push_back(std::sqrt(t / trials));
}

void CheckAgreement(const Eigen::Matrix<double, 6, 6>& emp, const Eigen::Matrix<double, 6, 6>& pred,
                    const std::vector<double>& temp, const std::vector<double>& tpred) {
  for (int k = 0; k < 6; ++k) {
    INFO("component " << k << " empirical sigma " << std::sqrt(emp(k, k)) << " predicted "
                      << std::sqrt(pred(k, k)));
    CHECK(std::sqrt(emp(k, k)) == Approx(std::sqrt(pred(k, k))).epsilon(0.08));
  }
  for (size_t k = 0; k < temp.size(); ++k) {
    INFO("target " << k << " empirical " << temp[k] << " predicted " << tpred[k]);
    CHECK(temp[k] == Approx(tpred[k]).epsilon(0.08));
  }
}
}  // namespace

TEST_CASE("Predicted covariance and target errors match Monte Carlo: least squares") {
  std::mt19937_64 rng(10);
  const HoleList nominal = RandomPanel(rng, 6, Eigen::Vector3d(600, -2400, 1300), 700);
  Eigen::Matrix<double, 6, 6> emp, pred;
  std::vector<double> te, tp;
  MonteCarlo(BaseMethod::kLeastSquares, nominal, 0.03, 0, &emp, &pred, &te, &tp);
  CheckAgreement(emp, pred, te, tp);
}

TEST_CASE("Predicted covariance and target errors match Monte Carlo: direct") {
  std::mt19937_64 rng(11);
  const HoleList nominal = RandomPanel(rng, 3, Eigen::Vector3d(600, -2400, 1300), 700);
  Eigen::Matrix<double, 6, 6> emp, pred;
  std::vector<double> te, tp;
  MonteCarlo(BaseMethod::kDirect, nominal, 0.03, 0, &emp, &pred, &te, &tp);
  CheckAgreement(emp, pred, te, tp);
}

TEST_CASE("Predicted covariance and target errors match Monte Carlo: two-hole with normal noise") {
  std::mt19937_64 rng(12);
  const HoleList nominal = RandomPanel(rng, 2, Eigen::Vector3d(600, -2400, 1300), 700);
  Eigen::Matrix<double, 6, 6> emp, pred;
  std::vector<double> te, tp;
  MonteCarlo(BaseMethod::kTwoHole, nominal, 0.03, 0.05, &emp, &pred, &te, &tp);
  CheckAgreement(emp, pred, te, tp);
}

TEST_CASE("Numeric covariance of the weighted fit equals the analytic sandwich formula") {
  std::mt19937_64 rng(13);
  HoleList nominal = RandomPanel(rng, 7, Eigen::Vector3d(-300, 1800, 900), 500);
  for (size_t i = 0; i < nominal.size(); ++i)
    nominal[i].weight = 0.5 + 0.3 * static_cast<double>(i);
  const Rigid3 truth = RigidFromXyzAbc({3, 4, 5, 0.2, 0.1, -0.3});
  HoleList measured = Measure(nominal, truth, rng, 0.0);
  BaseDetectionOptions o;
  o.hole_sigma_mm = 0.02;
  auto s = DetectBase(nominal, measured, o);
  REQUIRE(s.ok());
  // J_i = [I, -[C p_i]x] (t in mm, r in rad); cov = s^2 (J^T W J)^-1 (J^T W^2 J) (J^T W J)^-1.
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero(), b = a;
  for (const auto& h : nominal) {
    Eigen::Matrix<double, 3, 6> j;
    j << Eigen::Matrix3d::Identity(), -Skew(truth * h.p_mm);
    a += h.weight * j.transpose() * j;
    b += h.weight * h.weight * j.transpose() * j;
  }
  Eigen::Matrix<double, 6, 6> analytic = 0.02 * 0.02 * a.inverse() * b * a.inverse();
  for (int k = 3; k < 6; ++k) {
    analytic.row(k) *= 180.0 / kPi;
    analytic.col(k) *= 180.0 / kPi;
  }
  const double rel = (analytic - *s->covariance).norm() / analytic.norm();
  INFO("relative difference " << rel);
  CHECK(rel < 1e-5);
}

TEST_CASE("A declared part form widens every program hole's error as Monte Carlo does") {
  // The truth: each program hole lies off the rigid part by its own form offset (sigma_f per axis,
  // independent of the datum holes); the drill lands at C * nominal.
  std::mt19937_64 rng(12);
  const HoleList nominal = RandomPanel(rng, 5, Eigen::Vector3d(600, -2400, 1300), 700);
  const Rigid3 truth = RigidFromXyzAbc({12, -5, -12, -0.3, -0.05, -0.01});
  const std::vector<Eigen::Vector3d> targets = {nominal[0].p_mm + Eigen::Vector3d(300, 0, 0),
                                                nominal[0].p_mm + Eigen::Vector3d(-500, 0, 400)};
  const double sigma = 0.02, sigma_f = 0.03;
  BaseDetectionOptions o;
  o.hole_sigma_mm = sigma;
  o.targets_nominal = targets;
  BaseDetectionOptions rigid = o;
  o.target_form_sigma_mm = sigma_f;
  std::normal_distribution<double> g(0, 1);
  std::vector<double> acc(targets.size(), 0.0);
  const int trials = 3000;
  std::vector<TargetError> pred, pred_rigid;
  for (int i = 0; i < trials; ++i) {
    auto r = DetectBase(nominal, Measure(nominal, truth, rng, sigma), o);
    REQUIRE(r.ok());
    for (size_t k = 0; k < targets.size(); ++k) {
      const Eigen::Vector3d form(sigma_f * g(rng), sigma_f * g(rng), sigma_f * g(rng));
      acc[k] += (r->actual_from_nominal * targets[k] - (truth * targets[k] + form)).squaredNorm();
    }
    if (i == 0) {
      pred = r->target_errors;
      auto rr = DetectBase(nominal, Measure(nominal, truth, rng, sigma), rigid);
      REQUIRE(rr.ok());
      pred_rigid = rr->target_errors;
      // The budget names the form as an input of its own.
      bool named = false;
      for (const auto& line : r->budget)
        named = named || line.input.find("part form") != std::string::npos;
      CHECK(named);
    }
  }
  REQUIRE(pred.size() == targets.size());
  for (size_t k = 0; k < targets.size(); ++k) {
    const double emp = std::sqrt(acc[k] / trials);
    INFO("target " << k << " empirical " << emp << " predicted " << pred[k].sigma_norm_mm
                   << " rigid " << pred_rigid[k].sigma_norm_mm);
    CHECK(emp == Approx(pred[k].sigma_norm_mm).epsilon(0.08));
    CHECK(pred[k].sigma_norm_mm * pred[k].sigma_norm_mm ==
          Approx(pred_rigid[k].sigma_norm_mm * pred_rigid[k].sigma_norm_mm + 3 * sigma_f * sigma_f)
              .epsilon(1e-3));  // (the rigid frame is of another draw: its Jacobian differs)
  }
  BaseDetectionOptions nan = o;
  nan.target_form_sigma_mm = std::numeric_limits<double>::quiet_NaN();
  CHECK(nan.Validate().error().message.find("target_form_sigma_mm") != std::string::npos);
}
