#pragma once
/// @file referee.hpp
/// One referee for every washout: what the pilot perceives in the aircraft against what
/// the pilot perceives in the cab, through the vestibular model (vestibular.hpp).
///
/// The cab's motion is reconstructed from nothing but the head poses commanded, q_k at
/// t_k (q_0 neutral: every machine starts there), as the pipeline reports the motion it
/// sends (pipeline.hpp): at t_k the acceleration (q_{k+1} − 2q_k + q_{k−1})/h², the gimbal
/// rates (λ_{k+1} − λ_k)/h, ω = F(λ_k)·λ̇, α = C(λ_k)(r̈ − g⃗) (report eq. 2.100).  The
/// aircraft's α and ω are its own at the pilot's seat (body axes).
///
/// The error (docs/perception.md, "The error measure"): per channel i (perceived p, q, r,
/// then specific force x, y, z), with a = ŷ_A the aircraft's perceived cue, c = ŷ_c the
/// cab's and θ_i the channel's absolute threshold.  The difference threshold grows with the
/// stimulus (Weber): θ_d(x) = θ_i + W|x|.  Counting just-noticeable differences up from
/// rest (Fechner: dN = dx/θ_d(x)) gives the perceptual scale
///   N(x) = sign(x) ln(1 + W|x|/θ_i)/W          (x/θ_i as W → 0)
/// and the error is the number of JNDs between the two percepts beyond the first:
///   ẽ = max(|N(c) − N(a)| − 1, 0) + (w_f − 1) f,
///   f = max(|N(c)| − 1, 0) where the cab's cue is false, else 0,
/// a false cue being one the aircraft does not give: of the other sign (c·a < 0), or felt
/// where the aircraft's is not (|a| ≤ θ_i).  A missed cue and the same cue given where the
/// aircraft has none cost the same before w_f; neither saturates (both grow like ln|x|/W).
/// Each sample's ẽ is one of three kinds: false (f > 0), missing (|c| ≤ θ_i: the cab gives
/// nothing felt), scaled (the rest).  The earlier form (ErrorMeasure::Form::kThresholdUnits,
/// the excess over θ_d(a) in units of θ_d(a)) stays as a named variant.  Each channel's RMS
/// and peak of ẽ over the run and the RMS of each kind's ẽ; the total E = √(Σ_i RMS_i²), the
/// RMS over time of the vector of all six, dimensionless, 0 for a perfect cue; and E's parts,
/// false² + missing² + scaled² = E², exactly.

#include <algorithm>
#include <array>
#include <cmath>

#include "washout/machine.hpp"
#include "washout/sample.hpp"
#include "washout/sensed.hpp"
#include "washout/vestibular.hpp"

