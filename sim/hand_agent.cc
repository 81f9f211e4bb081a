// The scripted hand: intended motion, impedance, imperfections.
#include "sim/hand_agent.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "controller/deviation_error.h"
#include "controller/parameter_check.h"

namespace vfsim {

namespace {

// The cosine profile's angular rate: peak rate = amplitude * w / 2.
double ProfileRate(double amplitude, double peak_rate) { return 2 * peak_rate / std::abs(amplitude); }

double SegmentDuration(const HandSegment& s) {
  switch (s.motion) {
    case HandMotion::kStroke: return s.count * 2 * kPi / ProfileRate(s.amplitude_m, s.speed_mps);
    case HandMotion::kRotate:
      return s.count * 2 * kPi / ProfileRate(s.angle_rad, s.angular_speed_radps);
    default: return s.duration_s;
  }
}

Vec3 Perpendicular(const Vec3& v, const Vec3& axis) {
  const Vec3 p = v - v.dot(axis) * axis;
  return p.norm() > 1e-9 ? Vec3(p.normalized()) : Vec3(axis.unitOrthogonal());
}

}  // namespace

double ScriptDuration(const std::vector<HandSegment>& script, double pace) {
  double total = 0;
  for (const HandSegment& s : script)
    total += s.motion == HandMotion::kStroke || s.motion == HandMotion::kRotate ? SegmentDuration(s) / pace
                                                                               : SegmentDuration(s);
  return total;
}

bool Usable(const HandSegment& s) {
  switch (s.motion) {
    case HandMotion::kHold:
    case HandMotion::kRelease:
    case HandMotion::kPush: return IsPositive(s.duration_s) && s.wrench_B.allFinite();
    case HandMotion::kStroke:
      return s.direction_B.allFinite() && s.direction_B.norm() > 1e-9 && std::isfinite(s.amplitude_m) &&
             s.amplitude_m != 0 && IsPositive(s.speed_mps) && s.count >= 1;
    case HandMotion::kRotate:
      return s.axis_B.allFinite() && s.axis_B.norm() > 1e-9 && s.pivot_B.allFinite() && std::isfinite(s.angle_rad) &&
             s.angle_rad != 0 && IsPositive(s.angular_speed_radps) && s.count >= 1;
  }
  return false;
}

bool Usable(const HandImpedance& h, const HandImperfections& p, const HandEffort& e, const HandPerception& q) {
  return IsPositive(h.stiffness_N_per_m) && IsNonNegative(h.damping_Ns_per_m) && IsPositive(h.rot_stiffness_Nm_per_rad) &&
         IsNonNegative(h.rot_damping_Nms_per_rad) && IsNonNegative(p.off_axis_force_N) &&
         IsNonNegative(p.off_axis_torque_Nm) && IsNonNegative(p.tremor_force_N) && IsNonNegative(p.tremor_torque_Nm) &&
         IsPositive(p.drift_hz_min) && p.drift_hz_max >= p.drift_hz_min && IsPositive(p.tremor_hz_min) &&
         p.tremor_hz_max >= p.tremor_hz_min && IsNonNegative(p.variation) && p.variation < 1 &&
         IsPositive(e.max_force_N) && IsPositive(e.max_torque_Nm) && IsPositive(e.max_lead_m) &&
         IsPositive(e.max_lead_rad) && e.wrist_share >= 0 && e.wrist_share <= 1 && IsNonNegative(e.bias_N) &&
         e.bias_direction_B.allFinite() && e.bias_direction_B.norm() > 1e-9 && IsNonNegative(q.threshold_m) &&
         IsNonNegative(q.threshold_rad);
}

Vec3 HandAgent::Wander::At(double t) const {
  return amplitude * std::sin(2 * kPi * hz * t + phase) * dir;
}

HandAgent::HandAgent(std::vector<HandSegment> script, const HandImpedance& impedance,
                     const HandImperfections& imp, std::uint64_t seed, const Transform& T_B_grip0,
                     const HandEffort& effort, const HandPerception& perception)
    : script_(std::move(script)), impedance_(impedance), effort_(effort), perception_(perception) {
  for (const HandSegment& segment : script_) VFSIM_DEMAND(Usable(segment), ToString(segment.motion));
  VFSIM_DEMAND(Usable(impedance, imp, effort, perception),
               "springs > 0, damping and imperfections >= 0, bands 0 < min <= max, variation < 1, a bias direction");
  effort_.bias_direction_B.normalize();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), zero_one(0.0, 1.0);
  const auto vary = [&](double v) { return v * (1 + imp.variation * unit(rng)); };
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * zero_one(rng); };
  const auto direction = [&] {
    return Vec3(unit(rng), unit(rng), unit(rng)).normalized();
  };
  impedance_.stiffness_N_per_m = vary(impedance_.stiffness_N_per_m);
  impedance_.damping_Ns_per_m = vary(impedance_.damping_Ns_per_m);
  impedance_.rot_stiffness_Nm_per_rad = vary(impedance_.rot_stiffness_Nm_per_rad);
  impedance_.rot_damping_Nms_per_rad = vary(impedance_.rot_damping_Nms_per_rad);

  Vec3 motion_dir = Vec3::Zero(), rotation_axis = Vec3::Zero();
  for (HandSegment& s : script_) {
    if (s.motion == HandMotion::kStroke) {
      s.direction_B.normalize();
      s.amplitude_m = vary(s.amplitude_m);
      s.speed_mps = vary(s.speed_mps);
      if (motion_dir.isZero()) motion_dir = s.direction_B;
    } else if (s.motion == HandMotion::kRotate) {
      s.axis_B.normalize();
      s.angular_speed_radps = vary(s.angular_speed_radps);
      if (rotation_axis.isZero()) rotation_axis = s.axis_B;
    }
    start_s_.push_back(duration_s_);
    duration_s_ += SegmentDuration(s);
  }
  // Off-axis parts are perpendicular to what the hand means to do.
  off_force_ = {Perpendicular(direction(), motion_dir.isZero() ? Vec3::UnitZ() : motion_dir),
                imp.off_axis_force_N * between(0.5, 1.0), between(imp.drift_hz_min, imp.drift_hz_max),
                between(0, 2 * kPi)};
  off_torque_ = {Perpendicular(direction(), rotation_axis.isZero() ? Vec3::UnitZ() : rotation_axis),
                 imp.off_axis_torque_Nm * between(0.5, 1.0), between(imp.drift_hz_min, imp.drift_hz_max),
                 between(0, 2 * kPi)};
  tremor_force_ = {direction(), imp.tremor_force_N * between(0.5, 1.0),
                   between(imp.tremor_hz_min, imp.tremor_hz_max), between(0, 2 * kPi)};
  tremor_torque_ = {direction(), imp.tremor_torque_Nm * between(0.5, 1.0),
                    between(imp.tremor_hz_min, imp.tremor_hz_max), between(0, 2 * kPi)};
  start_pose_ = T_B_grip0;
  intended_now_ = T_B_grip0;
}

