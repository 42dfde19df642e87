#pragma once
/// @file judge.hpp
/// Which washout is better (`washout judge`, docs/comparison.md): every washout the
/// project ships and the offline optimum, on one flight and one machine, scored by the
/// referee, with the normalised score (E − E_opt)/(E_fixed − E_opt).

#include <array>
#include <string>
#include <vector>

#include "optimum.hpp"
#include "tune.hpp"

namespace washout::judge {

/// The flights judged, as paths under the data folder: the report's three tasks, every
/// JSBSim flight (jsbsim/*.jsbsim.csv, JSBSim's own logs) and the FlightGear recording
/// (flightgear/c172p-turn.udp.txt).
[[nodiscard]] std::vector<std::string> flights(const std::string& data_dir);
/// One of them, loaded: a FlightGear recording in its own format on the live bridge's
/// 120-Hz grid (its frames come 0.05 to 1 s apart, each held), a JSBSim log in its own, the
/// tasks in the replay format, each at its step.
[[nodiscard]] tune::Flight load_flight(const std::string& data_dir, const std::string& name);

/// The built-in machines the judge judges: every one but the rotary hexapod and the seat
/// movers, which the offline optimum does not model yet (issue 40, item 4).
[[nodiscard]] std::vector<Machine> judged_machines();

/// The tuned preset file of `algorithm` for a machine: data_dir/presets/tuned-ALGORITHM-
/// MACHINE.json for a built-in machine, and for any other that of the built-in machine of its
/// kind (report-gantry's for a gantry, hexapod-generic's for a linear hexapod,
/// rotary-hexapod-diy's quasi-optimum for a rotary one, the built-in seat mover of its
/// actuators for a seat).  A rotary hexapod's classical is hexapod-generic's.  The
/// quasi-optimum's is the preset the README recommends (`washout presets --recommended`).
[[nodiscard]] std::string tuned_preset_file(const std::string& data_dir, app::Algorithm algorithm,
                                            const Machine& machine);

/// The washouts judged on `machine`: the quasi-optimum with the report's row for the flight
/// (`report_preset`), that row stabilised (its "-stable" row) and its tuned preset file
/// for the machine; the classical with its defaults (the report row's index and heading
/// stage) and its tuned preset file for the machine (`tuned_preset_file`).  Each is the
/// choices a user would make for it, so that its motion system is the one every front end
/// builds from them (app::motion_system): a tuned file judged is the file replayed.
struct Contestant {
  std::string name;
  app::Choices choices;
  [[nodiscard]] app::Algorithm algorithm() const { return app::expanded(choices).algorithm(); }
};
[[nodiscard]] std::vector<Contestant> contestants(const std::string& report_preset,
                                                  const std::string& data_dir,
                                                  const Machine& machine);

/// The report's row judged on a flight: the task's own row (tracking-case4-T2,
/// landing-case4-T2, pullup-case2-T10) for the report's tasks, landing-case2-T2 (the
/// preset the tuned files start from) for any other flight.
[[nodiscard]] std::string report_preset_for(const std::string& flight_file);

/// The perceived motion at one frame: the aircraft's and the cab's (p̂, q̂, r̂, f̂_x, f̂_y, f̂_z).
struct PerceivedRow {
  std::array<double, 6> aircraft{}, cab{};
};

/// One session played over a flight: its summary and, if asked, what the pilot
/// perceives at every frame (the vestibular model of the referee on the aircraft and on
/// the motion sent) and the head pose sent at every frame (Command::head).
[[nodiscard]] replay::Summary play(replay::Session& session,
                                   const std::vector<replay::Frame>& frames,
                                   std::vector<PerceivedRow>* perceived = nullptr,
                                   std::vector<Pose>* sent = nullptr);

/// A contestant's motion system on a machine, at step h; and its session.
[[nodiscard]] app::MotionSystem motion_system(const Contestant& c, double h,
                                              const Machine& machine);
[[nodiscard]] replay::Session session(const Contestant& c, double h, const Machine& machine);

/// Kendall's τ_a of two scorings of the same items: (concordant − discordant pairs) over
/// all pairs; 1 for the same order, −1 for the reverse.  Throws std::invalid_argument
/// unless both have the same length ≥ 2.
[[nodiscard]] double kendall_tau(const std::vector<double>& a, const std::vector<double>& b);

/// One contestant on one flight and machine.
struct Score {
  std::string name;
  double E = 0;
  std::optional<double> normalised;
  PerceivedError perceived;     ///< the referee's verdict: E's parts and channels
  double limited_fraction = 0;  ///< of the rows, where the limit stage changed the command
  double peak_excursion = 0;    ///< the travel used: max |r_c| on the most-used axis, ft
};

/// Every contestant and the optimum on one flight and machine.
struct Verdict {
  std::string flight;
  std::string machine;
  double E_fixed = 0, E_opt = 0;  ///< E_opt of the optimum as played through the pipeline
  /// Started from neutral and warm-started from every contestant's poses sent.
  optimum::Result optimum;
  std::size_t optimum_limited_rows = 0;  ///< rows of it the limit stage changed
  double optimum_limited_fraction = 0, optimum_peak_excursion = 0;  ///< as Score's
  PerceivedError optimum_perceived;                                 ///< E_opt's parts
  std::vector<Score> scores;  ///< the contestants', in `contestants` order
  /// With `perceived`: per frame, the optimum's (front) then each contestant's.
  std::vector<std::vector<PerceivedRow>> perceived;
  /// Every referee of the family (app::referees(), in order) and under each E/E_fixed of
  /// the optimum (front) then of each contestant: ratios[referee][0 = optimum, 1 + i].
  std::vector<std::string> referees;
  std::vector<std::vector<double>> ratios;
  /// The gain curve: under every referee (the same order), each contestant's poses sent
  /// scaled about neutral by s of kGainScales (every coordinate of the head pose: x, y, z
  /// and the gimbal angles) and scored as `washout score` scores poses, E/E_fixed:
  /// gain[referee][contestant][s].
  std::vector<std::vector<std::vector<double>>> gain;
};
/// E/E_fixed with both floored at a hundredth of a JND RMS (PerceptualObjective::
/// kImperceptible: below it no referee feels a difference): 1 where neither is felt, as
/// without motion, and never 0, so that a geometric mean stays a mean of every case.
[[nodiscard]] inline double ratio(double E, double E_fixed) {
  const double floor = optimum::PerceptualObjective::kImperceptible;
  return std::max(E, floor) / std::max(E_fixed, floor);
}

/// The scales of Verdict::gain.
inline constexpr std::array<double, 6> kGainScales = {0.1, 0.2, 0.3, 0.5, 0.7, 1.0};
/// The verdict by `referee`; the optimum against the worst of the family led by it (unless
/// `options` names its referees), each referee's E to beat the best of no motion and every
/// contestant under it.
[[nodiscard]] Verdict judge(const tune::Flight& flight, const Machine& machine,
                            const std::string& data_dir, optimum::Options options = {},
                            bool perceived = false,
                            const app::RefereeChoice& referee = app::referees().front());

}  // namespace washout::judge