namespace washout {

/// The referee's choices beyond the vestibular model (docs/perception.md).
struct ErrorMeasure {
  /// How a difference is counted: in just-noticeable differences (Fechner), or, the
  /// earlier referee's, the excess over the difference threshold at the aircraft's cue in
  /// units of it (it saturates: a miss of any size costs at most (1 − W)/W).
  enum class Form { kJnd, kThresholdUnits };
  Form form = Form::kJnd;
  /// W, the growth of the difference threshold with the stimulus: θ_d = θ + W|x|.  0 is a
  /// constant threshold.
  double weber = 0.1;
  /// w_f, how much more a false cue's excess weighs than a missing or scaled cue's (≥ 1).
  double false_weight = 2.0;
};

/// What kind of error a sample's ẽ is (ErrorMeasure, above).
enum class CueKind { kNone, kFalse, kMissing, kScaled };

/// One sample of one channel: ẽ, its derivative in the cab's perceived cue c, its kind.
struct CueError {
  double e = 0, de_dc = 0;
  CueKind kind = CueKind::kNone;
};

/// The perceptual scale N(x) of a cue x in JNDs from rest and its derivative 1/θ_d(x)
/// (θ the absolute threshold, W the Weber growth: above).
struct JndScale {
  double n, dn_dx;
};
[[nodiscard]] inline JndScale jnd_scale(double x, double threshold, double weber) {
  const double sign = x < 0 ? -1.0 : 1.0, u = std::abs(x) / threshold;
  const double n = weber > 0 ? std::log1p(weber * u) / weber : u;
  return {sign * n, 1.0 / (threshold + weber * std::abs(x))};
}

/// ẽ of the cab's perceived cue c against the aircraft's a, absolute threshold θ (> 0),
/// given N(a) = jnd_scale(a, θ, W).n (a caller that scores many cabs against one aircraft
/// computes it once).
[[nodiscard]] inline CueError cue_error(double c, double a, double n_a, double threshold,
                                        const ErrorMeasure& m) {
  CueError r;
  if (m.form == ErrorMeasure::Form::kThresholdUnits) {
    const double theta_d = threshold + m.weber * std::abs(a);
    const double d = c - a;
    if (std::abs(d) > theta_d) {
      r.e = (std::abs(d) - theta_d) / theta_d;
      r.de_dc = (d < 0 ? -1.0 : 1.0) / theta_d;
    }
    if (c * a < 0 && std::abs(c) > threshold && std::abs(a) > threshold) {  // a false cue
      const double w = (m.false_weight - 1) / theta_d;
      r.e += w * (std::abs(c) - threshold);
      r.de_dc += w * (c < 0 ? -1.0 : 1.0);
      r.kind = CueKind::kFalse;
    } else if (r.e > 0) {
      r.kind = std::abs(c) <= threshold ? CueKind::kMissing : CueKind::kScaled;
    }
    return r;
  }
  const JndScale nc = jnd_scale(c, threshold, m.weber);
  const double d = nc.n - n_a;
  if (std::abs(d) > 1) {
    r.e = std::abs(d) - 1;
    r.de_dc = (d < 0 ? -1.0 : 1.0) * nc.dn_dx;
  }
  // The false part: |N(c)| − 1 is 0 at |c| ≤ θ (N(θ) = ln(1 + W)/W < 1), so ẽ is continuous
  // in c across the false region's edges (c = 0 against a felt a; |c| just above θ).
  const bool not_the_aircrafts = c * a < 0 || std::abs(a) <= threshold;
  if (not_the_aircrafts && std::abs(nc.n) > 1) {
    const double w = m.false_weight - 1;
    r.e += w * (std::abs(nc.n) - 1);
    r.de_dc += w * (c < 0 ? -1.0 : 1.0) * nc.dn_dx;
    r.kind = CueKind::kFalse;
  } else if (r.e > 0) {
    r.kind = std::abs(c) <= threshold ? CueKind::kMissing : CueKind::kScaled;
  }
  return r;
}

/// The cab cues c that cost nothing against the aircraft's a (cue_error's ẽ = 0, the JND
/// form), an interval [lo, hi] shrunk by a relative 1e-9 so that every c inside gives ẽ = 0
/// exactly in floating point as well (a caller skips cue_error there; the edges, where
/// rounding decides, it leaves to cue_error).  N is odd and increasing, N⁻¹(y) =
/// sign(y) θ (e^{W|y|} − 1)/W: within one JND of N(a), c ∈ [N⁻¹(N(a) − 1), N⁻¹(N(a) + 1)];
/// where a is not felt (|a| ≤ θ) a felt c is a false cue, so also |c| ≤ N⁻¹(1); where a is
/// felt the one-JND interval already excludes every c of the other sign past N⁻¹(1).
/// The earlier form: an empty interval (lo > hi; its cue_error is cheap).
struct DeadZone {
  double lo, hi;
};
[[nodiscard]] inline DeadZone jnd_dead_zone(double a, double n_a, double threshold,
                                            const ErrorMeasure& m) {
  if (m.form != ErrorMeasure::Form::kJnd) return {1.0, -1.0};
  const auto inverse = [&](double y) {
    const double u = m.weber > 0 ? std::expm1(m.weber * std::abs(y)) / m.weber : std::abs(y);
    return (y < 0 ? -1.0 : 1.0) * threshold * u;
  };
  double lo = inverse(n_a - 1), hi = inverse(n_a + 1);
  if (std::abs(a) <= threshold) {
    const double felt = inverse(1.0);
    lo = std::max(lo, -felt);
    hi = std::min(hi, felt);
  }
  const double shrink = 1e-9 * (std::abs(lo) + std::abs(hi)) + 1e-300;
  return {lo + shrink, hi - shrink};
}

/// ẽ of the cab's perceived cue c against the aircraft's a, absolute threshold θ (> 0).
[[nodiscard]] inline CueError cue_error(double c, double a, double threshold,
                                        const ErrorMeasure& m) {
  return cue_error(c, a, jnd_scale(a, threshold, m.weber).n, threshold, m);
}

/// Per channel: RMS and peak of ẽ (thresholds), the RMS of the raw perceived difference
/// (rad/s or ft/s²), the RMS of ẽ of each kind (their squares sum to rms²) and the
/// samples with a false cue.
struct ChannelError {
  double rms = 0, peak = 0, rms_raw = 0;
  double rms_false = 0, rms_missing = 0, rms_scaled = 0;
  long false_rows = 0;
};

/// The referee's verdict on one run.
struct PerceivedError {
  static constexpr std::array<const char*, 6> kChannels = {"p", "q", "r", "f_x", "f_y", "f_z"};
  std::array<ChannelError, 6> channels{};
  double total = 0;  ///< E = √(Σ RMS_i²), thresholds
  /// E's parts, √(Σ_i of each kind's RMS_i²): false² + missing² + scaled² = E².
  double false_cues = 0, missing_cues = 0, scaled_cues = 0;
  long rows = 0;      ///< the samples counted
  double window = 0;  ///< s from the first sample that no sum counts (engage_window)
};

/// The cab's sensed motion at the head, from the sequence of head poses alone.  Feed the
/// pose for t_{k+1}; the motion at t_k comes out (one step behind).
class CabMotion {
 public:
  CabMotion(double h, double g) : h_(h), g_(g) {}

