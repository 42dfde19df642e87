// What a replay measures, written and read: the summary's and the score's JSON, the referee
// on a command file, the normalised score, and the eps and classical-scale fits.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "replay.hpp"

namespace washout::replay {

namespace {
nlohmann::json perceived_json(const PerceivedError& e, const PerceivedError& fixed,
                              const app::RefereeChoice& referee) {
  using nlohmann::json;
  json channels = json::object();
  for (std::size_t i = 0; i < 6; ++i) {
    const ChannelError& c = e.channels[i];
    channels[PerceivedError::kChannels[i]] = {{"rms", c.rms},
                                              {"peak", c.peak},
                                              {"rms_raw", c.rms_raw},
                                              {"false_cues", c.rms_false},
                                              {"missing_cues", c.rms_missing},
                                              {"scaled_cues", c.rms_scaled},
                                              {"false_rows", c.false_rows}};
  }
  const ErrorMeasure& measure = referee.measure;
  return {{"model", referee.name},
          {"unit", "perception thresholds"},
          {"measure",
           {{"form", measure.form == ErrorMeasure::Form::kJnd ? "jnd" : "threshold units"},
            {"weber", measure.weber},
            {"false_weight", measure.false_weight}}},
          {"total", e.total},
          {"false_cues", e.false_cues},
          {"missing_cues", e.missing_cues},
          {"scaled_cues", e.scaled_cues},
          {"fixed", fixed.total},
          {"rows", e.rows},
          {"engage_window", e.window},
          {"channels", channels}};
}
// normalised_score and, when known, the optimum's E (perceived_error.optimum).
void put_normalised(nlohmann::json& j, const PerceivedError& e, const PerceivedError& fixed,
                    std::optional<double> optimum) {
  const std::optional<double> n = normalised_score(e.total, fixed.total, optimum);
  j["normalised_score"] = n ? nlohmann::json(*n) : nlohmann::json(nullptr);
  j["perceived_error"]["optimum"] = optimum ? nlohmann::json(*optimum) : nlohmann::json(nullptr);
}
}  // namespace

std::optional<double> normalised_score(double E, double E_fixed, std::optional<double> E_opt) {
  if (!E_opt || !(E_fixed > *E_opt)) return std::nullopt;
  return (E - *E_opt) / (E_fixed - *E_opt);
}

double read_optimum_total(const std::string& summary_json, const std::string& machine,
                          std::size_t rows) {
  std::ifstream in(summary_json);
  if (!in) throw ReplayError(summary_json + ": cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    if (!j.contains("optimum"))
      throw ReplayError(summary_json + ": not a summary of washout optimum (no \"optimum\")");
    const std::string m = j.at("machine").get<std::string>();
    const auto n = j.at("rows").get<std::size_t>();
    if (m != machine)
      throw ReplayError(summary_json + ": the optimum is for machine " + m + ", not " + machine);
    if (n != rows) {
      throw ReplayError(summary_json + ": the optimum has " + std::to_string(n) +
                        " rows, this run " + std::to_string(rows) + " (another flight or step)");
    }
    return j.at("perceived_error").at("total").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw ReplayError(summary_json + ": " + e.what());
  }
}

void write_summary_json(std::ostream& os, const Summary& s) {
  using nlohmann::json;
  auto v3 = [](const auto& v) { return json::array({v.x(), v.y(), v.z()}); };
  json j;
  j["rows"] = s.rows;
  j["peak_excursion"] = v3(s.peak);
  j["rms_beta_error"] = v3(s.rms_beta);
  j["rms_omega_error"] = v3(s.rms_omega);
  j["peak_beta_error"] = v3(s.peak_beta);
  j["peak_omega_error"] = v3(s.peak_omega);
  j["beta_correlation"] = v3(s.corr_beta);
  j["omega_correlation"] = v3(s.corr_omega);
  j["false_cues_beta"] = v3(s.false_beta);
  j["false_cues_omega"] = v3(s.false_omega);
  j["S"] = s.S;
  j["S_incomplete"] = s.S_incomplete;
  j["machine"] = s.machine.empty() ? json(nullptr) : json(s.machine);
  j["limited_rows"] = s.limited_rows;
  j["limited_fraction"] = s.limited_fraction();
  j["perceived_error"] = perceived_json(s.perceived, s.perceived_fixed, s.referee);
  put_normalised(j, s.perceived, s.perceived_fixed, s.optimum_total);
  // The actuators' limits and the extremes commanded, under the word of the kind's actuator
  // (a gantry's axes are its peak; a yaw axis alone has no actuator's word).
  struct Actuators {
    const char* word;
    double lo, hi, velocity, acceleration;
  };
  const std::optional<Actuators> a = [&]() -> std::optional<Actuators> {
    if (s.machine.empty()) return std::nullopt;
    const Hexapod& x = s.hexapod;
    const RotaryHexapod& r = s.rotary;
    const SeatMover& m = s.seat;
    switch (s.machine_kind) {
      case MachineKind::kHexapod:
        return Actuators{"leg", x.leg_min, x.leg_max, x.leg_velocity, x.leg_acceleration};
      case MachineKind::kRotaryHexapod:
        return Actuators{"crank", r.crank_min, r.crank_max, r.crank_velocity, r.crank_acceleration};
      case MachineKind::kSeatMover:
        if (m.count == 0) return std::nullopt;
        return Actuators{"actuator", m.actuator_min, m.actuator_max, m.actuator_velocity,
                         m.actuator_acceleration};
      default: return std::nullopt;
    }
  }();
  if (a) {
    const std::string w = a->word;
    j[w + "_min"] = a->lo;
    j[w + "_max"] = a->hi;
    j[w + "_velocity_max"] = a->velocity;
    j[w + "_accel_max"] = a->acceleration;
    j[w + "_commanded_min"] = s.leg_min;
    j[w + "_commanded_max"] = s.leg_max;
  }
  if (!s.machine.empty() && s.machine_kind == MachineKind::kSeatMover) {
    if (s.dropped) {
      static const char* const axis[] = {"x", "y", "z", "phi", "theta", "psi"};
      json dropped = json::array(), max = json::object(), rms = json::object();
      for (int i = 0; i < 6; ++i) {
        if (!s.dropped->freedom[static_cast<std::size_t>(i)]) continue;
        dropped.push_back(axis[i]);
        max[axis[i]] = s.dropped->max[static_cast<std::size_t>(i)];
        rms[axis[i]] = s.dropped->rms(i);
      }
      j["projection"] = {{"dropped", dropped},
                         {"dropped_max", max},
                         {"dropped_rms", rms},
                         {"tilt_max", s.dropped->tilt_max}};
    }
  }
  os << j.dump(2) << '\n';
}

Score score(const std::vector<Frame>& frames, double h, double g, const std::vector<Pose>& poses,
            const Machine& machine, const app::RefereeChoice& judge) {
  if (poses.size() != frames.size())
    throw ReplayError(std::to_string(poses.size()) + " poses for " + std::to_string(frames.size()) +
                      " frames of the input");
  const double window = engage_window(machine);
  Referee referee(judge.model, h, g, judge.measure, window),
      fixed(judge.model, h, g, judge.measure, window);
  CabMotion cab(h, g);
  Score out;
  out.referee = judge;
  out.machine = machine.name;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Pose& pose = poses[k];  // for t_k + h
    // Machine::inside, to the printed poses' round-off.
    out.outside_limits += machine.inside(machine.reference_from_head(pose), 1e-9) ? 0 : 1;
    const SensedMotion<double> aircraft = aircraft_motion(frames[k].sample, g);
    referee.add(aircraft, cab.next(pose));
    fixed.add(aircraft, neutral_cab(g));
    ++out.rows;
  }
  out.perceived = referee.result();
  out.perceived_fixed = fixed.result();
  return out;
}

