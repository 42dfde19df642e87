#include "judge.hpp"

#include <algorithm>
#include <filesystem>
#include <washout/playback.hpp>
#include <washout/presets.hpp>
#include <washout/referee.hpp>
#include <washout/vestibular.hpp>

#include "preset_file.hpp"

namespace washout::judge {

std::vector<std::string> flights(const std::string& data_dir) {
  std::vector<std::string> out = {"tracking.csv", "landing.csv", "pullup.csv"};
  std::vector<std::string> jsbsim;
  for (const auto& e : std::filesystem::directory_iterator(data_dir + "/jsbsim")) {
    const std::string name = e.path().filename().string();
    const std::string tail = ".jsbsim.csv";
    if (name.size() > tail.size() &&
        name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
      jsbsim.push_back("jsbsim/" + name);
  }
  std::sort(jsbsim.begin(), jsbsim.end());
  out.insert(out.end(), jsbsim.begin(), jsbsim.end());
  out.emplace_back("flightgear/c172p-turn.udp.txt");
  return out;
}

tune::Flight load_flight(const std::string& data_dir, const std::string& name) {
  tune::Flight f{name, {}, 0};
  const bool flightgear = name.rfind("flightgear/", 0) == 0;
  const bool jsbsim = name.rfind("jsbsim/", 0) == 0;
  f.frames = replay::load_frames(
      data_dir + "/" + name, flightgear ? std::optional<double>(1.0 / 120) : std::nullopt, &f.h,
      flightgear ? replay::InputFormat::kFlightgear
                 : (jsbsim ? replay::InputFormat::kJsbsim : replay::InputFormat::kReplay));
  return f;
}

std::string report_preset_for(const std::string& flight_file) {
  const std::string base = flight_file.substr(flight_file.find_last_of('/') + 1);
  if (base == "tracking.csv") return "tracking-case4-T2";
  if (base == "landing.csv") return "landing-case4-T2";
  if (base == "pullup.csv") return "pullup-case2-T10";
  return "landing-case2-T2";
}

std::vector<Machine> judged_machines() {
  std::vector<Machine> out;
  for (Machine& m : builtin_machines())
    if (m.kind != MachineKind::kRotaryHexapod && m.kind != MachineKind::kSeatMover)
      out.push_back(std::move(m));
  return out;
}

std::string tuned_preset_file(const std::string& data_dir, app::Algorithm algorithm,
                              const Machine& machine) {
  Machine builtin;
  // A machine file's: the built-in machine's of its kind (a seat mover's, of its actuators
  // and yaw axis: seat_rig_for).  A rotary hexapod has a tuned quasi-optimum of its own
  // (rotary-hexapod-diy's, tools/tune_presets.sh) and the linear hexapod's classical.
  const bool rotary = machine.kind == MachineKind::kRotaryHexapod;
  const std::string tuned_for =
      find_builtin_machine(machine.name, builtin) && builtin.kind == machine.kind &&
              !(rotary && algorithm == app::Algorithm::kClassical)
          ? machine.name
      : machine.kind == MachineKind::kSeatMover              ? seat_rig_for(machine.seat)
      : machine.kind == MachineKind::kGantry                 ? "report-gantry"
      : rotary && algorithm == app::Algorithm::kQuasiOptimum ? "rotary-hexapod-diy"
                                                             : "hexapod-generic";
  return data_dir + "/presets/tuned-" + std::string(app::name(algorithm)) + "-" + tuned_for +
         ".json";
}

std::vector<Contestant> contestants(const std::string& report_preset, const std::string& data_dir,
                                    const Machine& machine) {
  if (!find_preset(report_preset))
    throw std::invalid_argument("washout judge: no preset " + report_preset);
  const std::string stable = report_preset.substr(0, report_preset.rfind('-')) + "-stable";
  auto with = [](std::initializer_list<std::pair<const char*, std::string>> words) {
    app::Choices c;
    for (const auto& [name, value] : words) c.set_text(name, value);
    return c;
  };
  using app::Algorithm;
  const std::string classical(app::name(Algorithm::kClassical));
  return {
      {report_preset, with({{"preset", report_preset}})},
      {stable, with({{"preset", stable}})},
      {"tuned quasi-optimum",
       with({{"preset_file", tuned_preset_file(data_dir, Algorithm::kQuasiOptimum, machine)}})},
      {classical, with({{"algorithm", classical}, {"preset", report_preset}})},
      {"tuned classical",
       with({{"preset_file", tuned_preset_file(data_dir, Algorithm::kClassical, machine)}})},
  };
}

app::MotionSystem motion_system(const Contestant& c, double h, const Machine& machine) {
  return app::motion_system(c.choices, h, machine);
}

replay::Session session(const Contestant& c, double h, const Machine& machine) {
  return replay::Session(motion_system(c, h, machine));
}

double kendall_tau(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2)
    throw std::invalid_argument("kendall_tau: two lists of the same length, at least 2");
  double concordant = 0, discordant = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      const double s = (a[i] - a[j]) * (b[i] - b[j]);
      concordant += s > 0 ? 1 : 0;
      discordant += s < 0 ? 1 : 0;
    }
  }
  const double pairs = static_cast<double>(a.size() * (a.size() - 1) / 2);
  return (concordant - discordant) / pairs;
}

