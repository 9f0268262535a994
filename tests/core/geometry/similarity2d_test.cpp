#include "core/geometry/similarity2d.h"

#include "core/geometry/rotation.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace drillcal;

namespace {

// q = s R(angle) p + t of a known transform.
struct Known {
  double scale = 2.5, angle_deg = 30.0;
  Eigen::Vector2d t{3.0, -4.0};
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const {
    Eigen::Matrix2d r;
    const double a = DegToRad(angle_deg);
    r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return scale * (r * p) + t;
  }
};

std::vector<Eigen::Vector2d> Points() {
  return {{0, 0}, {40, 0}, {40, 30}, {0, 30}, {20, 15}, {-12.5, 7.25}};
}

// The general linear least-squares solution of q = [a -b; b a] p + t (four unknowns), solved
// independently of the closed form.
Eigen::Vector4d LinearSolve(const std::vector<Eigen::Vector2d>& p,
                            const std::vector<Eigen::Vector2d>& q) {
  Eigen::MatrixXd m(2 * p.size(), 4);
  Eigen::VectorXd y(2 * p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    m.row(2 * i) << p[i].x(), -p[i].y(), 1, 0;
    m.row(2 * i + 1) << p[i].y(), p[i].x(), 0, 1;
    y(2 * i) = q[i].x();
    y(2 * i + 1) = q[i].y();
  }
  return m.colPivHouseholderQr().solve(y);
}

}  // namespace

TEST_CASE("the 2D similarity fit recovers a known rotation, scale and translation") {
  const Known k;
  const auto p = Points();
  std::vector<Eigen::Vector2d> q;
  for (const auto& x : p) q.push_back(k(x));
  auto fit = FitSimilarity2d(p, q);
  REQUIRE(fit.ok());
  CHECK(RadToDeg(fit->angle_rad) == Approx(30.0).margin(1e-12));
  CHECK(fit->scale == Approx(2.5).epsilon(1e-13));
  CHECK((fit->translation - k.t).norm() < 1e-12);
  CHECK((fit->Rotation() * fit->scale - fit->ScaledRotation()).norm() < 1e-13);
  for (size_t i = 0; i < p.size(); ++i)
    CHECK((fit->ScaledRotation() * p[i] + fit->translation - q[i]).norm() < 1e-11);
  // The centres are the centroids.
  Eigen::Vector2d cp = Eigen::Vector2d::Zero();
  for (const auto& x : p) cp += x;
  CHECK((fit->centre_p - cp / static_cast<double>(p.size())).norm() < 1e-12);
}

TEST_CASE("the 2D similarity fit of noisy points is the least-squares solution") {
  const Known k{0.8, -135.0, {-250.0, 80.0}};
  const auto p = Points();
  std::mt19937_64 rng(12);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<Eigen::Vector2d> q;
  for (const auto& x : p) q.push_back(k(x) + Eigen::Vector2d(noise(rng), noise(rng)));
  auto fit = FitSimilarity2d(p, q);
  REQUIRE(fit.ok());
  // Near the truth ...
  CHECK(std::abs(RadToDeg(fit->angle_rad) - -135.0) < 0.5);
  CHECK(std::abs(fit->scale - 0.8) < 0.01);
  CHECK((fit->translation - k.t).norm() < 0.5);
  // ... and exactly the linear least-squares solution.
  const Eigen::Vector4d lin = LinearSolve(p, q);
  const Eigen::Matrix2d sr = fit->ScaledRotation();
  CHECK(sr(0, 0) == Approx(lin(0)).epsilon(1e-10));
  CHECK(sr(1, 0) == Approx(lin(1)).epsilon(1e-10));
  CHECK(fit->translation.x() == Approx(lin(2)).epsilon(1e-10));
  CHECK(fit->translation.y() == Approx(lin(3)).epsilon(1e-10));
  // Its angle is also the best rotation when the scale is held at 1 (the rigid fit).
  auto rss_rigid = [&](double angle) {
    Eigen::Matrix2d r;
    r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    double s = 0;
    for (size_t i = 0; i < p.size(); ++i)
      s += (q[i] - fit->centre_q - r * (p[i] - fit->centre_p)).squaredNorm();
    return s;
  };
  const double best = rss_rigid(fit->angle_rad);
  for (double d : {-1e-3, 1e-3}) CHECK(rss_rigid(fit->angle_rad + d) > best);
}

TEST_CASE("the 2D similarity fit about the origin fits displacements without a translation") {
  const Known k{1.0, 12.0, {0.0, 0.0}};
  const std::vector<Eigen::Vector2d> e = {{5.0, 0.0}};
  const std::vector<Eigen::Vector2d> dv = {k(e[0])};
  auto fit = FitSimilarity2d(e, dv, SimilarityCentre::kOrigin);
  REQUIRE(fit.ok());  // one displacement is enough
  CHECK(RadToDeg(fit->angle_rad) == Approx(12.0).margin(1e-12));
  CHECK(fit->scale == Approx(1.0).epsilon(1e-13));
  CHECK(fit->translation.norm() == 0.0);
  CHECK(fit->centre_p.norm() == 0.0);
  CHECK(fit->spread == Approx(25.0));
}

TEST_CASE("the 2D similarity fit refuses too few and coincident points without NaN") {
  const std::vector<Eigen::Vector2d> none, one = {{1, 2}}, two_same = {{1, 2}, {1, 2}};
  auto check_refused = [](const Result<Similarity2>& r) {
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kDegenerateGeometry);
    CHECK_FALSE(r.error().message.empty());
  };
  check_refused(FitSimilarity2d(none, none));
  check_refused(FitSimilarity2d(none, none, SimilarityCentre::kOrigin));
  check_refused(FitSimilarity2d(one, {{3, 4}}));
  check_refused(FitSimilarity2d(two_same, {{0, 0}, {5, 5}}));
  check_refused(FitSimilarity2d({{1, 2}, {1 + 1e-8, 2}}, {{0, 0}, {5, 5}}));
  check_refused(FitSimilarity2d({{0, 0}}, {{1, 1}}, SimilarityCentre::kOrigin));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  check_refused(FitSimilarity2d({{0, 0}, {nan, 1}}, {{0, 0}, {1, 1}}));
  check_refused(FitSimilarity2d({{0, 0}, {1, 1}}, {{0, 0}, {nan, 1}}));
  // Coincident images q are not degenerate for p: scale 0, a finite angle.
  auto flat = FitSimilarity2d({{0, 0}, {1, 0}}, {{7, 7}, {7, 7}});
  REQUIRE(flat.ok());
  CHECK(flat->scale == 0.0);
  CHECK(std::isfinite(flat->angle_rad));
  CHECK(flat->translation.allFinite());
}