int HandAgent::Locate(double t, double* local_t) const {
  for (int i = static_cast<int>(script_.size()) - 1; i >= 0; --i) {
    if (t >= start_s_[i]) {
      *local_t = t - start_s_[i];
      return t < start_s_[i] + SegmentDuration(script_[i]) ? i : -1;
    }
  }
  return -1;
}

Transform HandAgent::Intended(double t, Vec6* twist_B) const {
  // Every segment ends where it began, so each starts at the grip's first pose.
  Transform T = start_pose_;
  Vec6 twist = Vec6::Zero();
  double tau = 0;
  const int i = Locate(t, &tau);
  if (i >= 0) {
    const HandSegment& s = script_[i];
    if (s.motion == HandMotion::kStroke) {
      const double w = ProfileRate(s.amplitude_m, s.speed_mps);
      T.p += s.direction_B * (s.amplitude_m * (1 - std::cos(w * tau)) / 2);
      twist.head<3>() = s.direction_B * (s.amplitude_m * w / 2 * std::sin(w * tau));
    } else if (s.motion == HandMotion::kRotate) {
      const double w = ProfileRate(s.angle_rad, s.angular_speed_radps);
      const double theta = s.angle_rad * (1 - std::cos(w * tau)) / 2;
      const double theta_dot = s.angle_rad * w / 2 * std::sin(w * tau);
      const Mat3 R = Eigen::AngleAxisd(theta, s.axis_B).toRotationMatrix();
      T.p = s.pivot_B + R * (start_pose_.p - s.pivot_B);
      T.R = R * start_pose_.R;
      twist.tail<3>() = s.axis_B * theta_dot;
      twist.head<3>() = twist.tail<3>().cross(T.p - s.pivot_B);
    }
  }
  if (twist_B) *twist_B = twist;
  return T;
}