  /// The pose commanded for t_{k+1}; returns the sensed motion at t_k.
  SensedMotion<double> next(const Pose& q_next) {
    const Vector3d v_next = (q_next.position - now_.position) / h_;
    const Vector3d v_prev = (now_.position - previous_.position) / h_;
    const Vector3d rates = (q_next.attitude.vector() - now_.attitude.vector()) / h_;
    const AngleTrig<double> trig(now_.attitude);
    const SensedMotion<double> s = sense(C_body_inertial(trig), Vector3d((v_next - v_prev) / h_),
                                         Vector3d(F_rates(trig) * rates), g_);
    previous_ = now_;
    now_ = q_next;
    return s;
  }

 private:
  double h_, g_;
  Pose previous_{}, now_{};  // q_{k−1}, q_k: neutral at the start
};

/// The engage window: the seconds from a run's first sample on a machine that no E counts,
/// the one definition every scorer uses (the session, `score`, the optimum): the machine's
/// engage fade (until it ends the cab is still fading in from its park pose, pipeline.hpp,
/// for every washout and for the optimum alike).  A host's start-up is not in it: it is not
/// flown at all (hosts::in_startup).  A run without a machine (the report's replays) has none.
[[nodiscard]] inline double engage_window(const Machine& machine) {
  return machine.engage_time;
}

/// The samples of step h that a window of `seconds` leaves out: those at t_k < seconds.
[[nodiscard]] inline long uncounted_rows(double seconds, double h) {
  return seconds > 0 ? static_cast<long>(std::ceil(seconds / h - 1e-9)) : 0;
}

/// Accumulates the perceived error of a run, one step at a time.  Two vestibular
/// systems, the aircraft pilot's and the cab pilot's, start at rest in 1 g.
class Referee {
 public:
  /// `window`: the seconds from the first sample that no sum counts (engage_window).
  Referee(const VestibularModel& model, double h, double g, const ErrorMeasure& measure = {},
          double window = 0)
      : aircraft_(model, h, g),
        cab_(model, h, g),
        measure_(measure),
        window_(window),
        uncounted_(uncounted_rows(window, h)) {}

