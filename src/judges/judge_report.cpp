#include "judge_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <washout/machine.hpp>

#include "parallel.hpp"
#include "preset_file.hpp"

namespace washout::judge {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double geometric_mean(const std::vector<double>& ratios) {
  double sum = 0;
  for (double r : ratios) sum += std::log(r);
  return std::exp(sum / static_cast<double>(ratios.size()));
}

TableSummary summarise(const std::vector<Verdict>& verdicts) {
  std::array<std::vector<double>, kColumns.size()> scores, ratios;
  for (const Verdict& v : verdicts) {
    if (v.scores.size() != kColumns.size())
      throw std::invalid_argument("summarise: " + v.flight + " on " + v.machine + " has " +
                                  std::to_string(v.scores.size()) + " scores, not one a column");
    for (std::size_t k = 0; k < v.scores.size(); ++k) {
      const Score& sc = v.scores[k];
      if (sc.normalised) scores[k].push_back(*sc.normalised);
      ratios[k].push_back(ratio(sc.E, v.E_fixed));
    }
  }
  TableSummary s;
  for (std::size_t k = 0; k < kColumns.size(); ++k) {
    s.median_score[k] = median(scores[k]);
    s.geometric[k] = geometric_mean(ratios[k]);
  }
  return s;
}

double start_spread(const std::string& preset_file) {
  const nlohmann::json tuned = nlohmann::json::parse(app::read_preset_file(preset_file).tuned_json);
  if (!tuned.contains("starts") || tuned.at("starts").size() < 2) return 0.0;
  std::vector<double> s = tuned.at("starts").get<std::vector<double>>();
  std::partial_sort(s.begin(), s.begin() + 2, s.end());
  return s[1] - s[0];
}

std::vector<TunedComparison> compare_tuned(
    const std::vector<Verdict>& verdicts, const std::function<double(const std::string&)>& spread) {
  std::vector<TunedComparison> rows;
  for (const Verdict& v : verdicts) {
    if (std::none_of(rows.begin(), rows.end(),
                     [&](const TunedComparison& r) { return r.machine == v.machine; }))
      rows.push_back({v.machine, 0, 0, spread(v.machine)});
  }
  for (TunedComparison& row : rows) {
    std::vector<double> quasi, classical;
    for (const Verdict& v : verdicts) {
      if (v.machine != row.machine) continue;
      for (const Score& sc : v.scores) {
        if (sc.name == "tuned quasi-optimum") quasi.push_back(ratio(sc.E, v.E_fixed));
        if (sc.name == "tuned classical") classical.push_back(ratio(sc.E, v.E_fixed));
      }
    }
    row.quasi_optimum = geometric_mean(quasi);
    row.classical = geometric_mean(classical);
  }
  return rows;
}

void write_tuned_markdown(std::ostream& os, const std::vector<TunedComparison>& rows) {
  os << "\n| machine | tuned quasi-optimum | tuned classical | the tuner's start-to-start "
        "spread | better |\n|---|---|---|---|---|\n";
  for (const TunedComparison& r : rows) {
    char line[160];
    std::snprintf(line, sizeof line, "| %s | %.3f | %.3f | %.3f | %s |\n", r.machine.c_str(),
                  r.quasi_optimum, r.classical, r.spread, r.verdict());
    os << line;
  }
}

Best best_contestants(const TableSummary& summary) {
  auto best_of = [&](std::size_t from, std::size_t to) {
    std::size_t best = from;
    for (std::size_t k = from; k < to; ++k)
      if (summary.geometric[k] < summary.geometric[best]) best = k;
    return best;
  };
  return {best_of(0, kQuasiOptimumColumns), best_of(kQuasiOptimumColumns, kColumns.size())};
}

void write_table_markdown(std::ostream& os, const std::vector<Verdict>& verdicts,
                          const TableSummary& summary, int evaluations) {
  os << "| flight | machine | E_fixed | E_opt, best found in " << evaluations
     << " evaluations a round (optimiser time; stop; max gradient; from) |";
  for (const char* c : kColumns) os << ' ' << c << " |";
  os << "\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Verdict& v : verdicts) {
    char head[320];
    std::snprintf(head, sizeof head, "| %s | %s | %.3f | %.3f (%.0f s; %s; %.1e; %s) |",
                  v.flight.c_str(), v.machine.c_str(), v.E_fixed, v.E_opt, v.optimum.seconds,
                  v.optimum.stop.c_str(), v.optimum.gradient_norm, v.optimum.start.c_str());
    os << head;
    for (const Score& sc : v.scores) {
      char cell[96];
      if (sc.normalised)
        std::snprintf(cell, sizeof cell, " %.2f (%.3f) |", *sc.normalised, sc.E);
      else
        std::snprintf(cell, sizeof cell, " – (%.3f) |", sc.E);
      os << cell;
    }
    os << '\n';
  }
  os << "| **median normalised score** | | | |";
  for (double m : summary.median_score) {
    char cell[48];
    std::snprintf(cell, sizeof cell, " **%.2f** |", m);
    os << cell;
  }
  os << "\n| **geometric mean of E/E_fixed** | | | |";
  for (double g : summary.geometric) {
    char cell[48];
    std::snprintf(cell, sizeof cell, " **%.3f** |", g);
    os << cell;
  }
  os << '\n';
}

