// Shared by the sim tests: the model paths and the PA10-6C's DH table written
// out independently of the MJCF, as the reference for forward kinematics.
#pragma once

#include <string>

#include <cstdlib>

#include "sim/kinematics.h"
#include "sim/robot_model.h"
#include "tests/source_tree.h"

namespace vfsim::testing {

inline std::string ModelPath() { return vfsim::testing::SourceTree() + "/models/pa10.xml"; }
inline std::string ToolPath(const std::string& name) {
  return vfsim::testing::SourceTree() + "/models/tools/" + name + ".xml";
}

inline double Deg(double deg) { return deg * kPi / 180.0; }

constexpr int kPa10Joints = 6;  // pa10.xml's arm

// Standard DH, T_{i-1,i} = Rz(theta) Tz(d) Tx(a) Rx(alpha); the table.
inline Transform DhFrame(const VecJ& q, int upto) {
  const double theta0[6] = {0, -kPi / 2, kPi / 2, 0, 0, 0};
  const double d[6] = {0.317, 0, 0, 0.480, 0, 0.070};
  const double a[6] = {0, 0.450, 0, 0, 0, 0};
  const double alpha[6] = {-kPi / 2, 0, kPi / 2, -kPi / 2, kPi / 2, 0};
  Transform T;
  for (int i = 0; i < upto; ++i) {
    const double th = q[i] + theta0[i];
    Transform step;
    step.R = (Eigen::AngleAxisd(th, Vec3::UnitZ()) * Eigen::AngleAxisd(alpha[i], Vec3::UnitX()))
                 .toRotationMatrix();
    step.p = Vec3(a[i] * std::cos(th), a[i] * std::sin(th), d[i]);
    T = T * step;
  }
  return T;
}

// Sec. 5.1's target: p = [621, 0, 548] mm, rpy = [-90, 0, -90] deg as Rz Ry Rx.
inline Transform PaperTarget() {
  Transform T;
  T.R = (Eigen::AngleAxisd(Deg(-90), Vec3::UnitZ()) * Eigen::AngleAxisd(0, Vec3::UnitY()) *
         Eigen::AngleAxisd(Deg(-90), Vec3::UnitX()))
            .toRotationMatrix();
  T.p = Vec3(0.621, 0, 0.548);
  return T;
}

// The stated solution for that target: S1..W2 = 0, 15.0, 100.1, 0, -25.1, -90 deg.
inline VecJ PaperJoints() {
  VecJ q(kPa10Joints);
  q << 0, Deg(15.0), Deg(100.1), 0, Deg(-25.1), Deg(-90);
  return q;
}

// The exact IK solution for PaperTarget() on `robot`, seeded with PaperJoints().
inline VecJ PaperJointsExact(const RobotModel& robot) {
  DataPtr d = robot.MakeData();
  const IkResult ik = SolveIk(robot, PaperTarget(), PaperJoints(), d.get());
  if (!ik.converged) std::abort();
  return ik.q;
}

}  // namespace vfsim::testing
