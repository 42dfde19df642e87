#pragma once
/// @file judge_report.hpp
/// The judge's analysis (`washout judge`, docs/comparison.md): from the verdicts of
/// judge.hpp to the tables — the main table and its robust summaries, the table under the
/// other referees, the Sinacori–Schroeder table — their CSV and markdown, and the choice of
/// the best quasi-optimum and the best classical.  Nothing here opens a file: each writer
/// writes to the stream it is given, the front end says where.

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "judge.hpp"
#include "omct.hpp"

namespace washout::judge {

/// The columns of every table, one a contestant in `contestants` order: the quasi-optimum's
/// three (kQuasiOptimumColumns), then the classical's two.
inline constexpr std::array<const char*, 5> kColumns = {"report row", "stabilised row",
                                                        "tuned quasi-optimum",
                                                        "classical",  // printed
                                                        "tuned classical"};
/// How many of kColumns, from the first, are the quasi-optimum's.
inline constexpr std::size_t kQuasiOptimumColumns = 3;

/// The median of `v`: the middle value, or the mean of the two middle ones; NaN if empty.
[[nodiscard]] double median(std::vector<double> v);

/// The geometric mean of positive `ratios`: exp of the mean of their logs, summed in order
/// (NaN if empty).
[[nodiscard]] double geometric_mean(const std::vector<double>& ratios);

/// The robust summaries of the main table, per column of kColumns: a ratio whose
/// denominator E_fixed − E_opt is small makes a mean of normalised scores meaningless; the
/// median of them, and the geometric mean of E/E_fixed (1: as good as no motion), are not.
struct TableSummary {
  std::array<double, kColumns.size()> median_score{};  ///< over the flights that have one
  std::array<double, kColumns.size()> geometric{};     ///< of E/E_fixed over every verdict
};
/// The summaries of `verdicts` (each with a Score per column; E_fixed > 0).  A column no
/// verdict has a normalised score for has a NaN median.  Throws std::invalid_argument for a
/// verdict without a score per column.
[[nodiscard]] TableSummary summarise(const std::vector<Verdict>& verdicts);

/// The best quasi-optimum and the best classical by their geometric mean of E/E_fixed, as
/// indices into kColumns (and `contestants`); the first of equals.
struct Best {
  std::size_t quasi_optimum = 0, classical = kQuasiOptimumColumns;
};
[[nodiscard]] Best best_contestants(const TableSummary& summary);

/// The spread of a tuned file's starts: how much its best depends on the start, the next
/// best minus the best of the objectives `washout tune` reached from each start (its
/// "tuned"."starts"; 0 for a file with fewer than two).  Not the largest minus the smallest:
/// one start that diverged (12.77 against 0.88 for hexapod-generic's quasi-optimum) would make
/// every margin a tie.
[[nodiscard]] double start_spread(const std::string& preset_file);

/// The two tuned files on one machine: each one's geometric mean of E/E_fixed over the
/// machine's verdicts, the larger of their start-to-start spreads, and the verdict: the
/// lower mean wins where the two differ by more than that spread, else a tie (a margin the
/// tuner's own start-to-start variation could reverse).
struct TunedComparison {
  std::string machine;
  double quasi_optimum = 0, classical = 0, spread = 0;
  [[nodiscard]] const char* verdict() const {
    if (std::abs(quasi_optimum - classical) <= spread) return "a tie";
    return quasi_optimum < classical ? "tuned quasi-optimum" : "tuned classical";
  }
};
/// Per machine of `verdicts` (in their order): `spread(machine)` the larger spread.
[[nodiscard]] std::vector<TunedComparison> compare_tuned(
    const std::vector<Verdict>& verdicts, const std::function<double(const std::string&)>& spread);
void write_tuned_markdown(std::ostream& os, const std::vector<TunedComparison>& rows);

/// The main table (judge.md, docs/comparison.md's): a row per verdict — flight, machine,
/// E_fixed, E_opt with the optimiser's time, stop, gradient and start, then each column's
/// normalised score with E in parentheses ("–" for none) — and the two summary rows.
/// `evaluations` is the optimum's budget a round, named in the header.
void write_table_markdown(std::ostream& os, const std::vector<Verdict>& verdicts,
                          const TableSummary& summary, int evaluations);
/// judge.csv: a row per verdict for the optimum, then one per contestant: E, E_fixed,
/// E_opt, the normalised score (empty for none), E's parts, the limited fraction and the
/// peak excursion.
void write_table_csv(std::ostream& os, const std::vector<Verdict>& verdicts);
/// judge-channels.csv: each of the six channels' error and its parts, per verdict, for the
/// optimum then every contestant.
void write_channels_csv(std::ostream& os, const std::vector<Verdict>& verdicts);

/// One row of the table under a referee of the family (app::referees()): per column, the
/// geometric mean of E/E_fixed over every flight and machine; Kendall's τ of that ranking
/// against the default referee's; the median over the cases (a flight on a machine) of τ
/// of the ranking within the case; the optimum's geometric mean, and the cases in which a
/// washout or the still cab has a lower E/E_fixed than the optimum.
struct SensitivityRow {
  std::string referee;
  std::vector<double> geometric;  ///< per contestant
  double tau_ranking = 0, median_tau = 0;
  double optimum = 0;
  int optimum_not_best = 0;
};
/// The row of `ratios` (E/E_fixed per contestant, then per case) against
/// `base`, the same under the referee as it is (same shape).
[[nodiscard]] SensitivityRow sensitivity_row(const std::string& referee,
                                             const std::vector<std::vector<double>>& ratios,
                                             const std::vector<std::vector<double>>& base);
/// The row of every referee of the verdicts (Verdict::ratios; the first: the default).
[[nodiscard]] std::vector<SensitivityRow> sensitivity(const std::vector<Verdict>& verdicts);
/// The column (contestant) with the lowest geometric mean under every referee of `rows`, or
/// the number of columns where the referees disagree (none is best under all).
[[nodiscard]] std::size_t consensus_best(const std::vector<SensitivityRow>& rows);
/// judge-sensitivity.md: a row per referee, the geometric means to 3 decimals and the τs
/// to 2, then the consensus (consensus_best) in words.
void write_sensitivity_markdown(std::ostream& os, const std::vector<SensitivityRow>& rows);

/// judge-gain.csv: flight, machine, washout, referee, s, E/E_fixed of the washout's poses
/// scaled by s (Verdict::gain), a row each.
void write_gain_csv(std::ostream& os, const std::vector<Verdict>& verdicts);
/// judge-gain.md: per referee and washout, the geometric mean over the verdicts of E/E_fixed
/// at each s of kGainScales, and the s where it is lowest.
void write_gain_markdown(std::ostream& os, const std::vector<Verdict>& verdicts);

/// Every contestant on the Sinacori–Schroeder plane (omct.hpp: gain and phase distortion
/// at 1 rad/s of each axis's direct OMCT test, and the region), on one machine.
struct SinacoriRow {
  std::string machine, washout;  ///< washout: its column of kColumns
  std::vector<replay::SinacoriPoint> points;
};
/// The rows per built-in machine, then per column, of the JSBSim flights' contestants (the
/// report row landing-case2-T2) at the OMCT's step, 0.01 s.
[[nodiscard]] std::vector<SinacoriRow> sinacori_table(const std::string& data_dir,
                                                      unsigned threads = 0);
/// judge-sinacori.csv: machine,washout,axis,gain,phase_deg,region — a row per axis.
void write_sinacori_csv(std::ostream& os, const std::vector<SinacoriRow>& rows);
/// The table of judge.md after the main one: a row per machine and washout, a cell per
/// axis ("gain, phase°; region").
void write_sinacori_markdown(std::ostream& os, const std::vector<SinacoriRow>& rows);

/// The perceived motion of a verdict judged with `perceived`, for plot_perceived.py: t,
/// then the six channels of the aircraft, the optimum, and the best quasi-optimum and
/// classical, at every frame of step h.
void write_perceived_csv(std::ostream& os, const Verdict& verdict, double h, const Best& best);

}  // namespace washout::judge
