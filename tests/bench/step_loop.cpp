// Steps a stepper N times over the landing trajectory, for instruction counts:
// tools/instructions_per_step.sh runs it under callgrind at two N and divides the
// difference by the extra steps, so set-up and file reading cancel out.
//
// Usage: step_loop N corrected|listing [K]   (K: 1 for K_β, K_ω nonzero)
//        step_loop N pipeline MACHINE         (BM_Pipeline's frames: the stabilised law
//                                              with its yaw washout on JSBSim's holding
//                                              pattern, through MACHINE's limit stage)

#include <cstdio>
#include <cstdlib>
#include <string>

#include "replay.hpp"

// N frames of the pipeline as BM_Pipeline flies them: engage, fly, park, engage again.
int pipeline_loop(long n, const std::string& machine_name) {
  washout::Machine machine;
  if (!washout::find_builtin_machine(machine_name, machine)) return 2;
  const auto frames =
      washout::replay::load_frames(std::string(WASHOUT_DATA_DIR) + "/jsbsim/holding.jsbsim.csv",
                                   std::nullopt, nullptr, washout::replay::InputFormat::kJsbsim);
  washout::Pipeline<washout::Stepperd> p(
      washout::Stepperd(washout::find_preset("landing-case2-stable")->parameters(1.0 / 120)),
      machine);
  std::size_t i = 0;
  double sum = 0;
  for (long k = 0; k < n; ++k) {
    if (p.state() == washout::MachineState::kParked) {
      (void)p.engage(frames[0].sample);
      i = 1;
    } else if (i < frames.size()) {
      (void)p.step(frames[i++].sample);
      if (i == frames.size()) (void)p.park();
    } else {
      (void)p.idle();
    }
    sum += p.command().actuators[0];
  }
  std::printf("%g\n", sum);
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 3) return 2;
  const long n = std::atol(argv[1]);
  if (std::string(argv[2]) == "pipeline" && argc > 3) return pipeline_loop(n, argv[3]);
  const bool listing = std::string(argv[2]) == "listing";
  const bool nonzero_k = argc > 3 && std::string(argv[3]) == "1";
  const auto frames =
      washout::replay::load_frames(std::string(WASHOUT_DATA_DIR) + "/landing.csv", std::nullopt);
  washout::Parameters p =
      washout::find_preset(nonzero_k ? "landing-case4-T10" : "landing-case2-T10")->parameters();
  p.mode = listing ? washout::Mode::kListing : washout::Mode::kCorrected;
  washout::Stepperd s(p);
  if (s.initialize(frames[0].sample) != washout::Status::kOk) return 1;
  double sum = 0;
  for (long i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i) % frames.size();
    const auto& f = frames[k];
    // Each pass over the trajectory from its start, as a replay does.
    if (k == 0 || s.step(f.sample) != washout::Status::kOk) (void)s.initialize(f.sample);
    sum += s.state().position.x();
  }
  std::printf("%g\n", sum);
  return 0;
}