void write_table_csv(std::ostream& os, const std::vector<Verdict>& verdicts) {
  os << "flight,machine,washout,E,E_fixed,E_opt,normalised_score,false_cues,"
        "missing_cues,scaled_cues,limited_fraction,peak_excursion\n";
  for (const Verdict& v : verdicts) {
    const PerceivedError& po = v.optimum_perceived;
    os << v.flight << ',' << v.machine << ",optimum," << v.E_opt << ',' << v.E_fixed << ','
       << v.E_opt << ",0," << po.false_cues << ',' << po.missing_cues << ',' << po.scaled_cues
       << ',' << v.optimum_limited_fraction << ',' << v.optimum_peak_excursion << '\n';
    for (const Score& sc : v.scores) {
      os << v.flight << ',' << v.machine << ",\"" << sc.name << "\"," << sc.E << ',' << v.E_fixed
         << ',' << v.E_opt << ',';
      if (sc.normalised) os << *sc.normalised;
      os << ',' << sc.perceived.false_cues << ',' << sc.perceived.missing_cues << ','
         << sc.perceived.scaled_cues << ',' << sc.limited_fraction << ',' << sc.peak_excursion
         << '\n';
    }
  }
}

void write_channels_csv(std::ostream& os, const std::vector<Verdict>& verdicts) {
  os << "flight,machine,washout,channel,rms,peak,false_cues,missing_cues,"
        "scaled_cues,false_rows\n";
  auto rows = [&](const Verdict& v, const std::string& who, const PerceivedError& e) {
    for (std::size_t i = 0; i < 6; ++i) {
      const ChannelError& c = e.channels[i];
      os << v.flight << ',' << v.machine << ",\"" << who << "\"," << PerceivedError::kChannels[i]
         << ',' << c.rms << ',' << c.peak << ',' << c.rms_false << ',' << c.rms_missing << ','
         << c.rms_scaled << ',' << c.false_rows << '\n';
    }
  };
  for (const Verdict& v : verdicts) {
    rows(v, "optimum", v.optimum_perceived);
    for (const Score& sc : v.scores) rows(v, sc.name, sc.perceived);
  }
}

SensitivityRow sensitivity_row(const std::string& referee,
                               const std::vector<std::vector<double>>& ratios,
                               const std::vector<std::vector<double>>& base) {
  SensitivityRow row{referee, {}, 0, 0};
  std::vector<double> geometric_base;
  for (std::size_t k = 0; k < ratios.size(); ++k) {
    row.geometric.push_back(geometric_mean(ratios[k]));
    geometric_base.push_back(geometric_mean(base[k]));
  }
  std::vector<double> taus;
  for (std::size_t i = 0; i < ratios[0].size(); ++i) {
    std::vector<double> a, b;
    for (std::size_t k = 0; k < ratios.size(); ++k) {
      a.push_back(ratios[k][i]);
      b.push_back(base[k][i]);
    }
    taus.push_back(kendall_tau(a, b));
  }
  row.tau_ranking = kendall_tau(row.geometric, geometric_base);
  row.median_tau = median(taus);
  return row;
}

