#include "core/geometry/rotation.h"

#include <catch2/catch.hpp>

#include <random>

using namespace drillcal;

namespace {
double MaxAbs(const Eigen::Matrix3d& m) { return m.cwiseAbs().maxCoeff(); }
}  // namespace

TEST_CASE("KUKA ABC check value from DEVICES.md") {
  const Eigen::Matrix3d r = RotationFromKukaAbc({30, 20, 10});
  Eigen::Matrix3d expected;
  expected << 0.813798, -0.44097, 0.378522, 0.469846, 0.882564, 0.018028, -0.34202, 0.163176,
      0.925417;
  CHECK(MaxAbs(r - expected) < 1e-5);
  const Abc back = KukaAbcFromRotation(r);
  CHECK(back.a_deg == Approx(30).margin(1e-12));
  CHECK(back.b_deg == Approx(20).margin(1e-12));
  CHECK(back.c_deg == Approx(10).margin(1e-12));
}

TEST_CASE("KUKA ABC is intrinsic Z, Y', X'' (R = Rz*Ry*Rx)") {
  // Rotating +90 about Z maps tool X onto base Y.
  const Eigen::Vector3d x_in_base = RotationFromKukaAbc({90, 0, 0}) * Eigen::Vector3d::UnitX();
  CHECK((x_in_base - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  // A then B about the new Y: A=90, B=90 maps tool X onto -base Z.
  const Eigen::Vector3d x2 = RotationFromKukaAbc({90, 90, 0}) * Eigen::Vector3d::UnitX();
  CHECK((x2 + Eigen::Vector3d::UnitZ()).norm() < 1e-15);
}

TEST_CASE("ABB quaternion check value from DEVICES.md") {
  const QuatWxyz q = AbbQuaternionFromRotation(RotationFromKukaAbc({30, 20, 10}));
  CHECK(q.w == Approx(0.951549).margin(1e-6));
  CHECK(q.x == Approx(0.038135).margin(1e-6));
  CHECK(q.y == Approx(0.189308).margin(1e-6));
  CHECK(q.z == Approx(0.239298).margin(1e-6));
  CHECK(std::hypot(std::hypot(q.w, q.x), std::hypot(q.y, q.z)) == Approx(1.0).margin(1e-15));
  const QuatWxyz id = AbbQuaternionFromRotation(Eigen::Matrix3d::Identity());
  CHECK(id.w == 1.0);
  CHECK(id.x == 0.0);
}

TEST_CASE("ABB quaternion: w >= 0 and non-normalised input is normalised") {
  // 170 deg and -170 deg about Z give w of the same sign.
  const QuatWxyz q = AbbQuaternionFromRotation(RotationFromKukaAbc({-170, 0, 0}));
  CHECK(q.w >= 0.0);
  const Eigen::Matrix3d r =
      RotationFromAbbQuaternion({2 * 0.951549, 2 * 0.038135, 2 * 0.189308, 2 * 0.239298});
  CHECK(MaxAbs(r - RotationFromKukaAbc({30, 20, 10})) < 1e-5);
}

TEST_CASE("Fanuc WPR equals KUKA C, B, A") {
  const Wpr wpr = FanucWprFromRotation(RotationFromKukaAbc({30, 20, 10}));
  CHECK(wpr.w_deg == Approx(10));
  CHECK(wpr.p_deg == Approx(20));
  CHECK(wpr.r_deg == Approx(30));
  // Fixed axes X, Y, Z: first W about X, then P about fixed Y, then R about fixed Z.
  const Eigen::Matrix3d fixed =
      Eigen::AngleAxisd(DegToRad(30), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      Eigen::AngleAxisd(DegToRad(20), Eigen::Vector3d::UnitY()).toRotationMatrix() *
      Eigen::AngleAxisd(DegToRad(10), Eigen::Vector3d::UnitX()).toRotationMatrix();
  CHECK(MaxAbs(RotationFromFanucWpr({10, 20, 30}) - fixed) < 1e-15);
}

TEST_CASE("KUKA ABC at and near B = +/-90 round-trips the matrix exactly") {
  for (double b : {90.0, -90.0}) {
    for (double eps : {0.0, 1e-12, 1e-9, 1e-7, 1e-5, 1e-3}) {
      for (double a : {-170.0, -30.0, 0.0, 45.0, 179.0}) {
        for (double c : {-120.0, 0.0, 15.0, 180.0}) {
          const double bb = b > 0 ? b - eps : b + eps;
          const Eigen::Matrix3d r = RotationFromKukaAbc({a, bb, c});
          const Abc abc = KukaAbcFromRotation(r);
          INFO("a=" << a << " b=" << bb << " c=" << c << " -> " << abc.a_deg << " " << abc.b_deg
                    << " " << abc.c_deg);
          CHECK(MaxAbs(RotationFromKukaAbc(abc) - r) < 1e-13);
          CHECK(std::abs(abc.b_deg) <= 90.0);
        }
      }
    }
  }
  // Exactly singular: C = 0 by convention and A carries the free angle.
  const Abc s = KukaAbcFromRotation(RotationFromKukaAbc({40, 90, 0}));
  CHECK(s.b_deg == Approx(90).margin(1e-9));
  CHECK(s.c_deg == Approx(0).margin(1e-9));
  CHECK(s.a_deg == Approx(40).margin(1e-9));
  const Abc s2 = KukaAbcFromRotation(RotationFromKukaAbc({40, -90, 0}));
  CHECK(s2.b_deg == Approx(-90).margin(1e-9));
  CHECK(s2.a_deg == Approx(40).margin(1e-9));
}

TEST_CASE("KUKA ABC randomised round trips: angles and matrices") {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> ang(-180.0, 180.0), bang(-89.9, 89.9);
  for (int i = 0; i < 20000; ++i) {
    const Abc in{ang(rng), bang(rng), ang(rng)};
    const Abc out = KukaAbcFromRotation(RotationFromKukaAbc(in));
    CHECK(std::abs(WrapDeg180(out.a_deg - in.a_deg)) < 1e-9);
    CHECK(std::abs(out.b_deg - in.b_deg) < 1e-9);
    CHECK(std::abs(WrapDeg180(out.c_deg - in.c_deg)) < 1e-9);
  }
  // Random rotations (uniform quaternions), including B outside +/-90 inputs.
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 20000; ++i) {
    Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    q.normalize();
    const Eigen::Matrix3d r = q.toRotationMatrix();
    CHECK(MaxAbs(RotationFromKukaAbc(KukaAbcFromRotation(r)) - r) < 1e-13);
    const QuatWxyz abb = AbbQuaternionFromRotation(r);
    CHECK(MaxAbs(RotationFromAbbQuaternion(abb) - r) < 1e-14);
    CHECK(MaxAbs(RotationFromFanucWpr(FanucWprFromRotation(r)) - r) < 1e-13);
  }
}

TEST_CASE("Angle wrap") {
  CHECK(WrapDeg180(180.0) == 180.0);
  CHECK(WrapDeg180(-180.0) == 180.0);
  CHECK(WrapDeg180(190.0) == Approx(-170.0));
  CHECK(WrapDeg180(-190.0) == Approx(170.0));
  CHECK(WrapDeg180(720.5) == Approx(0.5));
  CHECK(WrapDeg180(-0.25) == -0.25);
}

TEST_CASE("Rotation vector round trip and skew") {
  const Eigen::Vector3d v(0.1, -0.2, 0.3);
  CHECK((RotationVectorFromRotation(RotationFromRotationVector(v)) - v).norm() < 1e-14);
  const Eigen::Vector3d w(1.5, 2.0, -0.5);
  CHECK((Skew(v) * w - v.cross(w)).norm() < 1e-15);
  CHECK(RotationAngleDeg(RotationFromKukaAbc({0, 0, 30})) == Approx(30));
}
