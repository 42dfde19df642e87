// The judge's analysis (src/judges/judge_report): its medians, geometric means, Kendall τs
// and the best contestants on small hand-built tables whose answers are worked out by
// hand here, and the markdown of a two-row table, character for character.

#include "judge_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace washout::judge {
namespace {

TEST(JudgeReport, MedianIsTheMiddleOrTheMeanOfTheTwoMiddle) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({7}), 7);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(JudgeReport, GeometricMeanIsTheRootOfTheProduct) {
  EXPECT_NEAR(geometric_mean({2, 8}), 4, 1e-12);       // √16
  EXPECT_NEAR(geometric_mean({0.5, 2, 1}), 1, 1e-12);  // ∛1
  EXPECT_NEAR(geometric_mean({1, 3, 9}), 3, 1e-12);    // ∛27
  EXPECT_NEAR(geometric_mean({0.25, 0.25}), 0.25, 1e-12);
}

// Three contestants (outer) on two cases (inner).  Under the referee as it is, the
// geometric means are 1, 2, 4: the order 0 < 1 < 2.  Under the other, they are
// √(1·4) = 2, √(2·1) = √2 and √(8·8) = 8: the order 1 < 0 < 2, one discordant pair of
// three, τ = (2 − 1)/3.  Within case 0, (1, 2, 8) against (1, 2, 4): τ = 1; within case 1,
// (4, 1, 8) against (1, 2, 4): the pair (0, 1) discordant, τ = 1/3; their median is 2/3.
TEST(JudgeReport, SensitivityRowOfAHandBuiltTable) {
  const std::vector<std::vector<double>> base = {{1, 1}, {2, 2}, {4, 4}};
  const std::vector<std::vector<double>> other = {{1, 4}, {2, 1}, {8, 8}};
  const SensitivityRow as_is = sensitivity_row("as is", base, base);
  ASSERT_EQ(as_is.geometric.size(), 3U);
  EXPECT_NEAR(as_is.geometric[0], 1, 1e-12);
  EXPECT_NEAR(as_is.geometric[1], 2, 1e-12);
  EXPECT_NEAR(as_is.geometric[2], 4, 1e-12);
  EXPECT_EQ(as_is.tau_ranking, 1);
  EXPECT_EQ(as_is.median_tau, 1);

  SensitivityRow row = sensitivity_row("other", other, base);
  EXPECT_EQ(row.referee, "other");
  ASSERT_EQ(row.geometric.size(), 3U);
  EXPECT_NEAR(row.geometric[0], 2, 1e-12);
  EXPECT_NEAR(row.geometric[1], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(row.geometric[2], 8, 1e-12);
  EXPECT_NEAR(row.tau_ranking, 1.0 / 3, 1e-12);
  EXPECT_NEAR(row.median_tau, 2.0 / 3, 1e-12);

  std::ostringstream md;
  row.optimum = 0.25;
  row.optimum_not_best = 2;
  write_sensitivity_markdown(md, {as_is, row});
  EXPECT_EQ(md.str(),
            "| referee | report row | stabilised row | tuned quasi-optimum | classical | tuned "
            "classical | τ of the ranking | median τ within a case | optimum | cases where a "
            "washout or no motion beats the optimum |\n"
            "|---|---|---|---|---|---|---|---|---|---|\n"
            "| as is | 1.000 | 2.000 | 4.000 | 1.00 | 1.00 | 0.000 | 0 |\n"
            "| other | 2.000 | 1.414 | 8.000 | 0.33 | 0.67 | 0.250 | 2 |\n"
            "\nConsensus of the 2 referees on the best washout: none (the referees disagree).\n");
  // The lowest column under both (as is: report row; other: stabilised row) would agree
  // if the other referee's report row were lowest too.
  EXPECT_EQ(consensus_best({as_is, row}), 3u);
  SensitivityRow agreeing = row;
  agreeing.geometric[0] = 1.0;
  EXPECT_EQ(consensus_best({as_is, agreeing}), 0u);
}

Score score(const char* name, double E, std::optional<double> normalised) {
  Score s;
  s.name = name;
  s.E = E;
  s.normalised = normalised;
  return s;
}

// Two verdicts, E_fixed 2 and 1.  E/E_fixed per column: (0.5, 2), (1, 0.5), (2, 1),
// (0.5, 1), (0.5, 1): geometric means 1, √½, √2, √½, √½.  The normalised scores: (0.5,
// 0.7), (1, 0.1), none, (0.2, 0.4), (0.4, 0.6): medians 0.6, 0.55, NaN, 0.3, 0.5.
std::vector<Verdict> two_verdicts() {
  Verdict a;
  a.flight = "tracking.csv";
  a.machine = "report-gantry";
  a.E_fixed = 2;
  a.E_opt = 0.25;
  a.optimum.seconds = 12.4;
  a.optimum.stop = "ftol";
  a.optimum.gradient_norm = 3.2e-5;
  a.scores = {score("a", 1, 0.5), score("b", 2, 1), score("c", 4, std::nullopt), score("d", 1, 0.2),
              score("e", 1, 0.4)};
  Verdict b = a;
  b.flight = "landing.csv";
  b.E_fixed = 1;
  b.E_opt = 0.125;
  b.optimum.start = "report row";
  b.scores = {score("a", 2, 0.7), score("b", 0.5, 0.1), score("c", 1, std::nullopt),
              score("d", 1, 0.4), score("e", 1, 0.6)};
  return {a, b};
}

TEST(JudgeReport, SummaryAndBestOfAHandBuiltTable) {
  const TableSummary s = summarise(two_verdicts());
  const double root_half = std::sqrt(0.5);
  const double geometric[] = {1, root_half, std::sqrt(2.0), root_half, root_half};
  const double medians[] = {0.6, 0.55, NAN, 0.3, 0.5};
  for (std::size_t k = 0; k < kColumns.size(); ++k) {
    EXPECT_NEAR(s.geometric[k], geometric[k], 1e-12) << kColumns[k];
    if (std::isnan(medians[k]))
      EXPECT_TRUE(std::isnan(s.median_score[k])) << kColumns[k];
    else
      EXPECT_NEAR(s.median_score[k], medians[k], 1e-12) << kColumns[k];
  }
  // The quasi-optimum's least is its second column; the classical's two are equal: the
  // first of them.
  const Best best = best_contestants(s);
  EXPECT_EQ(best.quasi_optimum, 1U);
  EXPECT_EQ(best.classical, 3U);
}

// The two tuned files per machine: the hand-built table's columns c and e (named as the
// judge names them), E/E_fixed (2, 1) and (0.5, 1): geometric means √2 and √½; the
// verdict the lower one's unless the spread covers the difference (√2 − √½ ≈ 0.707); a
// tuned file's spread the largest start minus the smallest.
TEST(JudgeReport, TunedFilesTieInsideTheTunersSpread) {
  std::vector<Verdict> v = two_verdicts();
  for (Verdict& x : v) {
    x.scores[2].name = "tuned quasi-optimum";
    x.scores[4].name = "tuned classical";
  }
  for (double spread : {0.5, 0.8}) {
    const std::vector<TunedComparison> rows =
        compare_tuned(v, [&](const std::string&) { return spread; });
    ASSERT_EQ(rows.size(), 1U);
    EXPECT_EQ(rows[0].machine, "report-gantry");
    EXPECT_NEAR(rows[0].quasi_optimum, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(rows[0].classical, std::sqrt(0.5), 1e-12);
    EXPECT_STREQ(rows[0].verdict(), spread < 0.7 ? "tuned classical" : "a tie");
  }
  const std::string path = ::testing::TempDir() + "/tuned.json";
  std::ofstream(path) << R"({"algorithm": "classical", "preset": "landing-case2-stable",
    "parameters": {}, "tuned": {"starts": [0.9, 12.7, 0.85, 0.9]}})";
  EXPECT_NEAR(start_spread(path), 0.05, 1e-12);  // the next best's margin; not 12.7's
}

