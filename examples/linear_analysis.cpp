// What filter does a parameter set make?  The linear design case of Section 2.6.2.
//
// Problem (Report Section 2.6.2, eq. 2.102, Fig. 2-20): with K_β = K_ω = 0 and β_A held
// fixed, the translational channel is a second-order high-pass filter from aircraft to
// cab position, r̈_c + A1 ṙ_c + A2 r_c = (1 − A3) r̈_A, whose break frequencies and gain
// move with |β_A|.  The angular adjoint γ adds a residual-tilt loop whose roots say
// whether a sustained acceleration settles into a tilt (corrected sign) or runs away
// (the listing's sign).  This program prints both for a preset and a range of |β_A|, the
// tilt loop again with the stabilising options of docs/errata.md item 24 (a leak on γ with
// τ_γ = T, and with it the attitude's return, τ = 4 s), and a census of the tilt loop's
// stability over every preset on a grid of |β_A|² and |ω_A|², with each option and with
// the γ-gain bound of item 25, and over the stabilised presets.
//
// Usage: linear_analysis [PRESET] [|omega_A| rad/s]

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>
#include <washout/washout.hpp>

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "landing-case2-T10";
  const double omega_A = argc > 2 ? std::atof(argv[2]) : 0.2;
  const auto preset = washout::find_preset(name);
  if (!preset) {
    std::cerr << "linear_analysis: unknown preset '" << name << "'\n";
    return 2;
  }
  const washout::Parameters p = preset->parameters();
  std::printf("%s (Fig. %s): T = %g s, eps = %g, k = %g, d = (%g, %g, %g) ft\n", name.c_str(),
              std::string(preset->figure).c_str(), p.T, p.eps, p.k, p.d_x, p.d_y, p.d_z);
  std::printf(
      "x axis, eq. (2.102) as derived (A1 = eps T^3 bA^2/(3 d^2), A2 = eps T^2 bA^2/(2 d^2), "
      "A3 = eps T^4 bA^2/(8 d^2 bmax^2))\n");
  std::printf("%8s %10s %10s %8s %12s %12s | tilt loop, |omega_A| = %g rad/s: fastest Re(s)\n",
              "|bA|", "A1 1/s", "A2 1/s^2", "1-A3", "|H(0.1)|", "|H(1.0)|", omega_A);
  auto fastest = [](const washout::Parameters& q, double beta_sq, double omega_sq, int axis,
                    washout::Mode m) {
    double r = -1e300;
    for (const auto& s : washout::tilt_loop_roots(q, beta_sq, omega_sq, axis, m))
      r = std::max(r, s.real());
    return r;
  };
  washout::Parameters leak = p, leak_return = p;
  leak.gamma_leak_time = p.T;
  leak_return.gamma_leak_time = p.T;
  leak_return.attitude_return_time = 4.0;
  for (double bA : {1.0, 3.0, 10.0, 20.0}) {
    const washout::LinearCoefficients c = washout::linear_coefficients(p, bA * bA);
    const double corrected = fastest(p, bA * bA, omega_A * omega_A, 0, washout::Mode::kCorrected);
    const double listing = fastest(p, bA * bA, omega_A * omega_A, 0, washout::Mode::kListing);
    std::printf(
        "%8.1f %10.4g %10.4g %8.4f %12.4g %12.4g | corrected %+.4f, listing %+.4f; leak T %+.4f, "
        "leak T + return 4 s %+.4f\n",
        bA, c.A1.x(), c.A2.x(), 1.0 - c.A3.x(),
        std::abs(washout::translational_response(c, 0, 0.1)),
        std::abs(washout::translational_response(c, 0, 1.0)), corrected, listing,
        fastest(leak, bA * bA, omega_A * omega_A, 0, washout::Mode::kCorrected),
        fastest(leak_return, bA * bA, omega_A * omega_A, 0, washout::Mode::kCorrected));
  }
  // Census: every preset, |β_A|² in {0.01, 1, 9, 100, 900}, |ω_A|² in {1e-4, 0.01, 0.04, 0.25, 1},
  // both horizontal axes; how many points have a root with Re(s) >= 0.
  std::printf("tilt-loop census over the %zu presets (corrected mode):\n",
              washout::kPresets.size());
  // How many points of the grid have a root with Re(s) >= 0, for parameter sets `sets`.
  auto census = [&](const std::vector<washout::Parameters>& sets) {
    int unstable = 0, total = 0;
    for (const washout::Parameters& q : sets) {
      for (double beta_sq : {0.01, 1.0, 9.0, 100.0, 900.0}) {
        for (double omega_sq : {1e-4, 0.01, 0.04, 0.25, 1.0}) {
          for (int axis : {0, 1}) {
            ++total;
            unstable += fastest(q, beta_sq, omega_sq, axis, washout::Mode::kCorrected) >= 0 ? 1 : 0;
          }
        }
      }
    }
    return std::pair{unstable, total};
  };
  struct Option {
    const char* label;
    double leak_T, return_s, gain_fraction;
  };
  for (const Option& o :
       {Option{"leak off, return off", 0, 0, 0}, Option{"leak tau = T, return off", 1, 0, 0},
        Option{"leak tau = T, return 4 s", 1, 4, 0}, Option{"leak tau = T, return 2 s", 1, 2, 0},
        Option{"leak tau = T, return 4 s, gamma gain <= 1/2 of its limit", 1, 4, 0.5}}) {
    std::vector<washout::Parameters> sets;
    for (const washout::Preset& pr : washout::kPresets) {
      washout::Parameters q = pr.parameters();
      q.gamma_leak_time = o.leak_T * q.T;
      q.attitude_return_time = o.return_s;
      q.tilt_gain_fraction = o.gain_fraction;
      sets.push_back(q);
    }
    const auto [unstable, total] = census(sets);
    std::printf("  %s: %d of %d points unstable\n", o.label, unstable, total);
  }
  std::vector<washout::Parameters> stable;
  for (const washout::Preset& pr : washout::kStablePresets) stable.push_back(pr.parameters());
  const auto [unstable, total] = census(stable);
  std::printf("  the %zu stabilised presets (*-stable): %d of %d points unstable\n", stable.size(),
              unstable, total);
  return 0;
}
