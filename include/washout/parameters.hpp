#pragma once
/// @file parameters.hpp
/// The washout's adjustable parameters (Report Section 3.2, Appendix IV) as one
/// validated aggregate.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "washout/gravity.hpp"
#include "washout/law_limits.hpp"

namespace washout {

/// Which arithmetic the stepper follows (see docs/errata.md for every difference).
enum class Mode {
  /// The report's equations with the listing's defects fixed (default).
  kCorrected,
  /// The FORTRAN listing of Appendix IV as printed, in the stepper's Scalar.
  kListing,
};

[[nodiscard]] inline std::string_view to_string(Mode m) {
  return m == Mode::kCorrected ? "corrected" : "listing";
}

/// Which inertial frame the aircraft's motion is taken in (docs/reliability.md).
enum class HeadingReference {
  /// As given: the report's axes, x along the tracks.  An aircraft heading ±90° from x
  /// puts the gimbal yaw at ±90° (eq. 2.4), the lock of the middle gimbal.
  kNone,
  /// Rotated about z so that the aircraft's heading at `initialize` is 0: any starting
  /// heading flies like heading north.  Angles and accelerations are rotated to match.
  kInitial,
  /// Rotated about z by a reference heading that follows the aircraft's through a
  /// second-order low-pass at `yaw_washout` rad/s (heading.hpp): the cab's yaw washes out,
  /// in a steady turn back to zero, on any heading history.
  kWashout,
};

[[nodiscard]] inline std::string_view to_string(HeadingReference h) {
  return h == HeadingReference::kNone      ? "none"
         : h == HeadingReference::kInitial ? "initial"
                                           : "washout";
}

/// The default yaw-washout break frequency, rad/s: a time constant of 5 s, so that a turn's
/// onset is felt and a standard-rate turn (3 °/s) peaks at 3/(0.2·e) = 5.5° of cab yaw.
inline constexpr double kDefaultYawWashout = 0.2;

/// Parameters of the quasi-optimum washout, in any consistent units (the report's
/// are ft, s, rad with g = 32.2 ft/s²).  Listing names in brackets.
struct Parameters {
  double T = 5.0;              ///< horizon of the performance index, s [TFIN]; eq. (2.14)
  double eps = 0.16;           ///< excursion weight ε [EPS]; eq. (2.14)
  double k = 1.0;              ///< angular-error weight k [WEIGT]; eq. (2.14)
  double K_beta = 0.0;         ///< translational phase weight K_β [CK]; eq. (2.20)
  double K_omega = 0.0;        ///< angular phase weight K_ω [FK]; eq. (2.32)
  double beta_max_sq = 350.0;  ///< β²_Amax of the extrapolation (2.91), (ft/s²)² [FNORM]
  double d_x = 10.0;           ///< excursion scale in x, ft [XMAX]; eq. (2.36)
  double d_y = 10.0;           ///< excursion scale in y, ft [YMAX]
  double d_z = 10.0;           ///< excursion scale in z, ft [ZMAX]
  double g = kReportGravity;   ///< gravitational acceleration, ft/s² (listing: 32.2)
  double h = 0.05;             ///< integration step, s [H]
  Mode mode = Mode::kCorrected;
  /// Damping δ of the cab's F⁻¹ near gimbal lock (corrected mode only; see
  /// `gimbal_rates`): bounds the cab gimbal rates by |ω_c|/(2δ) where cos ψ_c → 0.
  double gimbal_damping = 0.01;
  /// Floors on the normalisations of the laws (corrected mode only; 0, the default, is
  /// the report's law).  The laws scale the washout by |β_A|² and |ω_A|², so at exact
  /// trim (β_A = 0 in level 1-g flight) the translational washout stops and the cab keeps
  /// whatever velocity it had, and once the aircraft stops rotating (ω_A = 0) the cab
  /// keeps whatever tilt it had.  With a floor, max(|β_A|², floor) and
  /// max(|ω_A|², floor) stand in their place (docs/reliability.md).
  double beta_floor_sq = 0.0;   ///< (ft/s²)²
  double omega_floor_sq = 0.0;  ///< (rad/s)²
  /// The translational return at trim (corrected mode; docs/errata.md item 26): a floor
  /// on |β_A|² chosen so that at β_A = 0 the excursion feedback of eq. (2.102) has this
  /// natural frequency ω_n on the widest axis, A2 = ω_n², i.e. 2 d_max² ω_n²/(ε T²); its
  /// damping ratio is then T ω_n/3.  The larger of it and beta_floor_sq is used.  0, the
  /// default: no such floor.
  double trim_return_frequency = 0.0;  ///< ω_n, rad/s
  HeadingReference heading_reference = HeadingReference::kNone;
  double yaw_washout = kDefaultYawWashout;  ///< break frequency of kWashout, rad/s
  /// Return of the cab's attitude to neutral (corrected mode; docs/errata.md item 23):
  /// the gimbal rates gain −λ_c/τ, each clipped to ±attitude_return_rate, so that once the
  /// aircraft is steady the cab rotates home below the perception threshold.  τ = 0, the
  /// default, is the report's law.
  double attitude_return_time = 0.0;                 ///< τ, s
  double attitude_return_rate = 2.0 * M_PI / 180.0;  ///< rad/s
  /// A leak on the adjoint γ (corrected mode; docs/errata.md item 24): γ̇ − γ/τ_γ, so
  /// that γ forgets what is older than about a horizon; τ_γ = T is the horizon-consistent
  /// choice.  0, the default, is the report's law.
  double gamma_leak_time = 0.0;  ///< τ_γ, s
  /// A bound on the residual-tilt rate, the γ term (|ω_A|²/k)γ of eq. (2.98), per body
  /// axis (corrected mode); 0, the default, leaves it free.  The rest of ω_c − ω_A (the
  /// onset shaping of K_ω) is not bounded.
  double tilt_rate_max = 0.0;  ///< rad/s
  /// A bound on the γ loop's gain (corrected mode; docs/errata.md item 25): per
  /// horizontal axis, the gain on γ in ω_c is held to this fraction of the largest that
  /// keeps the linearised tilt loop asymptotically stable (`tilt_loop_gain_limit`), for
  /// the step's β_A, leak and attitude return.  0, the default, leaves it free; 0.5 gives
  /// a gain margin of 2.  Without a leak or a return the limit is 0: no residual tilt.
  double tilt_gain_fraction = 0.0;
  /// The attitude's excursion in the performance index (corrected mode; an extension of
  /// eq. (2.14), docs/errata.md item 28): S gains ε_λ |λ_c|²/2, whose adjoint over the
  /// horizon, p_λ = −ε_λ (T λ_c + (T²/2) λ̇_c), joins γ (eq. 2.64) in the rotational
  /// washout (2.98): the cab's rotation washes out within the report's own γ design, with
  /// the gain |ω_A|²/k (or its floor, omega_floor_sq).  0, the default, is the report's
  /// index.  Units: of S's integrand per rad².
  double attitude_weight = 0.0;  ///< ε_λ
  /// Where that excursion is measured from (item 28): λ_c − λ_tc, λ_tc the tilt at which
  /// gravity alone gives this fraction of the aircraft's horizontal specific force (the
  /// report's "residual tilt", Section 2.2, Fig. 2-8), so that the cab's attitude settles
  /// there: tilt coordination within the γ design.  0, the default: from neutral.
  double tilt_coordination = 0.0;
  /// The horizon over which that excursion is weighed, a fraction of T (item 28): T_λ =
  /// this·T in p_λ = −ε_λ (T_λ (λ_c − λ_tc) + (T_λ²/2) λ̇_c).  The attitude then settles with
  /// τ = (1 + aT_λ²/2)/(aT_λ), a = Gε_λ, at least T_λ/2: a tilt as quick as a short horizon
  /// allows without shortening the translation's T (the rate term implicit: stable for
  /// any aT_λ²/2).  1, the default: the index's T.
  double attitude_horizon = 1.0;
  /// A bound on the rate at which that excursion's term, (|ω_A|²/k)(F⁻¹)ᵀp_λ of ω_c, turns
  /// the cab, per body axis (item 28(e)): the tilt coordination kept below a rotation
  /// threshold, as the classical's tilt-rate limit keeps its tilt.  Apart from
  /// tilt_rate_max, which bounds γ's term.  0, the default, leaves it free.
  double attitude_rate_max = 0.0;  ///< rad/s
  /// The time constant of a low-pass on the aircraft's specific force that the tilt
  /// coordination aims for (item 28(f)): λ_tc from ᾱ_A, ᾱ̇_A = (α_A − ᾱ_A)/τ, instead of
  /// this sample's α_A, so that a passing force (turbulence) does not turn the cab.  T_λ/2
  /// has the delay of a moving mean over the horizon.  0, the default: no low-pass.
  double tilt_force_time = 0.0;  ///< s
  /// The scale s_ω of the angular velocity the rotational washout reproduces (corrected
  /// mode; an extension, docs/errata.md item 28): eq. (2.98) with s_ω ω_A for ω_A, the
  /// report's "scaling" (Section 1) in its own law.  1, the default, is the report's.
  double rotation_scale = 1.0;
  /// Limits the law keeps by itself (corrected mode; law_limits.hpp, errata item 26).
  LawLimits limits;