namespace {

// The part of v across the unit vector u (all of v for u zero).
Vec3 Across(const Vec3& v, const Vec3& u) { return v - v.dot(u) * u; }

// v limited to the ball of radius r; *beyond: it was outside.
Vec3 Clip(const Vec3& v, double r, bool* beyond) {
  const double n = v.norm();
  *beyond = n > r;
  return *beyond ? Vec3(v * (r / n)) : v;
}

}  // namespace

HandAgent::Perception HandAgent::Perceive(int i, const Transform& N, const Transform& G) const {
  // What the script makes: a stroke's direction (position), a rotation's axis
  // (orientation) and its tangent at the grip (position); nothing in a hold.
  Perception p;
  p.along_p = Vec3::Zero();
  p.along_r = Vec3::Zero();
  if (i >= 0 && script_[i].motion == HandMotion::kStroke) p.along_p = script_[i].direction_B;
  if (i >= 0 && script_[i].motion == HandMotion::kRotate) {
    const HandSegment& s = script_[i];
    p.along_r = s.axis_B;
    const Vec3 tangent = s.axis_B.cross(N.p - s.pivot_B);
    if (tangent.norm() > 1e-9) p.along_p = tangent.normalized();
  }
  // The grip's deviation from the scripted pose across the motion, and the
  // part of it the hand lets be (up to the threshold).
  p.dp = Across(G.p - N.p, p.along_p);
  p.dr = Across(RotationVector(Quat(G.R * N.R.transpose())), p.along_r);
  const Vec3 let_p = Clip(p.dp, perception_.threshold_m, &p.beyond_p);
  const Vec3 let_r = Clip(p.dr, perception_.threshold_rad, &p.beyond_r);
  p.T = N;
  p.T.p += let_p;
  p.T.R = Eigen::AngleAxisd(let_r.norm(), let_r.norm() > 0 ? Vec3(let_r.normalized()) : Vec3::UnitZ()).toRotationMatrix() * N.R;
  return p;
}

Vec6 HandAgent::PerceivedTwist(const Perception& p, const Vec6& twist_N, const Vec6& twist_G) const {
  // Across the motion the intention moves with the grip: inside the
  // threshold wholly; beyond it its point on the threshold's surface, r u
  // for the grip at n u, moves at (r / n) times the grip's velocity across u.
  Vec3 v = Across(twist_G.head<3>(), p.along_p), w = Across(twist_G.tail<3>(), p.along_r);
  if (p.beyond_p) v = perception_.threshold_m / p.dp.norm() * Across(v, p.dp.normalized());
  if (p.beyond_r) w = perception_.threshold_rad / p.dr.norm() * Across(w, p.dr.normalized());
  Vec6 twist_int = twist_N;
  twist_int.head<3>() += v;
  twist_int.tail<3>() += w;
  return twist_int;
}

Transform HandAgent::Perceived(int i, const Transform& N, const Vec6& twist_N, const Transform& G,
                               const Vec6& twist_G, Vec6* twist_int) const {
  const Perception p = Perceive(i, N, G);
  if (twist_int) *twist_int = PerceivedTwist(p, twist_N, twist_G);
  return p.T;
}

namespace {

// v scaled down to at most `cap` in norm.
Vec3 Capped(const Vec3& v, double cap) {
  const double n = v.norm();
  return n > cap ? Vec3(v * (cap / n)) : v;
}

}  // namespace

Vec3 HandAgent::TurnToIntention(const Transform& T_int, const Transform& T_B_grip) {
  return RotationVector(Quat(T_int.R * T_B_grip.R.transpose()));
}

double HandAgent::RateFor(int segment, const Transform& T_int, const Transform& T_B_grip, const Vec3& turn) const {
  if (segment < 0 || (script_[segment].motion != HandMotion::kStroke && script_[segment].motion != HandMotion::kRotate))
    return 1;
  const double lead = std::max((T_int.p - T_B_grip.p).norm() / effort_.max_lead_m,
                               turn.norm() / effort_.max_lead_rad);
  return std::clamp(2 * (1 - lead), 0.0, 1.0);  // 1 up to half the lead, 0 at the lead
}