  /// The aircraft's and the cab's α (sensed specific force) and ω at the head, at t_k.
  void add(const SensedMotion<double>& aircraft, const SensedMotion<double>& cab) {
    const Perceived a = last_aircraft_ = aircraft_.step(aircraft.omega, aircraft.alpha);
    const Perceived c = last_cab_ = cab_.step(cab.omega, cab.alpha);
    if (seen_++ < uncounted_) return;  // inside the engage window: the filters run, no sum
    const VestibularModel& m = aircraft_.model();
    for (int i = 0; i < 6; ++i) {
      const double yc = i < 3 ? c.omega[i] : c.force[i - 3];
      const double ya = i < 3 ? a.omega[i] : a.force[i - 3];
      const double threshold = i < 3 ? m.omega_threshold[i] : m.force_threshold[i - 3];
      const CueError e = cue_error(yc, ya, threshold, measure_);
      Sums& s = sums_[static_cast<std::size_t>(i)];
      const double e2 = e.e * e.e;
      s.e2 += e2;
      s.raw2 += (yc - ya) * (yc - ya);
      s.peak = std::max(s.peak, e.e);
      if (e.kind == CueKind::kFalse) s.false2 += e2, ++s.false_rows;
      if (e.kind == CueKind::kMissing) s.missing2 += e2;
    }
    ++rows_;
  }

  /// What the pilot perceives, at the last sample added: in the aircraft, in the cab.
  [[nodiscard]] const Perceived& last_aircraft() const { return last_aircraft_; }
  [[nodiscard]] const Perceived& last_cab() const { return last_cab_; }

  [[nodiscard]] PerceivedError result() const {
    PerceivedError r;
    r.rows = rows_;
    r.window = window_;
    if (rows_ == 0) return r;
    const double n = static_cast<double>(rows_);
    double total2 = 0, false2 = 0, missing2 = 0, scaled2 = 0;
    for (std::size_t i = 0; i < 6; ++i) {
      const Sums& s = sums_[i];
      // The scaled part is what the others leave: never below 0 by rounding.
      const double scaled = std::max(s.e2 - s.false2 - s.missing2, 0.0);
      r.channels[i] = {std::sqrt(s.e2 / n),
                       s.peak,
                       std::sqrt(s.raw2 / n),
                       std::sqrt(s.false2 / n),
                       std::sqrt(s.missing2 / n),
                       std::sqrt(scaled / n),
                       s.false_rows};
      total2 += s.e2 / n;
      false2 += s.false2 / n;
      missing2 += s.missing2 / n;
      scaled2 += scaled / n;
    }
    r.total = std::sqrt(total2);
    r.false_cues = std::sqrt(false2);
    r.missing_cues = std::sqrt(missing2);
    r.scaled_cues = std::sqrt(scaled2);
    return r;
  }

  [[nodiscard]] const ErrorMeasure& measure() const { return measure_; }

 private:
  struct Sums {
    double e2 = 0, raw2 = 0, peak = 0, false2 = 0, missing2 = 0;
    long false_rows = 0;
  };
  Vestibular aircraft_, cab_;
  ErrorMeasure measure_;
  Perceived last_aircraft_{}, last_cab_{};
  std::array<Sums, 6> sums_{};
  double window_;
  long uncounted_, seen_ = 0, rows_ = 0;
};

/// The aircraft's sensed motion at the pilot's seat, from a sample: α = C(λ*_A)(r̈_A − g⃗)
/// and its body rates (eq. 2.100).  What the referee compares the cab with.
[[nodiscard]] inline SensedMotion<double> aircraft_motion(const AircraftSample<double>& s,
                                                          double g) {
  return sense(C_body_inertial(s.attitude), s.accel, s.omega, g);
}

/// The cab held at neutral: at rest, upright, α = (0, 0, −g).  Scored against it, a
/// washout's E_fixed is what no motion at all gives.
[[nodiscard]] inline SensedMotion<double> neutral_cab(double g) {
  return sense(Matrix3d(Matrix3d::Identity()), Vector3d(Vector3d::Zero()),
               Vector3d(Vector3d::Zero()), g);
}

}  // namespace washout
