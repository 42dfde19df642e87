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
/// The error: per channel i (perceived p, q, r, then specific force x, y, z), the
/// difference of perceived cab and aircraft, less the channel's threshold (a difference
/// below it is not felt), in thresholds: ẽ_i = max(|ŷ_c − ŷ_A| − θ_i, 0)/θ_i.  Each
/// channel's RMS and peak over the run, and the total E = √(Σ_i RMS_i²), the RMS over
/// time of the vector of all six: dimensionless, 0 for a perfect cue.

#include <algorithm>
#include <array>
#include <cmath>

#include "washout/machine.hpp"
#include "washout/sample.hpp"
#include "washout/sensed.hpp"
#include "washout/vestibular.hpp"

namespace washout {

/// Per channel: RMS and peak of ẽ (thresholds), and the RMS of the raw perceived
/// difference (rad/s or ft/s²).
struct ChannelError {
  double rms = 0, peak = 0, rms_raw = 0;
};

/// The referee's verdict on one run.
struct PerceivedError {
  static constexpr std::array<const char*, 6> kChannels = {"p", "q", "r", "f_x", "f_y", "f_z"};
  std::array<ChannelError, 6> channels{};
  double total = 0;  ///< E = √(Σ RMS_i²), thresholds
  long rows = 0;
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

/// Accumulates the perceived error of a run, one step at a time.  Two vestibular
/// systems, the aircraft pilot's and the cab pilot's, start at rest in 1 g.
class Referee {
 public:
  Referee(const VestibularModel& model, double h, double g)
      : aircraft_(model, h, g), cab_(model, h, g) {}

  /// The aircraft's and the cab's α (sensed specific force) and ω at the head, at t_k.
  void add(const SensedMotion<double>& aircraft, const SensedMotion<double>& cab) {
    const Perceived a = last_aircraft_ = aircraft_.step(aircraft.omega, aircraft.alpha);
    const Perceived c = last_cab_ = cab_.step(cab.omega, cab.alpha);
    const VestibularModel& m = aircraft_.model();
    for (int i = 0; i < 6; ++i) {
      const double diff = i < 3 ? c.omega[i] - a.omega[i] : c.force[i - 3] - a.force[i - 3];
      const double threshold = i < 3 ? m.omega_threshold[i] : m.force_threshold[i - 3];
      const double e = std::max(std::abs(diff) - threshold, 0.0) / threshold;
      Sums& s = sums_[static_cast<std::size_t>(i)];
      s.e2 += e * e;
      s.raw2 += diff * diff;
      s.peak = std::max(s.peak, e);
    }
    ++rows_;
  }

  /// What the pilot perceives, at the last sample added: in the aircraft, in the cab.
  [[nodiscard]] const Perceived& last_aircraft() const { return last_aircraft_; }
  [[nodiscard]] const Perceived& last_cab() const { return last_cab_; }

  [[nodiscard]] PerceivedError result() const {
    PerceivedError r;
    r.rows = rows_;
    if (rows_ == 0) return r;
    const double n = static_cast<double>(rows_);
    double total2 = 0;
    for (std::size_t i = 0; i < 6; ++i) {
      r.channels[i] = {std::sqrt(sums_[i].e2 / n), sums_[i].peak, std::sqrt(sums_[i].raw2 / n)};
      total2 += sums_[i].e2 / n;
    }
    r.total = std::sqrt(total2);
    return r;
  }

 private:
  struct Sums {
    double e2 = 0, raw2 = 0, peak = 0;
  };
  Vestibular aircraft_, cab_;
  Perceived last_aircraft_{}, last_cab_{};
  std::array<Sums, 6> sums_{};
  long rows_ = 0;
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