std::vector<SensitivityRow> sensitivity(const std::vector<Verdict>& verdicts) {
  std::vector<SensitivityRow> rows;
  if (verdicts.empty()) return rows;
  // ratios[r][c][case], c = 0 the optimum: the table's layout, per referee.
  const std::size_t referees = verdicts.front().referees.size();
  const std::size_t columns = verdicts.front().ratios.front().size();
  std::vector<std::vector<std::vector<double>>> ratios(referees,
                                                       std::vector<std::vector<double>>(columns));
  for (const Verdict& v : verdicts)
    for (std::size_t r = 0; r < referees; ++r)
      for (std::size_t c = 0; c < columns; ++c) ratios[r][c].push_back(v.ratios[r][c]);
  auto washouts = [](std::vector<std::vector<double>> by_column) {
    by_column.erase(by_column.begin());
    return by_column;
  };
  const std::vector<std::vector<double>> base = washouts(ratios[0]);
  for (std::size_t r = 0; r < referees; ++r) {
    SensitivityRow row = sensitivity_row(verdicts.front().referees[r], washouts(ratios[r]), base);
    row.optimum = geometric_mean(ratios[r][0]);
    for (std::size_t k = 0; k < verdicts.size(); ++k) {
      double best_washout = 1.0;  // no motion
      for (std::size_t c = 1; c < columns; ++c)
        best_washout = std::min(best_washout, ratios[r][c][k]);
      row.optimum_not_best += ratios[r][0][k] > best_washout ? 1 : 0;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

void write_sensitivity_markdown(std::ostream& os, const std::vector<SensitivityRow>& rows) {
  os << "| referee |";
  for (const char* c : kColumns) os << ' ' << c << " |";
  os << " τ of the ranking | median τ within a case | optimum | cases where a washout or no "
        "motion beats the optimum |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SensitivityRow& row : rows) {
    os << "| " << row.referee << " |";
    for (double g : row.geometric) {
      char cell[32];
      std::snprintf(cell, sizeof cell, " %.3f |", g);
      os << cell;
    }
    char tail[64];
    std::snprintf(tail, sizeof tail, " %.2f | %.2f | %.3f | %d |\n", row.tau_ranking,
                  row.median_tau, row.optimum, row.optimum_not_best);
    os << tail;
  }
  // The verdict every referee gives, or none: the column best under each.
  const std::size_t best = consensus_best(rows);
  os << "\nConsensus of the " << rows.size() << " referees on the best washout: "
     << (best < rows.front().geometric.size() ? kColumns[best] : "none (the referees disagree)")
     << ".\n";
}

std::size_t consensus_best(const std::vector<SensitivityRow>& rows) {
  std::size_t agreed = SIZE_MAX;
  for (const SensitivityRow& row : rows) {
    const auto lowest = static_cast<std::size_t>(
        std::min_element(row.geometric.begin(), row.geometric.end()) - row.geometric.begin());
    if (agreed == SIZE_MAX) agreed = lowest;
    if (lowest != agreed) return row.geometric.size();
  }
  return agreed;
}

void write_gain_csv(std::ostream& os, const std::vector<Verdict>& verdicts) {
  os << "flight,machine,washout,referee,s,ratio\n";
  for (const Verdict& v : verdicts)
    for (std::size_t r = 0; r < v.gain.size(); ++r)
      for (std::size_t c = 0; c < v.gain[r].size(); ++c)
        for (std::size_t k = 0; k < kGainScales.size(); ++k)
          os << v.flight << ',' << v.machine << ",\"" << kColumns[c] << "\"," << v.referees[r]
             << ',' << kGainScales[k] << ',' << v.gain[r][c][k] << '\n';
}

void write_gain_markdown(std::ostream& os, const std::vector<Verdict>& verdicts) {
  if (verdicts.empty()) return;
  os << "| referee | washout |";
  for (double s : kGainScales) os << " s = " << s << " |";
  os << " best s |\n|---|---|";
  for (std::size_t k = 0; k <= kGainScales.size(); ++k) os << "---|";
  os << '\n';
  const Verdict& first = verdicts.front();
  for (std::size_t r = 0; r < first.gain.size(); ++r) {
    for (std::size_t c = 0; c < first.gain[r].size(); ++c) {
      os << "| " << first.referees[r] << " | " << kColumns[c] << " |";
      std::size_t best = 0;
      std::vector<double> means;
      for (std::size_t k = 0; k < kGainScales.size(); ++k) {
        std::vector<double> at;
        for (const Verdict& v : verdicts) at.push_back(v.gain[r][c][k]);
        means.push_back(geometric_mean(at));
        if (means[k] < means[best]) best = k;
        char cell[32];
        std::snprintf(cell, sizeof cell, " %.3f |", means[k]);
        os << cell;
      }
      os << ' ' << kGainScales[best] << " |\n";
    }
  }
}

std::vector<SinacoriRow> sinacori_table(const std::string& data_dir, unsigned threads) {
  constexpr double h = 0.01;
  const std::vector<Machine> machines = judged_machines();
  std::vector<std::vector<Contestant>> cs;
  for (const Machine& m : machines) cs.push_back(contestants("landing-case2-T2", data_dir, m));
  const std::size_t per = kColumns.size();
  std::vector<SinacoriRow> rows(machines.size() * per);
  app::parallel_for(rows.size(), threads, [&](std::size_t i) {
    const Machine& m = machines[i / per];
    const Contestant& c = cs[i / per][i % per];
    rows[i].machine = m.name;
    rows[i].washout = kColumns[i % per];
    rows[i].points = replay::sinacori([&] { return session(c, h, m); }, m, h, Parameters{}.g);
  });
  return rows;
}

void write_sinacori_csv(std::ostream& os, const std::vector<SinacoriRow>& rows) {
  os << "machine,washout,axis,gain,phase_deg,region\n";
  for (const SinacoriRow& r : rows)
    for (const replay::SinacoriPoint& p : r.points)
      os << r.machine << ",\"" << r.washout << "\"," << p.axis << ',' << p.gain << ','
         << p.phase_deg << ',' << p.region << '\n';
}

void write_sinacori_markdown(std::ostream& os, const std::vector<SinacoriRow>& rows) {
  os << "\nSinacori–Schroeder at 1 rad/s (gain, phase distortion; region), the JSBSim flights' "
        "washouts:\n\n| machine | washout |";
  for (const replay::SinacoriPoint& p : rows.at(0).points) os << ' ' << p.axis << " |";
  os << "\n|---|---|---|---|---|---|---|---|\n";
  for (const SinacoriRow& r : rows) {
    os << "| " << r.machine << " | " << r.washout << " |";
    for (const replay::SinacoriPoint& p : r.points) {
      char cell[64];
      std::snprintf(cell, sizeof cell, " %.2f, %.0f°; %s |", p.gain, p.phase_deg, p.region.c_str());
      os << cell;
    }
    os << '\n';
  }
}

void write_perceived_csv(std::ostream& os, const Verdict& verdict, double h, const Best& best) {
  os << "t";
  for (const char* who :
       {"aircraft", "optimum", kColumns[best.quasi_optimum], kColumns[best.classical]})
    for (const char* ch : PerceivedError::kChannels) os << ',' << who << ':' << ch;
  os << '\n';
  const auto& rows = verdict.perceived;
  for (std::size_t k = 0; k < rows[0].size(); ++k) {
    os << static_cast<double>(k) * h;
    for (double x : rows[0][k].aircraft) os << ',' << x;
    for (const auto* r :
         {&rows[0][k], &rows[1 + best.quasi_optimum][k], &rows[1 + best.classical][k]})
      for (double x : r->cab) os << ',' << x;
    os << '\n';
  }
}

}  // namespace washout::judge
