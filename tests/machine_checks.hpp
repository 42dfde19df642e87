#pragma once
// Checks of a command sequence against a machine's limits, from the poses alone: the
// actuators are recomputed from each reference-point pose (a hexapod's legs by its
// inverse kinematics; a rotary hexapod's cranks by the formula written out here; a seat
// mover's lengths by Eigen's rotations), not taken from the limit stage's own record.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "washout/machine.hpp"

namespace washout::test {

struct MachineLimits {
  Vector6d lo, hi, v_max, a_max;
};
inline MachineLimits limits_of(const Machine& m) {
  MachineLimits l;
  for (int i = 0; i < 6; ++i) {
    if (m.kind == MachineKind::kGantry) {
      const AxisLimits& a = m.gantry.axes[static_cast<std::size_t>(i)];
      l.lo[i] = -a.position;
      l.hi[i] = a.position;
      l.v_max[i] = a.velocity;
      l.a_max[i] = a.acceleration;
    } else if (m.kind == MachineKind::kSeatMover) {
      // Its actuators (slots 0 to count − 1), its yaw axis (slot 5), the rest held at 0.
      const SeatMover& s = m.seat;
      const bool yaw = i == 5 && s.yaw, actuator = i < s.count;
      const double yaw_max = s.yaw_continuous ? SeatMover::kContinuousYaw : s.yaw_max;
      l.lo[i] = actuator ? s.actuator_min : yaw ? -yaw_max : 0.0;
      l.hi[i] = actuator ? s.actuator_max : yaw ? yaw_max : 0.0;
      l.v_max[i] = actuator ? s.actuator_velocity : yaw ? s.yaw_velocity : 0.0;
      l.a_max[i] = actuator ? s.actuator_acceleration : yaw ? s.yaw_acceleration : 0.0;
    } else if (m.kind == MachineKind::kRotaryHexapod) {
      l.lo[i] = m.rotary.crank_min;
      l.hi[i] = m.rotary.crank_max;
      l.v_max[i] = m.rotary.crank_velocity;
      l.a_max[i] = m.rotary.crank_acceleration;
    } else {
      l.lo[i] = m.hexapod.leg_min;
      l.hi[i] = m.hexapod.leg_max;
      l.v_max[i] = m.hexapod.leg_velocity;
      l.a_max[i] = m.hexapod.leg_acceleration;
    }
  }
  return l;
}

// Platform joint i of a rotary hexapod at reference pose p, machine axes, from rotations
// of Eigen's own: Cᵀ(λ) = R_y(θ) R_z(ψ) R_x(φ), the pitch-yaw-roll gimbals (frames.hpp).
inline Vector3d rotary_joint(const RotaryHexapod& x, const Pose& p, std::size_t i) {
  const GimbalAngles<double>& a = p.attitude;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(a.theta, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(a.psi, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(a.phi, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return p.position + R * x.platform[i];
}

// Issue 40's crank formula, written out apart from the library's: l = P_i − B_i, with the
// height up (−l_z: the formula's sources have z up, docs/errata.md item 29),
// e = 2a h, f = 2a (l_x cos β + l_y sin β), g = |l|² − (s² − a²),
// α = asin(g/√(e² + f²)) − atan2(f, e).
inline double crank_formula(const RotaryHexapod& x, const Vector3d& P, std::size_t i) {
  const Vector3d l = P - x.base[i];
  const double a = x.crank_length, s = x.rod_length, beta = x.crank_plane[i];
  const double e = 2 * a * -l.z();
  const double f = 2 * a * (l.x() * std::cos(beta) + l.y() * std::sin(beta));
  const double g = l.dot(l) - (s * s - a * a);
  return std::asin(g / std::sqrt(e * e + f * f)) - std::atan2(f, e);
}

// A seat mover's actuators at reference pose p (slots 0 to count − 1: joint to joint,
// |r + R_y(θ) R_x(φ) p_i − b_i|, the seat tilting under its yaw axis; slot 5: ψ).
inline Vector6d seat_actuators(const SeatMover& s, const Pose& p) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(p.attitude.theta, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(p.attitude.phi, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  Vector6d A = Vector6d::Zero();
  for (int i = 0; i < s.count; ++i) {
    const auto n = static_cast<std::size_t>(i);
    A[i] = (p.position + R * s.platform[n] - s.base[n]).norm();
  }
  if (s.yaw) A[5] = p.attitude.psi;
  return A;
}

// The actuators of a reference-point pose, computed afresh (not the stage's own record).
inline Vector6d actuators_of(const Machine& m, const Pose& p) {
  if (m.kind == MachineKind::kSeatMover) return seat_actuators(m.seat, p);
  if (m.kind == MachineKind::kRotaryHexapod) {
    Vector6d alpha;
    for (std::size_t i = 0; i < 6; ++i)
      alpha[static_cast<Eigen::Index>(i)] =
          crank_formula(m.rotary, rotary_joint(m.rotary, p, i), i);
    return alpha;
  }
  return m.kind == MachineKind::kGantry ? p.vector() : m.hexapod.legs(p);
}

// τ_i of a rotary hexapod, from the crank's end: the rod's unit vector along the path of
// the crank's end (the sine of the transmission angle; NaN where the rod cannot reach).
inline Vector6d rotary_transmission(const RotaryHexapod& x, const Pose& p) {
  Vector6d tau;
  for (std::size_t i = 0; i < 6; ++i) {
    const Vector3d P = rotary_joint(x, p, i);
    const double alpha = crank_formula(x, P, i), beta = x.crank_plane[i];
    const Vector3d end =
        x.base[i] + x.crank_length * Vector3d(std::cos(alpha) * std::cos(beta),
                                              std::cos(alpha) * std::sin(beta), -std::sin(alpha));
    const Vector3d path(-std::sin(alpha) * std::cos(beta), -std::sin(alpha) * std::sin(beta),
                        -std::cos(alpha));
    tau[static_cast<Eigen::Index>(i)] = (P - end).normalized().dot(path);
  }
  return tau;
}

// Every actuator's position, first and second differences within its limits.
inline void expect_within(const std::vector<Vector6d>& q, const Vector6d& lo, const Vector6d& hi,
                          const Vector6d& v_max, const Vector6d& a_max, double h) {
  for (std::size_t k = 0; k < q.size(); ++k) {
    for (int i = 0; i < 6; ++i) {
      ASSERT_GE(q[k][i], lo[i] - 1e-9) << "step " << k << " actuator " << i;
      ASSERT_LE(q[k][i], hi[i] + 1e-9) << "step " << k << " actuator " << i;
      if (k >= 1) {
        ASSERT_LE(std::abs(q[k][i] - q[k - 1][i]) / h, v_max[i] * (1 + 1e-9) + 1e-9)
            << "step " << k << " actuator " << i;
      }
      if (k >= 2) {
        ASSERT_LE(std::abs(q[k][i] - 2 * q[k - 1][i] + q[k - 2][i]) / (h * h),
                  a_max[i] * (1 + 1e-9) + 1e-6)
            << "step " << k << " actuator " << i;
      }
    }
  }
}

// Continuity beyond the limits: the share of steps on which an actuator's acceleration
// (second difference) reverses the sign it had the step before, counting only steps whose
// acceleration is above 10⁻³ of the actuator's limit both times.  A command that follows a
// smooth flight reverses on a few per cent, a white-noise rate on two thirds, a limit cycle
// at the step frequency on all.
inline double acceleration_reversals(const std::vector<Vector6d>& q, int i, double a_max,
                                     double h) {
  const double floor = 1e-3 * a_max * h * h;
  std::size_t counted = 0, reversed = 0;
  for (std::size_t k = 3; k < q.size(); ++k) {
    const double a0 = q[k - 1][i] - 2 * q[k - 2][i] + q[k - 3][i];
    const double a1 = q[k][i] - 2 * q[k - 1][i] + q[k - 2][i];
    if (std::abs(a0) <= floor || std::abs(a1) <= floor) continue;
    ++counted;
    reversed += a0 * a1 < 0 ? 1 : 0;
  }
  return counted == 0 ? 0.0 : static_cast<double>(reversed) / static_cast<double>(counted);
}

// GoogleTest's name for a test on a machine: its name, '-' as '_'.
inline std::string machine_test_name(const ::testing::TestParamInfo<Machine>& p) {
  std::string n = p.param.name;
  for (char& c : n) c = c == '-' ? '_' : c;
  return n;
}

}  // namespace washout::test