  /// The floor on |β_A|² the laws use: beta_floor_sq, or trim_return_frequency's if larger.
  [[nodiscard]] double effective_beta_floor_sq() const {
    const double d_max = std::max({d_x, d_y, d_z});
    const double w = trim_return_frequency;
    const double trim_floor = w > 0 && eps > 0 ? 2.0 * d_max * d_max * w * w / (eps * T * T) : 0.0;
    return std::max(beta_floor_sq, trim_floor);
  }

  /// Throws std::invalid_argument naming the first invalid field and its value.
  void validate() const {
    check_positive("T", T);
    check_non_negative("eps", eps);
    check_positive("k", k);
    check_non_negative("K_beta", K_beta);
    check_non_negative("K_omega", K_omega);
    check_positive("beta_max_sq", beta_max_sq);
    check_positive("d_x", d_x);
    check_positive("d_y", d_y);
    check_positive("d_z", d_z);
    check_positive("g", g);
    check_positive("h", h);
    check_non_negative("gimbal_damping", gimbal_damping);
    check_non_negative("beta_floor_sq", beta_floor_sq);
    check_non_negative("omega_floor_sq", omega_floor_sq);
    check_non_negative("trim_return_frequency", trim_return_frequency);
    check_positive("yaw_washout", yaw_washout);
    check_non_negative("attitude_return_time", attitude_return_time);
    check_positive("attitude_return_rate", attitude_return_rate);
    check_non_negative("gamma_leak_time", gamma_leak_time);
    check_non_negative("tilt_rate_max", tilt_rate_max);
    limits.validate("washout::Parameters");
    check_non_negative("attitude_weight", attitude_weight);
    if (!(tilt_coordination >= 0.0 && tilt_coordination <= 1.0))
      fail("tilt_coordination", tilt_coordination, ">= 0 and <= 1");
    check_positive("rotation_scale", rotation_scale);
    check_non_negative("attitude_rate_max", attitude_rate_max);
    check_non_negative("tilt_force_time", tilt_force_time);
    if (!(attitude_horizon > 0.0 && attitude_horizon <= 1.0))
      fail("attitude_horizon", attitude_horizon, "> 0 and <= 1");
    if (!(tilt_gain_fraction >= 0.0 && tilt_gain_fraction < 1.0)) {
      fail("tilt_gain_fraction", tilt_gain_fraction, ">= 0 and < 1, the stability limit");
    }
    if (mode != Mode::kCorrected && mode != Mode::kListing) {
      throw std::invalid_argument("washout::Parameters: mode is not a known Mode");
    }
    if (heading_reference != HeadingReference::kNone &&
        heading_reference != HeadingReference::kInitial &&
        heading_reference != HeadingReference::kWashout) {
      throw std::invalid_argument("washout::Parameters: heading_reference is not known");
    }
  }

 private:
  [[noreturn]] static void fail(std::string_view field, double value, std::string_view need) {
    std::ostringstream os;
    os.precision(17);
    os << "washout::Parameters: " << field << " = " << value << " is invalid (must be " << need
       << ")";
    throw std::invalid_argument(os.str());
  }
  static void check_positive(std::string_view field, double value) {
    if (!(std::isfinite(value) && value > 0.0)) fail(field, value, "finite and > 0");
  }
  static void check_non_negative(std::string_view field, double value) {
    if (!(std::isfinite(value) && value >= 0.0)) fail(field, value, "finite and >= 0");
  }
};

}  // namespace washout