replay::Summary play(replay::Session& s, const std::vector<replay::Frame>& frames,
                     std::vector<PerceivedRow>* perceived, std::vector<Pose>* sent) {
  for (const replay::Frame& f : frames) {
    s.frame(f);
    if (sent != nullptr) sent->push_back(s.command().head);
    if (perceived == nullptr) continue;
    // What the session's referee perceived (the vestibular filters run once).
    const Perceived& ya = s.referee().last_aircraft();
    const Perceived& yc = s.referee().last_cab();
    PerceivedRow row;
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(i);
      row.aircraft[k] = ya.omega[i];
      row.aircraft[k + 3] = ya.force[i];
      row.cab[k] = yc.omega[i];
      row.cab[k + 3] = yc.force[i];
    }
    perceived->push_back(row);
  }
  return s.summary();
}

Verdict judge(const tune::Flight& flight, const Machine& machine, const std::string& data_dir,
              optimum::Options options, bool perceived, const app::RefereeChoice& referee) {
  // The optimum against the worst of the whole family, the verdict's referee first (against
  // one referee per dynamics alone, a threshold variant finds washouts better than it).
  if (options.referees.empty()) options.referees = app::family_led_by(referee);
  Verdict v;
  v.flight = flight.name;
  v.machine = machine.name;
  const double g = Parameters{}.g;
  // The contestants first: their poses sent are the optimum's warm starts.
  const std::vector<Contestant> cs = contestants(report_preset_for(flight.name), data_dir, machine);
  std::vector<optimum::Start> starts;
  std::vector<replay::Summary> played;
  v.perceived.resize(perceived ? cs.size() + 1 : 0);
  std::vector<app::MotionSystem> systems;
  for (const Contestant& c : cs) {
    systems.push_back(motion_system(c, flight.h, machine));
    systems.back().referee = referee;
  }
  for (std::size_t i = 0; i < cs.size(); ++i) {
    replay::Session s(systems[i]);
    starts.push_back({cs[i].name, {}});
    played.push_back(
        play(s, flight.frames, perceived ? &v.perceived[i + 1] : nullptr, &starts.back().sent));
  }
  // The contestant's E under `r` (its session played again unless `r` is the verdict's).
  auto total_under = [&](const app::MotionSystem& system, const replay::Summary& as_played,
                         const app::RefereeChoice& r) {
    if (r.name == referee.name)
      return std::make_pair(as_played.perceived.total, as_played.perceived_fixed.total);
    app::MotionSystem again = system;
    again.referee = r;
    replay::Session s(again);
    const replay::Summary sum = play(s, flight.frames);
    return std::make_pair(sum.perceived.total, sum.perceived_fixed.total);
  };
  // What the optimum is to beat under each of its referees: the best of the still cab and
  // every contestant (optimum_objective.hpp's B_m), unless the options say.
  if (options.references.empty()) {
    for (const app::RefereeChoice& r : options.referees) {
      double best = INFINITY;
      for (std::size_t i = 0; i < cs.size(); ++i) {
        const auto [E, E_fixed] = total_under(systems[i], played[i], r);
        best = std::min({best, E, E_fixed});
      }
      options.references.push_back(best);
    }
  }
  v.optimum = optimum::solve(flight.frames, flight.h, g, machine, options, starts);
  const app::MotionSystem optimum_system = [&] {
    app::MotionSystem s =
        app::MotionSystem::playback(PlaybackLaw(v.optimum.law, flight.h, g), Parameters{}, machine);
    s.referee = referee;
    return s;
  }();
  replay::Session opt(optimum_system);
  const replay::Summary so = play(opt, flight.frames, perceived ? &v.perceived[0] : nullptr);
  v.E_opt = so.perceived.total;
  v.optimum_limited_rows = so.limited_rows;
  v.optimum_limited_fraction = so.limited_fraction();
  v.optimum_peak_excursion = so.peak_excursion();
  v.optimum_perceived = so.perceived;
  v.E_fixed = so.perceived_fixed.total;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const replay::Summary& sc = played[i];
    const double E = sc.perceived.total;
    v.scores.push_back({cs[i].name, E, replay::normalised_score(E, v.E_fixed, v.E_opt),
                        sc.perceived, sc.limited_fraction(), sc.peak_excursion()});
  }
  // Under every referee of the family: the optimum's and each contestant's E/E_fixed.
  auto ratio = [](const std::pair<double, double>& e) { return judge::ratio(e.first, e.second); };
  for (const app::RefereeChoice& r : app::referees()) {
    v.referees.push_back(r.name);
    std::vector<double> row = {ratio(total_under(optimum_system, so, r))};
    for (std::size_t i = 0; i < cs.size(); ++i)
      row.push_back(ratio(total_under(systems[i], played[i], r)));
    v.ratios.push_back(std::move(row));
    // The gain curve under r.
    std::vector<std::vector<double>> curves;
    for (const optimum::Start& sent : starts) {
      std::vector<double> curve;
      for (double scale : kGainScales) {
        std::vector<Pose> scaled;
        for (const Pose& q : sent.sent) scaled.push_back(Pose::from_vector(scale * q.vector()));
        const replay::Score sc = replay::score(flight.frames, flight.h, g, scaled, machine, r);
        curve.push_back(ratio({sc.perceived.total, sc.perceived_fixed.total}));
      }
      curves.push_back(std::move(curve));
    }
    v.gain.push_back(std::move(curves));
  }
  return v;
}

}  // namespace washout::judge
