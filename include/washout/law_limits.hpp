#pragma once
/// @file law_limits.hpp
/// Limits a washout law keeps by itself (docs/errata.md item 26), so that what it asks
/// of the machine is what the machine can do and the limit stage (limiter.hpp) stays a
/// safety net: a soft limit on the gimbal angles, and bounds on the cab's translational
/// and angular acceleration.  Each is off at 0.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "washout/frames.hpp"

namespace washout {

/// The limits; every field 0 (off) by default.
struct LawLimits {
  /// Soft limit λ_lim on each gimbal angle: a gimbal rate away from neutral is scaled by
  /// 1 − (λ/λ_lim)⁴, so the cab slows to rest short of ±λ_lim.
  double attitude = 0.0;  ///< rad
  /// Bound on the cab's acceleration per inertial axis: the step's realised r̈_c is
  /// clipped to ±accel.
  double accel = 0.0;  ///< ft/s²
  /// Bound on the gimbal rates' change per step, ±h·attitude_accel.
  double attitude_accel = 0.0;  ///< rad/s²

  /// Throws std::invalid_argument naming the field (prefixed by `owner`) and its value.
  void validate(const char* owner) const {
    for (auto [name, v] : {std::pair{"limits.attitude", attitude},
                           {"limits.accel", accel},
                           {"limits.attitude_accel", attitude_accel}}) {
      if (!(std::isfinite(v) && v >= 0)) {
        std::ostringstream os;
        os.precision(17);
        os << owner << ": " << name << " = " << v << " is invalid (must be finite and >= 0)";
        throw std::invalid_argument(os.str());
      }
    }
  }
};

/// The limits of the stabilised presets and the classical washout's default: 25 °,
/// 15 ft/s² and 100 °/s², each inside report-gantry's 30 °, 16 ft/s² and 115 °/s²
/// (machine.hpp), so that the limit stage keeps its margin for braking.
inline constexpr LawLimits kGantryLawLimits{25.0 * M_PI / 180.0, 15.0, 100.0 * M_PI / 180.0};

/// The change to gimbal rates `rates` at gimbal angles `attitude` that the soft attitude
/// limit makes (zero where off or moving toward neutral).
template <class Scalar>
[[nodiscard]] Vector3<Scalar> soft_attitude_cut(const Vector3<Scalar>& attitude,
                                                const Vector3<Scalar>& rates, Scalar limit) {
  using std::min;
  Vector3<Scalar> cut = Vector3<Scalar>::Zero();
  if (all_lanes(limit <= Scalar(0))) return cut;
  for (int i = 0; i < 3; ++i) {
    const auto outward = attitude[i] * rates[i] > Scalar(0);
    if (any_lane(outward)) {
      const Scalar r2 = (attitude[i] / limit) * (attitude[i] / limit);
      cut[i] = where(outward, -rates[i] * min(Scalar(1), r2 * r2), Scalar(0));
    }
  }
  return cut;
}

/// The gimbal rates that bring angles `angles` back to neutral, −λ/τ clipped per
/// component to ±rate (docs/errata.md item 23); zero where τ is 0 (off).
template <class Scalar>
[[nodiscard]] Vector3<Scalar> return_to_neutral(const Vector3<Scalar>& angles, Scalar tau,
                                                Scalar rate) {
  if (all_lanes(tau <= Scalar(0))) return Vector3<Scalar>::Zero();
  return (-angles / tau).cwiseMax(-rate).cwiseMin(rate);
}

/// `next` moved into [before − step, before + step] per component (`step` > 0), or
/// unchanged where `step` is 0 (off).
template <class Scalar>
[[nodiscard]] Vector3<Scalar> clip_change(const Vector3<Scalar>& next,
                                          const Vector3<Scalar>& before, Scalar step) {
  if (all_lanes(step <= Scalar(0))) return next;
  const Vector3<Scalar> d = Vector3<Scalar>::Constant(step);
  return next.cwiseMax(before - d).cwiseMin(before + d);
}

}  // namespace washout
