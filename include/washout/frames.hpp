#pragma once
/// @file frames.hpp
/// Frames, Euler angles and the transforms C(λ) and F(λ) of Report Section 2.2.
///
/// Conventions (Report Section 2.2, Figs. 2-5 and 2-6), stated once and pinned by
/// tests/frames_test.cpp against products of Eigen::AngleAxis rotations:
/// - Axes: inertial x forward, y right, z down, origin at the centre of the track
///   assembly; body axes at the pilot's seat, x forward, y right, z down.
/// - Angles in radians, rates in rad/s; right-hand rotations.
/// - Gimbal angles λ = (φ, θ, ψ) of the report use the *pitch-yaw-roll* sequence of
///   the Ames gimbals: outer gimbal pitch θ about inertial y, middle gimbal yaw ψ about
///   the once-rotated z, inner gimbal roll φ about the body x.  `GimbalAngles`.
/// - Conventional aircraft Euler angles λ* = (φ*, θ*, ψ*) use the *yaw-pitch-roll*
///   sequence (ψ* about z, θ* about y, φ* about x).  `ConventionalAngles`.
///   The two are distinct types so that one can never be passed for the other.
/// - C(λ) is *passive*: it maps the components of a vector in inertial axes to its
///   components in body axes, v_body = C v_inertial (Report eq. 2.1), so
///   C(λ) = R_x(φ)ᵀ R_z(ψ)ᵀ R_y(θ)ᵀ with R_a(·) the active rotation about axis a.
/// - F(λ) maps gimbal-angle rates to body rates, ω = (p, q, r) = F(λ) λ̇ (eq. 2.7).
///   It is singular where cos ψ = 0 (gimbal lock of the middle gimbal).

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <utility>

#include "washout/lanes.hpp"
#include "washout/sincos.hpp"

namespace washout {

template <class Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

/// Report gimbal angles λ = (φ, θ, ψ), pitch-yaw-roll sequence, rad (eq. 2.1).
template <class Scalar>
struct GimbalAngles {
  Scalar phi{0};    ///< roll, inner gimbal
  Scalar theta{0};  ///< pitch, outer gimbal
  Scalar psi{0};    ///< yaw, middle gimbal

  /// As the report's column vector λ = (φ, θ, ψ)ᵀ.
  [[nodiscard]] Vector3<Scalar> vector() const { return {phi, theta, psi}; }
  [[nodiscard]] static GimbalAngles from_vector(const Vector3<Scalar>& v) {
    return {v.x(), v.y(), v.z()};
  }
};

/// Conventional aircraft Euler angles λ* = (φ*, θ*, ψ*), yaw-pitch-roll sequence, rad.
template <class Scalar>
struct ConventionalAngles {
  Scalar phi{0};    ///< bank
  Scalar theta{0};  ///< elevation
  Scalar psi{0};    ///< heading
};

/// Sines and cosines of one set of angles, evaluated once and shared by C and F.
/// For double, the three in one vector evaluation (sincos.hpp: within 2 ulp of libm);
/// `libm` gives glibc's, as the FORTRAN listing's mode uses.
template <class Scalar>
struct AngleTrig {
  Scalar s_phi{0}, c_phi{1}, s_theta{0}, c_theta{1}, s_psi{0}, c_psi{1};

  AngleTrig() = default;  ///< all angles zero
  /// sin and cos found by argument-dependent lookup as well, so that a Scalar with its
  /// own (an automatic-differentiation type: src/judges/optimum) evaluates C and F too.
  template <class Angles>
  explicit AngleTrig(const Angles& a) {
    if constexpr (std::is_same_v<Scalar, double>) {
      std::array<double, 3> s{}, c{};
      sincos(std::array<double, 3>{a.phi, a.theta, a.psi}, s, c);
      *this = from(s, c);
    } else if constexpr (is_lanes_v<Scalar>) {
      sincos(a.phi, s_phi, c_phi);
      sincos(a.theta, s_theta, c_theta);
      sincos(a.psi, s_psi, c_psi);
    } else {
      *this = libm(a);
    }
  }

