#pragma once
/// @file optimum_objective.hpp
/// The offline optimum's perceptual objective (optimum.hpp): the worst of a family of
/// referees' errors on the cab's sensed motion, with its gradient.  For cab motions ω_k,
/// α_k (k = 0 … n − 1, at t_k) and referees m = 1 … M, each with E_m (referee.hpp) and a
/// reference B_m to beat (its E_fixed on the same flight, or the best a washout does under
/// it: Options::references),
///   J = D_1 (Σ_m r_m^p)^{1/p},   r_m = E_m²/D_m,   D_m = max(B_m, ε)²,   p = 8,
/// ε = 0.01 (a hundredth of a just-noticeable difference, RMS: below it no referee feels a
/// difference, and a flight with nothing to cue does not divide by zero).  (Σ r^p)^{1/p} is
/// a smooth upper bound of the largest r_m: J < D_1 means the motion beats every
/// reference under every referee.  With one referee and B = E_fixed it is E² (docs/
/// perception.md, "The offline optimum").  Referees with the same vestibular dynamics share
/// one pass of its filters, forward and backward (Vestibular::adjoint).

#include <string>
#include <vector>
#include <washout/referee.hpp>
#include <washout/vestibular.hpp>

#include "referees.hpp"
#include "replay.hpp"

namespace washout::optimum {

/// One referee's E of a result and its E_fixed.
struct RefereeTotal {
  std::string name;
  double total = 0, fixed = 0;
};

class PerceptualObjective {
 public:
  static constexpr double kPower = 8;             ///< p
  static constexpr double kImperceptible = 0.01;  ///< ε

  /// The aircraft's perception of `frames` through each referee's model, once, and each
  /// one's E_fixed; `references` the B_m (empty: each E_fixed); `window` the seconds from
  /// the first frame that no E counts (referee.hpp's engage_window).  Throws
  /// std::invalid_argument without a referee or with a reference per referee missing.
  PerceptualObjective(const std::vector<replay::Frame>& frames, double h, double g,
                      const std::vector<app::RefereeChoice>& referees,
                      const std::vector<double>& references, double window);

  /// J of the cab's ω_k and α_k (n each); its gradient into `grad` if not null: n rows of
  /// (∂J/∂ω, ∂J/∂α).
  double evaluate(const std::vector<Vector3d>& omega, const std::vector<Vector3d>& alpha,
                  double* grad);

  /// The first referee's E_fixed, and of the last evaluation its E.
  [[nodiscard]] double fixed() const { return members_.front().e_fixed; }
  [[nodiscard]] double total() const { return members_.front().total; }
  /// Of the last evaluation, every referee's E and E_fixed.
  [[nodiscard]] std::vector<RefereeTotal> totals() const;

 private:
  // One vestibular dynamics: its filters' coefficients (for the backward pass), the
  // aircraft's perception through it, and work arrays.
  struct Dynamics {
    VestibularModel model;
    Vestibular adjoint;
    std::vector<double> perceived_aircraft, w, gs;
  };
  // One referee: its measure and thresholds, its dynamics, E_fixed; of the last evaluation
  // Σ ẽ², E, r and 2ẽ ∂ẽ/∂c per sample and channel.
  struct Member {
    std::string name;
    ErrorMeasure measure;
    Vector6d threshold;
    std::size_t dynamics;
    double e_fixed, scale;           ///< scale: D_m
    std::vector<double> n_aircraft;  ///< N(a) per sample and channel (referee.hpp)
    std::vector<DeadZone> dead;      ///< the cab cues of ẽ = 0 there (jnd_dead_zone)
    std::vector<double> de2;
    double e2 = 0, total = 0, ratio2 = 0;
  };
  double h_, g_;
  std::size_t n_, uncounted_;  ///< samples, and those inside the window
  std::vector<Dynamics> dynamics_;
  std::vector<Member> members_;
};

}  // namespace washout::optimum
