#pragma once
/// @file tune.hpp
/// Tuning a washout against the referee (referee.hpp): the parameters that minimise the
/// mean perceived error E over a set of flights under a machine, by a derivative-free
/// optimiser (NLopt's BOBYQA), the flights replayed in parallel for every evaluation.
/// The result is a preset file that `washout replay --preset-file` reads.

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "replay.hpp"

namespace washout::tune {

/// One flight to tune or report on.
struct Flight {
  std::string name;
  std::vector<replay::Frame> frames;
  double h = 0;
};

/// A tuned parameter: its name (as the replay's option and the preset file write it),
/// its bounds, and whether it is searched in log scale.
struct Knob {
  std::string name;
  double lo, hi;
  bool log_scale;
};

/// The quasi-optimum's knobs: eps, T, k, K_beta, K_omega, d_x, d_y, d_z and the
/// stabilising options attitude_return, gamma_leak and tilt_gain_fraction, with bounds
/// around `base` (docs/perception.md lists them).
[[nodiscard]] std::vector<Knob> quasi_optimum_knobs(const Parameters& base);
/// The classical washout's: scale, hp_omega, hp_break, tilt_omega, tilt_rate_limit,
/// rotation_scale, rotation_break.
[[nodiscard]] std::vector<Knob> classical_knobs();

struct Options {
  int evaluations = 150;  ///< objective evaluations (each replays every tuning flight)
  unsigned threads = 0;   ///< 0: all cores
  /// Called after every evaluation: its number, E there, the best E so far.
  std::function<void(int, double, double)> progress;
};

struct Result {
  std::vector<double> values;  ///< per knob
  double E_start = 0, E_best = 0;
  int evaluations = 0;
  std::string stop;  ///< NLopt's reason
};

/// The quasi-optimum: tunes `knobs` of `base` on `flights` under `machine`.
[[nodiscard]] Result tune_quasi_optimum(const Parameters& base, const std::vector<Knob>& knobs,
                                        const std::vector<Flight>& flights, const Machine& machine,
                                        const Options& options);
/// The classical washout (with `index` for the heading and g, as replay takes them).
[[nodiscard]] Result tune_classical(const ClassicalParameters& base, const Parameters& index,
                                    const std::vector<Knob>& knobs,
                                    const std::vector<Flight>& flights, const Machine& machine,
                                    const Options& options);

/// The parameters with the knobs set.
[[nodiscard]] Parameters apply(Parameters p, const std::vector<Knob>& knobs,
                               const std::vector<double>& values);
[[nodiscard]] ClassicalParameters apply(ClassicalParameters c, const std::vector<Knob>& knobs,
                                        const std::vector<double>& values);

/// One flight's replay of the classical washout (h set to the flight's) on the machine:
/// what the tuner evaluates, and what a report on other flights runs.
[[nodiscard]] std::function<replay::Summary(const Flight&)> classical_run(
    const ClassicalParameters& c, const Parameters& index, const Machine& machine);

/// Mean E over flights of the quasi-optimum with parameters p (h set to each flight's) on
/// the machine, the replays' laws stepped in batches (replay::replay_many), on `threads`
/// threads (0: all cores).  What the tuner evaluates.
[[nodiscard]] double quasi_optimum_error(const Parameters& p, const std::vector<Flight>& flights,
                                         const Machine& machine, unsigned threads);

/// Mean E over flights (all cores), for reporting on flights not tuned on.
[[nodiscard]] double mean_error(const std::function<replay::Summary(const Flight&)>& run,
                                const std::vector<Flight>& flights, unsigned threads);

}  // namespace washout::tune
