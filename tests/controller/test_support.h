// Shared pieces for the controller tests: seeded random rotations and
// directions, fixtures of every shape, and the paper's D (D^T D)^-1 D^T
// computed the textbook way as an independent reference.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "controller/spatial.h"
#include "controller/virtual_fixture.h"

namespace vfsim::testing {

inline double Deg(double deg) { return deg * kPi / 180.0; }

inline Quat AxisAngle(const Vec3& axis, double angle_rad) {
  return Quat(Eigen::AngleAxisd(angle_rad, axis.normalized()));
}

class Random {
 public:
  explicit Random(unsigned seed) : gen_(seed) {}
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  Vec3 Direction() {
    std::normal_distribution<double> n(0.0, 1.0);
    Vec3 v(n(gen_), n(gen_), n(gen_));
    return v.normalized();
  }
  Vec3 Vector(double scale) { return scale * Vec3(Uniform(-1, 1), Uniform(-1, 1), Uniform(-1, 1)); }
  Vec6 Vector6(double scale) {
    Vec6 v;
    for (int i = 0; i < 6; ++i) v[i] = scale * Uniform(-1, 1);
    return v;
  }
  Quat Rotation() {
    std::normal_distribution<double> n(0.0, 1.0);
    Quat q(n(gen_), n(gen_), n(gen_), n(gen_));
    return q.normalized();
  }
  UnitFrame Frame() { return static_cast<UnitFrame>(std::uniform_int_distribution<int>(0, 2)(gen_)); }
  // p linear and k angular random units with random lengths; all units of a
  // kind share one frame (random if asked, else the base), since units of
  // different frames can turn dependent. Redrawn until well conditioned.
  std::vector<VirtualUnit> Units(int p, int k, bool random_frames) {
    for (;;) {
      const UnitFrame frame[2] = {random_frames ? Frame() : UnitFrame::kBase,
                                  random_frames ? Frame() : UnitFrame::kBase};
      std::vector<VirtualUnit> units;
      for (int i = 0; i < p + k; ++i) {
        VirtualUnit u;
        u.kind = i < p ? UnitKind::kLinear : UnitKind::kAngular;
        u.frame = frame[i < p ? 0 : 1];
        u.direction = Uniform(0.2, 3.0) * Direction();
        units.push_back(u);
      }
      if (WellConditioned(units, p, k)) return units;
    }
  }

 private:
  static bool WellConditioned(const std::vector<VirtualUnit>& units, int p, int k) {
    for (int kind = 0; kind < 2; ++kind) {
      const int first = kind == 0 ? 0 : p, n = kind == 0 ? p : k;
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          const Vec3 a = units[first + i].direction.normalized();
          const Vec3 b = units[first + j].direction.normalized();
          if (a.cross(b).norm() < 0.3) return false;
        }
      if (n == 3) {
        const Vec3 a = units[first].direction.normalized(), b = units[first + 1].direction.normalized(),
                   c = units[first + 2].direction.normalized();
        if (std::abs(a.dot(b.cross(c))) < 0.2) return false;
      }
    }
    return true;
  }
  std::mt19937 gen_;
};

// Eq. (3) exactly as the paper writes it, with a general matrix inverse.
inline Mat6 TextbookProjection(const VirtualFixture::DMatrix& D) {
  if (D.cols() == 0) return Mat6::Zero();
  const Eigen::MatrixXd DtD = D.transpose() * D;
  return D * DtD.inverse() * D.transpose();
}

// The attitude distance between two rotations (rad), from rotation matrices.
inline double AngleBetween(const Quat& a, const Quat& b) {
  const Mat3 R = a.toRotationMatrix().transpose() * b.toRotationMatrix();
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

}  // namespace vfsim::testing
