#pragma once
// Synthetic flights that no washout should survive unaided, each consistent in its
// kinematics (body rates from the Euler rates, the turn's centripetal acceleration):
// 360° turns both ways, a 10-minute holding pattern, a touchdown spike, 60 s of
// sustained 0.5 g, and seeded random samples.  All at h = 0.05 s, in the replay's units.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "washout/stepper.hpp"

namespace washout::test {

struct Flight {
  std::string name;
  double h = 0.05;
  std::vector<AircraftSampled> samples;
};

// Level flight at speed V with a bank schedule φ(t) (coordinated: ψ̇ = g tan φ / V).
class LevelFlightBuilder {
 public:
  explicit LevelFlightBuilder(double h, double V = 200.0, double g = 32.2) : h_(h), V_(V), g_(g) {}

  // Holds for `seconds`, the bank going linearly from its current value to `bank_to`.
  void segment(double seconds, double bank_to, Vector3d extra_accel = Vector3d::Zero()) {
    const int n = static_cast<int>(std::lround(seconds / h_));
    const double phi0 = phi_, phi_rate = n > 0 ? (bank_to - phi0) / (n * h_) : 0.0;
    for (int i = 0; i < n; ++i) {
      const double psi_rate = g_ * std::tan(phi_) / V_;
      AircraftSampled s;
      s.attitude = {phi_, 0.0, psi_};
      // ω = (φ̇ − ψ̇ sθ, θ̇ cφ + ψ̇ sφ cθ, −θ̇ sφ + ψ̇ cφ cθ) with θ = 0.
      s.omega = {phi_rate, psi_rate * std::sin(phi_), psi_rate * std::cos(phi_)};
      s.accel = V_ * psi_rate * Vector3d(-std::sin(psi_), std::cos(psi_), 0.0) + extra_accel;
      samples_.push_back(s);
      phi_ += h_ * phi_rate;
      psi_ += h_ * psi_rate;
    }
    phi_ = bank_to;
  }
  [[nodiscard]] double heading() const { return psi_; }
  [[nodiscard]] std::vector<AircraftSampled> take() { return std::move(samples_); }

 private:
  double h_, V_, g_, phi_ = 0.0, psi_ = 0.0;
  std::vector<AircraftSampled> samples_;
};

inline Flight turn_360(double sign) {
  const double h = 0.05, bank = sign * 30.0 * M_PI / 180.0;
  LevelFlightBuilder b(h);
  b.segment(5, 0);
  b.segment(3, bank);
  // 30° bank at 200 ft/s turns at 5.3 °/s: 68 s for a full circle.
  b.segment(68, bank);
  b.segment(3, 0);
  b.segment(40, 0);
  return {sign > 0 ? "turn-360-right" : "turn-360-left", h, b.take()};
}

// A coordinated 45° turn: 5 s level, rolled in over 3 s, held 20 s, rolled out over 3 s,
// then 40 s of level flight (the roll-out ends at 31 s).
inline Flight turn_45_and_level() {
  LevelFlightBuilder b(0.05);
  b.segment(5, 0);
  b.segment(3, M_PI / 4);
  b.segment(20, M_PI / 4);
  b.segment(3, 0);
  b.segment(40, 0);
  return {"turn-45", 0.05, b.take()};
}

inline Flight holding_pattern() {
  const double h = 0.05, bank = std::atan(200.0 * 3.0 * M_PI / 180.0 / 32.2);  // 3 °/s
  LevelFlightBuilder b(h);
  for (int lap = 0; lap < 5; ++lap) {  // 5 × 120 s: two 180° turns, two 1-min legs
    for (int half = 0; half < 2; ++half) {
      b.segment(2, bank);
      b.segment(58, bank);
      b.segment(2, 0);
      b.segment(58, 0);
    }
  }
  return {"holding-10-min", h, b.take()};
}

inline Flight touchdown_spike() {
  const double h = 0.05;
  LevelFlightBuilder b(h);
  b.segment(10, 0);
  std::vector<AircraftSampled> s = b.take();
  AircraftSampled spike;
  spike.accel = {-20.0, 5.0, -15.0 * 32.2};  // a 15-g jolt up, a bump back, a side kick
  spike.omega = {0.3, 0.8, -0.2};
  s.push_back(spike);
  for (int i = 0; i < 600; ++i) {  // 30 s of rollout braking
    AircraftSampled r;
    r.accel = {-8.0, 0.0, 0.0};
    s.push_back(r);
  }
  return {"touchdown-spike", h, s};
}

inline Flight sustained_half_g() {
  const double h = 0.05;
  LevelFlightBuilder b(h);
  b.segment(5, 0);
  b.segment(60, 0, Vector3d(16.1, 0.0, 0.0));
  b.segment(20, 0);
  return {"sustained-half-g", h, b.take()};
}

inline Flight random_samples(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Flight f{"random-" + std::to_string(n), 0.05, {}};
  f.samples.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    AircraftSampled s;
    s.attitude = {M_PI * U(rng), 0.5 * M_PI * U(rng), M_PI * U(rng)};
    s.accel = {1e4 * U(rng), 1e4 * U(rng), 1e4 * U(rng)};
    s.omega = {50 * U(rng), 50 * U(rng), 50 * U(rng)};
    f.samples.push_back(s);
  }
  return f;
}

}  // namespace washout::test