  /// Through the sin and cos of the C++ library (for a Scalar with its own, those).
  template <class Angles>
  [[nodiscard]] static AngleTrig libm(const Angles& a) {
    using std::cos;
    using std::sin;
    AngleTrig t;
    t.s_phi = sin(a.phi), t.c_phi = cos(a.phi), t.s_theta = sin(a.theta);
    t.c_theta = cos(a.theta), t.s_psi = sin(a.psi), t.c_psi = cos(a.psi);
    return t;
  }

  /// From sines s and cosines c of (φ, θ, ψ) starting at index i.
  template <std::size_t N>
  [[nodiscard]] static AngleTrig from(const std::array<Scalar, N>& s,
                                      const std::array<Scalar, N>& c, std::size_t i = 0) {
    AngleTrig t;
    t.s_phi = s[i], t.c_phi = c[i], t.s_theta = s[i + 1];
    t.c_theta = c[i + 1], t.s_psi = s[i + 2], t.c_psi = c[i + 2];
    return t;
  }
};

/// The sines and cosines of two sets of angles (any of GimbalAngles, ConventionalAngles).
/// For double, all six in one vector evaluation (three packets, not four).
template <class Scalar, class A, class B>
[[nodiscard]] std::pair<AngleTrig<Scalar>, AngleTrig<Scalar>> angle_trig(const A& a, const B& b) {
  if constexpr (std::is_same_v<Scalar, double>) {
    std::array<double, 6> s{}, c{};
    sincos(std::array<double, 6>{a.phi, a.theta, a.psi, b.phi, b.theta, b.psi}, s, c);
    return {AngleTrig<double>::from(s, c, 0), AngleTrig<double>::from(s, c, 3)};
  } else {
    return {AngleTrig<Scalar>(a), AngleTrig<Scalar>(b)};
  }
}

/// Direction-cosine matrix C(λ), inertial to body, pitch-yaw-roll.  Report eq. (2.2).
template <class Scalar>
[[nodiscard]] Matrix3<Scalar> C_body_inertial(const AngleTrig<Scalar>& t) {
  Matrix3<Scalar> c;
  c << t.c_psi * t.c_theta, t.s_psi, -t.c_psi * t.s_theta,
      t.s_phi * t.s_theta - t.s_psi * t.c_phi * t.c_theta, t.c_phi * t.c_psi,
      t.s_phi * t.c_theta + t.c_phi * t.s_psi * t.s_theta,
      t.c_phi * t.s_theta + t.s_phi * t.s_psi * t.c_theta, -t.s_phi * t.c_psi,
      t.c_phi * t.c_theta - t.s_phi * t.s_psi * t.s_theta;
  return c;
}

template <class Scalar>
[[nodiscard]] Matrix3<Scalar> C_body_inertial(const GimbalAngles<Scalar>& a) {
  return C_body_inertial(AngleTrig<Scalar>(a));
}

/// Direction-cosine matrix C*(λ*), inertial to body, conventional yaw-pitch-roll.
/// The same physical matrix as C(λ) when λ and λ* describe one attitude (eq. 2.4).
template <class Scalar>
[[nodiscard]] Matrix3<Scalar> C_body_inertial_conventional(const AngleTrig<Scalar>& t) {
  Matrix3<Scalar> c;
  c << t.c_theta * t.c_psi, t.c_theta * t.s_psi, -t.s_theta,
      t.s_phi * t.s_theta * t.c_psi - t.c_phi * t.s_psi,
      t.s_phi * t.s_theta * t.s_psi + t.c_phi * t.c_psi, t.s_phi * t.c_theta,
      t.c_phi * t.s_theta * t.c_psi + t.s_phi * t.s_psi,
      t.c_phi * t.s_theta * t.s_psi - t.s_phi * t.c_psi, t.c_phi * t.c_theta;
  return c;
}

template <class Scalar>
[[nodiscard]] Matrix3<Scalar> C_body_inertial(const ConventionalAngles<Scalar>& a) {
  return C_body_inertial_conventional(AngleTrig<Scalar>(a));
}

/// Rate matrix F(λ): body rates from gimbal-angle rates, ω = F λ̇.  Report eq. (2.6).
template <class Scalar>
[[nodiscard]] Matrix3<Scalar> F_rates(const AngleTrig<Scalar>& t) {
  Matrix3<Scalar> f;
  f << Scalar(1), t.s_psi, Scalar(0),         //
      Scalar(0), t.c_phi * t.c_psi, t.s_phi,  //
      Scalar(0), -t.s_phi * t.c_psi, t.c_phi;
  return f;
}

template <class Scalar>
[[nodiscard]] Matrix3<Scalar> F_rates(const GimbalAngles<Scalar>& a) {
  return F_rates(AngleTrig<Scalar>(a));
}

/// Gimbal-angle rates from body rates, λ̇ = F⁻¹(λ) ω.  Report eq. (2.101).
///
/// `damping` δ ≥ 0 regularises the middle-gimbal singularity: 1/cos ψ is replaced
/// by cos ψ / (cos² ψ + δ²) (damped least squares), which is exact for δ = 0, stays
/// bounded by 1/(2δ) for δ > 0 and changes the result by a relative δ²/cos² ψ away
/// from the singularity.  With δ = 0 and cos ψ = 0 the result is not finite; callers
/// that take δ = 0 check `gimbal_is_singular` first.
template <class Scalar>
[[nodiscard]] Vector3<Scalar> gimbal_rates(const AngleTrig<Scalar>& t, const Vector3<Scalar>& omega,
                                           Scalar damping = Scalar(0)) {
  const Scalar sec_psi = t.c_psi / (t.c_psi * t.c_psi + damping * damping);
  const Scalar pitch_part = omega.y() * t.c_phi - omega.z() * t.s_phi;  // q cos φ − r sin φ
  return {omega.x() - t.s_psi * sec_psi * pitch_part, sec_psi * pitch_part,
          omega.y() * t.s_phi + omega.z() * t.c_phi};
}

/// F⁻¹(λ) as a matrix, exact (no damping).  Report eq. (2.101).
template <class Scalar>
[[nodiscard]] Matrix3<Scalar> F_rates_inverse(const AngleTrig<Scalar>& t) {
  const Scalar tan_psi = t.s_psi / t.c_psi;
  Matrix3<Scalar> f;
  f << Scalar(1), -tan_psi * t.c_phi, tan_psi * t.s_phi,  //
      Scalar(0), t.c_phi / t.c_psi, -t.s_phi / t.c_psi,   //
      Scalar(0), t.s_phi, t.c_phi;
  return f;
}

/// True where F(λ) is singular (cos ψ = 0 to the last bit).
template <class Scalar>
[[nodiscard]] bool gimbal_is_singular(const AngleTrig<Scalar>& t) {
  return t.c_psi == Scalar(0);
}

/// Gimbal angles read off a direction-cosine matrix, inertial to body: with C(λ) of eq.
/// (2.2), C₁₂ = sin ψ, C₃₂/C₂₂ = −tan φ, C₁₃/C₁₁ = −tan θ.  Applied to C*(λ*) these are
/// exactly the three formulas of eq. (2.4) (RNUM = −C*₃₂, RDEN = C*₂₂, PNUM = −C*₁₃,
/// PDEN = C*₁₁, YARG = C*₁₂).  At ψ = ±90° the pitch and roll gimbals align and only a
/// combination of φ and θ is defined; atan2 then returns a valid pair.
template <class Scalar>
[[nodiscard]] GimbalAngles<Scalar> gimbal_from_dcm(const Matrix3<Scalar>& c) {
  using std::asin;
  using std::atan2;
  const Scalar psi = asin(detail::clamp_unit(c(0, 1)));
  const auto lock = c(1, 1) == Scalar(0) && c(2, 1) == Scalar(0);
  if (all_lanes(lock)) return {Scalar(0), atan2(c(2, 0), c(2, 2)), psi};  // exact lock: all in θ
  const GimbalAngles<Scalar> free{atan2(-c(2, 1), c(1, 1)), atan2(-c(0, 2), c(0, 0)), psi};
  if (!any_lane(lock)) return free;
  return {where(lock, Scalar(0), free.phi), where(lock, atan2(c(2, 0), c(2, 2)), free.theta), psi};
}

/// Sines and cosines of the gimbal angles of a DCM, without evaluating a trigonometric
/// function: sin ψ = C₁₂, cos ψ = |(C₂₂, C₃₂)| ≥ 0 (ψ from asin), and φ from C₂₂, C₃₂;
/// θ from C₁₁, C₁₃.  At cos ψ = 0 the roll and pitch pair is taken as (0, θ + φ).
template <class Scalar>
[[nodiscard]] AngleTrig<Scalar> gimbal_trig_from_dcm(const Matrix3<Scalar>& c) {
  using std::sqrt;
  AngleTrig<Scalar> t;
  t.s_psi = detail::clamp_unit(c(0, 1));
  t.c_psi = sqrt(c(1, 1) * c(1, 1) + c(2, 1) * c(2, 1));
  // At gimbal lock (cos ψ = 0) all of the rotation is put in θ (column 3 of C holds
  // −sin θ, cos θ); a batch's lanes select, the scalar branches.
  const auto free = t.c_psi > Scalar(0);
  if (any_lane(free)) {
    const Scalar sec_psi = Scalar(1) / t.c_psi;
    t.c_phi = where(free, c(1, 1) * sec_psi, Scalar(1));
    t.s_phi = where(free, -c(2, 1) * sec_psi, Scalar(0));
    t.c_theta = where(free, c(0, 0) * sec_psi, c(2, 2));
    t.s_theta = where(free, -c(0, 2) * sec_psi, c(2, 0));
  } else {
    t.c_phi = Scalar(1);
    t.s_phi = Scalar(0);
    t.c_theta = c(2, 2);
    t.s_theta = c(2, 0);
  }
  return t;
}

/// Conventional yaw-pitch-roll angles to the report's pitch-yaw-roll gimbal angles.
/// Report eq. (2.4), with atan2 for the quadrant (see `gimbal_from_dcm`), e.g.
/// φ = θ = 0 for λ* = (0, 0, 90°).
template <class Scalar>
[[nodiscard]] GimbalAngles<Scalar> gimbal_from_conventional(const AngleTrig<Scalar>& t) {
  return gimbal_from_dcm(C_body_inertial_conventional(t));
}

template <class Scalar>
[[nodiscard]] GimbalAngles<Scalar> gimbal_from_conventional(const ConventionalAngles<Scalar>& a) {
  return gimbal_from_conventional(AngleTrig<Scalar>(a));
}

/// Inverse of eq. (2.4): pitch-yaw-roll gimbal angles to conventional yaw-pitch-roll
/// angles, read off the common DCM: C₁₃ = −sin θ*, C₁₂/C₁₁ = tan ψ*, C₂₃/C₃₃ = tan φ*.
/// At θ* = ±90° the conventional set is itself singular; atan2 returns a valid pair.
template <class Scalar>
[[nodiscard]] ConventionalAngles<Scalar> conventional_from_gimbal(const GimbalAngles<Scalar>& a) {
  using std::asin;
  using std::atan2;
  using std::clamp;
  const Matrix3<Scalar> c = C_body_inertial(a);
  return {atan2(c(1, 2), c(2, 2)), asin(clamp(-c(0, 2), Scalar(-1), Scalar(1))),
          atan2(c(0, 1), c(0, 0))};
}

/// Below this magnitude a decaying state (the laws' leaks and returns, the heading
/// reference's rate) is set to exactly zero: it would otherwise pass through the subnormal
/// numbers (below 2.2·10⁻³⁰⁸), which cost some processors a hundred cycles an operation.
/// Far above them, so that squares and products of such states stay normal too, and far
/// below anything a machine can show (ft, ft/s, rad).
inline constexpr double kFlushBelow = 1e-100;

namespace detail {
template <class Scalar>
void flush_tiny(Vector3<Scalar>& v) {
  if constexpr (is_lanes_v<Scalar>) {
    for (int i = 0; i < 3; ++i) v[i] = where(abs(v[i]) < Scalar(kFlushBelow), Scalar(0), v[i]);
  } else {
    v = (v.array().abs() < Scalar(kFlushBelow)).select(Scalar(0), v);
  }
}
}  // namespace detail

using GimbalAnglesd = GimbalAngles<double>;
using ConventionalAnglesd = ConventionalAngles<double>;
using Vector3d = Vector3<double>;
using Matrix3d = Matrix3<double>;

}  // namespace washout