Score score(const std::vector<Frame>& frames, double h, double g, const std::string& commands_csv,
            const Machine& machine, const app::RefereeChoice& judge) {
  io::CsvReader csv(commands_csv);
  // The first seven of the output's columns: t and the head's pose.
  const std::vector<std::string> names = column_names(false, nullptr);
  const std::size_t ct = csv.column(names[0]);
  std::array<std::size_t, 6> col{};
  for (std::size_t i = 0; i < 6; ++i) col[i] = csv.column(names[i + 1]);
  std::vector<Pose> poses;
  for (const Frame& f : frames) {
    if (!csv.next()) {
      throw ReplayError(commands_csv + ": " + std::to_string(poses.size()) + " rows for " +
                        std::to_string(frames.size()) + " frames of the input");
    }
    const double t = csv.number(ct);
    if (std::abs(t - f.t) > 1e-9 * std::max(1.0, std::abs(f.t))) {
      throw ReplayError(commands_csv + ":" + std::to_string(csv.line()) +
                        ": t = " + io::format_double(t) + ", the input's frame is at " +
                        io::format_double(f.t));
    }
    Vector6d q;
    for (int i = 0; i < 6; ++i) q[i] = csv.number(col[static_cast<std::size_t>(i)]);
    poses.push_back(Pose::from_vector(q));
  }
  if (csv.next()) {
    throw ReplayError(commands_csv + ":" + std::to_string(csv.line()) + ": more rows than the " +
                      std::to_string(frames.size()) + " frames of the input");
  }
  return score(frames, h, g, poses, machine, judge);
}

