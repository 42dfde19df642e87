#include "optimum_objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace washout::optimum {

namespace {

// A row of six: the perceived ω then the perceived specific force.
double channel(const Perceived& y, std::size_t i) {
  const auto k = static_cast<Eigen::Index>(i % 3);
  return i < 3 ? y.omega[k] : y.force[k];
}

}  // namespace

PerceptualObjective::PerceptualObjective(const std::vector<replay::Frame>& frames, double h,
                                         double g, const std::vector<app::RefereeChoice>& referees,
                                         const std::vector<double>& references, double window)
    : h_(h),
      g_(g),
      n_(frames.size()),
      uncounted_(std::min(static_cast<std::size_t>(uncounted_rows(window, h)), frames.size())) {
  if (referees.empty()) throw std::invalid_argument("washout optimum: no referee");
  if (!references.empty() && references.size() != referees.size())
    throw std::invalid_argument("washout optimum: one reference per referee");
  for (const app::RefereeChoice& r : referees) {
    std::size_t d = 0;
    while (d < dynamics_.size() && !dynamics_[d].model.same_dynamics(r.model)) ++d;
    if (d == dynamics_.size()) {
      Dynamics dyn{r.model, Vestibular(r.model, h, g), std::vector<double>(6 * n_),
                   std::vector<double>(6 * n_), std::vector<double>(6 * n_)};
      Vestibular aircraft(r.model, h, g);
      for (std::size_t k = 0; k < n_; ++k) {
        const SensedMotion<double> a = aircraft_motion(frames[k].sample, g);
        const Perceived y = aircraft.step(a.omega, a.alpha);
        for (std::size_t i = 0; i < 6; ++i) dyn.perceived_aircraft[6 * k + i] = channel(y, i);
      }
      dynamics_.push_back(std::move(dyn));
    }
    Referee still(r.model, h, g, r.measure, window);
    for (const replay::Frame& f : frames) still.add(aircraft_motion(f.sample, g), neutral_cab(g));
    const double e_fixed = still.result().total;
    const double b =
        std::max(references.empty() ? e_fixed : references[members_.size()], kImperceptible);
    Member m{r.name,
             r.measure,
             Vector6d(),
             d,
             e_fixed,
             b * b,
             std::vector<double>(6 * n_),
             std::vector<DeadZone>(6 * n_),
             std::vector<double>(6 * n_)};
    m.threshold << r.model.omega_threshold, r.model.force_threshold;
    for (std::size_t j = 0; j < 6 * n_; ++j) {
      const double a = dynamics_[d].perceived_aircraft[j];
      const double theta = m.threshold[static_cast<Eigen::Index>(j % 6)];
      m.n_aircraft[j] = jnd_scale(a, theta, r.measure.weber).n;
      m.dead[j] = jnd_dead_zone(a, m.n_aircraft[j], theta, r.measure);
    }
    members_.push_back(std::move(m));
  }
}

double PerceptualObjective::evaluate(const std::vector<Vector3d>& omega,
                                     const std::vector<Vector3d>& alpha, double* grad) {
  // Each dynamics' perception of the cab, and each member's ẽ of every sample
  // (referee.hpp) with 2ẽ ∂ẽ/∂c.
  for (Member& m : members_) m.e2 = 0.0;
  for (std::size_t d = 0; d < dynamics_.size(); ++d) {
    Vestibular cab(dynamics_[d].model, h_, g_);
    const std::vector<double>& ya = dynamics_[d].perceived_aircraft;
    for (std::size_t k = 0; k < n_; ++k) {
      const Perceived y = cab.step(omega[k], alpha[k]);
      if (k < uncounted_) continue;  // the engage window: the filters run, no E counts it
      for (Member& m : members_) {
        if (m.dynamics != d) continue;
        for (std::size_t i = 0; i < 6; ++i) {
          const std::size_t j = 6 * k + i;
          const double c = channel(y, i);
          if (c >= m.dead[j].lo && c <= m.dead[j].hi) {  // ẽ = 0: no logarithm to take
            m.de2[j] = 0.0;
            continue;
          }
          const CueError e = cue_error(c, ya[j], m.n_aircraft[j],
                                       m.threshold[static_cast<Eigen::Index>(i)], m.measure);
          m.e2 += e.e * e.e;
          m.de2[j] = 2 * e.e * e.de_dc;
        }
      }
    }
  }
  const double inv_n = 1.0 / static_cast<double>(std::max<std::size_t>(n_ - uncounted_, 1));
  double sum = 0.0;
  for (Member& m : members_) {
    m.total = std::sqrt(m.e2 * inv_n);
    m.ratio2 = m.e2 * inv_n / m.scale;
    sum += std::pow(m.ratio2, kPower);
  }
  const double bound = std::pow(sum, 1 / kPower);
  const double F2 = members_.front().scale;
  if (grad == nullptr) return F2 * bound;
  // ∂J/∂r_m = D_1 (r_m/P)^{p−1} with P the bound; ∂r_m/∂(Σ ẽ²) = 1/(n D_m): the
  // weights of each dynamics' perceived cues, then back through its filters.
  std::fill(grad, grad + 6 * n_, 0.0);
  for (std::size_t d = 0; d < dynamics_.size(); ++d) {
    Dynamics& dyn = dynamics_[d];
    std::fill(dyn.w.begin(), dyn.w.end(), 0.0);
    for (const Member& m : members_) {
      if (m.dynamics != d || bound <= 0) continue;
      const double c = F2 * std::pow(m.ratio2 / bound, kPower - 1) * inv_n / m.scale;
      for (std::size_t j = 0; j < 6 * n_; ++j) dyn.w[j] += c * m.de2[j];
    }
    dyn.adjoint.adjoint(dyn.w.data(), dyn.gs.data(), n_);
    for (std::size_t j = 0; j < 6 * n_; ++j) grad[j] += dyn.gs[j];
  }
  return F2 * bound;
}

std::vector<RefereeTotal> PerceptualObjective::totals() const {
  std::vector<RefereeTotal> out;
  for (const Member& m : members_) out.push_back({m.name, m.total, m.e_fixed});
  return out;
}

}  // namespace washout::optimum
