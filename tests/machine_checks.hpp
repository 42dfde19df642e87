#pragma once
// Checks of a command sequence against a machine's limits, from the poses alone: the
// actuators are recomputed from each reference-point pose (a hexapod's legs by its
// inverse kinematics), not taken from the limit stage's own record.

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
    } else {
      l.lo[i] = m.hexapod.leg_min;
      l.hi[i] = m.hexapod.leg_max;
      l.v_max[i] = m.hexapod.leg_velocity;
      l.a_max[i] = m.hexapod.leg_acceleration;
    }
  }
  return l;
}

// The actuators of a reference-point pose, computed afresh (not the stage's own record).
inline Vector6d actuators_of(const Machine& m, const Pose& p) {
  return m.kind == MachineKind::kGantry ? p.vector() : m.hexapod.legs(p);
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