TEST(JudgeReport, SummaryRefusesAVerdictWithoutAScorePerColumn) {
  std::vector<Verdict> v = two_verdicts();
  v[1].scores.pop_back();
  EXPECT_THROW((void)summarise(v), std::invalid_argument);
}

TEST(JudgeReport, MarkdownOfATwoRowTable) {
  const std::vector<Verdict> v = two_verdicts();
  std::ostringstream md;
  write_table_markdown(md, v, summarise(v), 2000);
  EXPECT_EQ(md.str(),
            "| flight | machine | E_fixed | E_opt, best found in 2000 evaluations a round "
            "(optimiser time; stop; max gradient; from) | report row | stabilised row | tuned "
            "quasi-optimum | classical | tuned classical |\n"
            "|---|---|---|---|---|---|---|---|---|\n"
            "| tracking.csv | report-gantry | 2.000 | 0.250 (12 s; ftol; 3.2e-05; neutral) | "
            "0.50 (1.000) | 1.00 (2.000) | – (4.000) | 0.20 (1.000) | 0.40 (1.000) |\n"
            "| landing.csv | report-gantry | 1.000 | 0.125 (12 s; ftol; 3.2e-05; report row) | "
            "0.70 (2.000) | 0.10 (0.500) | – (1.000) | 0.40 (1.000) | 0.60 (1.000) |\n"
            "| **median normalised score** | | | | **0.60** | **0.55** | **nan** | **0.30** | "
            "**0.50** |\n"
            "| **geometric mean of E/E_fixed** | | | | **1.000** | **0.707** | **1.414** | "
            "**0.707** | **0.707** |\n");
}

}  // namespace
}  // namespace washout::judge