double HandAgent::WaitRate(const Transform& T_B_grip) const {
  double local = 0;
  const int i = Locate(script_t_, &local);
  const Transform T_int = Perceive(i, Intended(script_t_), T_B_grip).T;
  return RateFor(i, T_int, T_B_grip, TurnToIntention(T_int, T_B_grip));
}

Vec6 HandAgent::WrenchAt(int i, const Transform& T_int, const Vec6& twist_int, double t_run,
                         const Transform& T_B_grip, const Vec6& twist_grip_B, const Vec3& turn) const {
  if (i >= 0 && script_[i].motion == HandMotion::kRelease) return Vec6::Zero();  // let go
  const HandImpedance& h = impedance_;
  Vec3 f = h.stiffness_N_per_m * (T_int.p - T_B_grip.p) +
           h.damping_Ns_per_m * (twist_int.head<3>() - twist_grip_B.head<3>());
  Vec3 tau = h.rot_stiffness_Nm_per_rad * turn +
             h.rot_damping_Nms_per_rad * (twist_int.tail<3>() - twist_grip_B.tail<3>());
  if (i >= 0 && script_[i].motion == HandMotion::kRotate && effort_.wrist_share > 0) {
    // The wrist makes its share of the turn as a couple about the turn's
    // axis: the part of the force that turns the grip about the axis is
    // replaced by the same moment about the axis, so the turn is unchanged
    // and the lever pull drops. The pull's moment across the axis (about the
    // pivot point, a tilted lever's pull also tips the tool) goes with it: a
    // wrist turning a tool makes the moment the turn needs, not the lever's.
    const HandSegment& s = script_[i];
    const Vec3 r = T_B_grip.p - s.pivot_B;
    const Vec3 tangent = s.axis_B.cross(r - r.dot(s.axis_B) * s.axis_B);
    if (tangent.norm() > 1e-9) {
      const Vec3 f_turn = f.dot(tangent.normalized()) * tangent.normalized() * effort_.wrist_share;
      f -= f_turn;
      tau += s.axis_B * s.axis_B.dot(r.cross(f_turn));
    }
  }
  f += effort_.bias_N * effort_.bias_direction_B;  // the forearm's weight on the handle
  f = Capped(f, effort_.max_force_N);
  tau = Capped(tau, effort_.max_torque_Nm);
  if (i >= 0 && script_[i].motion == HandMotion::kPush) {
    f += script_[i].wrench_B.head<3>();
    tau += script_[i].wrench_B.tail<3>();
  }
  f += off_force_.At(t_run) + tremor_force_.At(t_run);
  tau += off_torque_.At(t_run) + tremor_torque_.At(t_run);
  return Stack(f, tau);
}

Vec6 HandAgent::Wrench(double t, const Transform& T_B_grip, const Vec6& twist_grip_B) const {
  double local = 0;
  const int i = Locate(t, &local);
  Vec6 twist_scripted, twist_int;
  const Transform T_scripted = Intended(t, &twist_scripted);
  const Transform T_int = Perceived(i, T_scripted, twist_scripted, T_B_grip, twist_grip_B, &twist_int);
  return WrenchAt(i, T_int, twist_int, t, T_B_grip, twist_grip_B, TurnToIntention(T_int, T_B_grip));
}

Vec6 HandAgent::Step(double dt, double t, const Transform& T_B_grip, const Vec6& twist_grip_B) {
  // The intention at the script's clock, once per step, for both the rate at
  // which the clock waits and the wrench.
  double local = 0;
  const int i = Locate(script_t_, &local);
  Vec6 twist_scripted, twist_int;
  const Transform T_scripted = Intended(script_t_, &twist_scripted);
  const Perception seen = Perceive(i, T_scripted, T_B_grip);
  const Transform& T_int = seen.T;
  const Vec3 turn = TurnToIntention(T_int, T_B_grip);  // for both
  const double rate = RateFor(i, T_int, T_B_grip, turn);
  twist_int = PerceivedTwist(seen, twist_scripted * rate, twist_grip_B);
  const Vec6 w = WrenchAt(i, T_int, twist_int, t, T_B_grip, twist_grip_B, turn);
  script_t_ += rate * dt;
  intended_now_ = T_int;
  return w;
}

}  // namespace vfsim