void write_score_json(std::ostream& os, const Score& s) {
  using nlohmann::json;
  json j;
  j["perceived_error"] = perceived_json(s.perceived, s.perceived_fixed, s.referee);
  j["rows"] = s.rows;
  j["outside_limits"] = s.outside_limits;
  j["machine"] = s.machine;
  put_normalised(j, s.perceived, s.perceived_fixed, s.optimum_total);
  os << j.dump(2) << '\n';
}

ScaleFit fit_classical_scale(const std::vector<Frame>& frames, ClassicalParameters c,
                             const Parameters& index, double limit) {
  // Bisection on x in [lo, hi] for the largest x whose peak stays within the limit, the
  // peak growing with x; `set` puts x into c; geometric midpoints if `log_scale`.
  auto bisect = [&](double lo, double hi, const std::function<void(double)>& set, bool log_scale) {
    set(lo);
    Summary best = replay(frames, MotionSystem::classical(c, index));
    double x_best = lo;
    for (int i = 0; i < 40; ++i) {
      const double mid = log_scale ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
      set(mid);
      const Summary m = replay(frames, MotionSystem::classical(c, index));
      if (m.peak_excursion() > limit) {
        hi = mid;
      } else {
        lo = mid;
        best = m;
        x_best = mid;
      }
    }
    set(x_best);
    return std::pair{x_best, best};
  };
  c.scale.setConstant(1.0);
  if (replay(frames, MotionSystem::classical(c, index)).peak_excursion() > limit) {
    const auto [k, s] = bisect(
        1e-6, 1.0, [&](double v) { c.scale.setConstant(v); }, false);
    return {k, c.hp_omega, s};
  }
  // Full scale stays within: lower ω_n (less washout) until the peak reaches the limit;
  // the peak grows with 1/ω_n.
  const double w0 = c.hp_omega;
  const auto [inv_w, s] = bisect(
      1.0 / w0, 1000.0 / w0, [&](double v) { c.hp_omega = 1.0 / v; }, true);
  return {1.0, 1.0 / inv_w, s};
}

std::optional<EpsFit> fit_eps(const std::vector<Frame>& frames, Parameters p, double limit) {
  auto peak_at = [&](double eps) {
    p.eps = eps;
    return replay(frames, MotionSystem::quasi_optimum(p));
  };
  double hi = p.eps > 0 ? p.eps : 1e-9;  // within the limit
  Summary s_hi = peak_at(hi);
  const double cap = p.eps > 0 ? 1e6 * p.eps : 1e3;
  while (s_hi.peak_excursion() > limit) {
    if (hi >= cap) return std::nullopt;
    hi *= 4;
    s_hi = peak_at(hi);
  }
  double lo = hi;  // beyond the limit, or tiny
  while (lo > 1e-14) {
    lo /= 4;
    if (peak_at(lo).peak_excursion() > limit) break;
    hi = lo;
  }
  s_hi = peak_at(hi);
  while (hi / lo > 1.0 + 1e-4) {
    const double mid = std::sqrt(lo * hi);
    const Summary s_mid = peak_at(mid);
    if (s_mid.peak_excursion() > limit) {
      lo = mid;
    } else {
      hi = mid;
      s_hi = s_mid;
    }
  }
  return EpsFit{hi, s_hi};
}

}  // namespace washout::replay
