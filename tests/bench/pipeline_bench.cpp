// Benchmarks of the whole pipeline per frame (washout, yaw washout, fades, machine and
// limit stage) on a real flight, its worst frames, and a decay to rest through the
// subnormal numbers.
//
//   BM_Pipeline/M          mean time per frame of JSBSim's holding pattern (79 200
//                          frames at 120 Hz, every heading), M: 0 report-gantry,
//                          1 hexapod-generic
//   BM_PipelineLaw         the law alone on the same frames (its share of BM_Pipeline)
//   BM_PipelineFrames/M    10⁶ frames of the same flight, each timed on its own:
//                          counters p50, p99, p99.99 and max (ns, including one clock read)
//   BM_PipelineDecay/M     10⁶ frames of level flight at rest after a manoeuvre: the
//                          filters decay toward 0 through the subnormals; counters give
//                          the mean of each tenth and how many frames had a subnormal
//                          number in the state the pipeline carries

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>
#include <washout/washout.hpp>

#include "replay.hpp"

namespace {

using namespace washout;

const std::vector<replay::Frame>& holding() {
  static const std::vector<replay::Frame> frames =
      replay::load_frames(std::string(WASHOUT_DATA_DIR) + "/jsbsim/holding.jsbsim.csv",
                          std::nullopt, nullptr, washout::replay::InputFormat::kJsbsim);
  return frames;
}

Machine machine(int64_t index) {
  return index ? hexapod_generic() : report_gantry();
}

// The quasi-optimum law the judge runs on JSBSim's flights: stabilised, with the yaw
// washout, at the flight's 120 Hz.
Pipeline<Stepperd> pipeline(int64_t machine_index) {
  return Pipeline<Stepperd>(Stepperd(find_preset("landing-case2-stable")->parameters(1.0 / 120)),
                            machine(machine_index));
}

// The flight over and over, as a machine would fly it: engage on the first frame, fly it,
// park (idle frames) and engage again.  Calls `frame` around every frame's work.
template <class Timer>
void fly(Pipeline<Stepperd>& p, std::size_t& i, Timer&& time_frame) {
  const auto& frames = holding();
  if (p.state() == MachineState::kParked) {
    time_frame([&] { return p.engage(frames[0].sample); });
    i = 1;
  } else if (i < frames.size()) {
    time_frame([&] { return p.step(frames[i++].sample); });
    if (i == frames.size()) (void)p.park();
  } else {
    time_frame([&] { return p.idle(); });
  }
}

void BM_Pipeline(benchmark::State& st) {
  Pipeline<Stepperd> p = pipeline(st.range(0));
  std::size_t i = 0;
  for (auto _ : st) {
    fly(p, i, [](auto&& f) { benchmark::DoNotOptimize(f()); });
    benchmark::DoNotOptimize(p.command());
  }
  st.SetLabel(p.machine()->name + ", JSBSim holding, 120 Hz");
}
BENCHMARK(BM_Pipeline)->Arg(0)->Arg(1);

// The law alone (the quasi-optimum step with its yaw washout) on the same frames: what
// of BM_Pipeline's frame is the law's, the rest being the fades, the machine's limit
// stage and the sent motion's differences.
void BM_PipelineLaw(benchmark::State& st) {
  const auto& frames = holding();
  Stepperd law(find_preset("landing-case2-stable")->parameters(1.0 / 120));
  (void)law.initialize(frames[0].sample);
  std::size_t i = 1;
  for (auto _ : st) {
    if (i == frames.size()) {
      (void)law.initialize(frames[0].sample);
      i = 1;
    }
    benchmark::DoNotOptimize(law.step(frames[i++].sample));
  }
  st.SetLabel("the law alone, JSBSim holding, 120 Hz");
}
BENCHMARK(BM_PipelineLaw);

// Quantiles of n per-frame times, in ns, as counters.
void report_quantiles(benchmark::State& st, std::vector<double>& ns) {
  std::sort(ns.begin(), ns.end());
  auto q = [&](double f) {
    return ns[static_cast<std::size_t>(f * static_cast<double>(ns.size() - 1))];
  };
  st.counters["p50_ns"] = q(0.5);
  st.counters["p99_ns"] = q(0.99);
  st.counters["p99.99_ns"] = q(0.9999);
  st.counters["max_ns"] = ns.back();
}

constexpr std::size_t kFrames = 1000000;

void BM_PipelineFrames(benchmark::State& st) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> ns(kFrames);
  for (auto _ : st) {
    Pipeline<Stepperd> p = pipeline(st.range(0));
    std::size_t i = 0;
    for (std::size_t k = 0; k < kFrames; ++k) {
      fly(p, i, [&](auto&& f) {
        const auto t0 = Clock::now();
        benchmark::DoNotOptimize(f());
        ns[k] = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
      });
    }
  }
  report_quantiles(st, ns);
  st.SetLabel(std::string(st.range(0) ? "hexapod-generic" : "report-gantry") +
              ", 10^6 frames of JSBSim holding");
}
BENCHMARK(BM_PipelineFrames)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

// Whether any number the pipeline carries from step to step (the law's state, the pose
// and actuators sent, the sent motion) is subnormal.
bool subnormal_state(const Pipeline<Stepperd>& p) {
  const auto& c = p.law().output().cab;
  const Command& k = p.command();
  for (const auto& v : {c.position, c.velocity, c.attitude.vector(), c.gamma, k.velocity, k.accel,
                        k.gimbal_rates, k.cab_sensed.omega})
    for (double x : v)
      if (std::fpclassify(x) == FP_SUBNORMAL) return true;
  for (const Vector6d& v : {k.head.vector(), k.reference.vector(), k.actuators})
    for (double x : v)
      if (std::fpclassify(x) == FP_SUBNORMAL) return true;
  return false;
}

void BM_PipelineDecay(benchmark::State& st) {
  using Clock = std::chrono::steady_clock;
  const auto& frames = holding();
  // Rest: level, wings level, 1 g, no rotation, on the heading the flight ended with.
  AircraftSampled rest = frames.back().sample;
  rest.attitude.phi = rest.attitude.theta = 0;
  rest.accel.setZero();
  rest.omega.setZero();
  std::vector<double> tenth(10, 0.0);
  std::size_t subnormal_frames = 0;
  for (auto _ : st) {
    Pipeline<Stepperd> p = pipeline(st.range(0));
    (void)p.engage(frames[0].sample);
    for (std::size_t i = 1; i < 12000; ++i) (void)p.step(frames[i].sample);  // 100 s of flight
    std::fill(tenth.begin(), tenth.end(), 0.0);
    subnormal_frames = 0;
    for (std::size_t k = 0; k < kFrames; ++k) {
      const auto t0 = Clock::now();
      benchmark::DoNotOptimize(p.step(rest));
      tenth[k / (kFrames / 10)] +=
          std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
      subnormal_frames += subnormal_state(p);
    }
  }
  for (std::size_t j = 0; j < 10; ++j)
    st.counters["tenth" + std::to_string(j) + "_ns"] = tenth[j] / (kFrames / 10);
  st.counters["subnormal_frames"] = static_cast<double>(subnormal_frames);
  st.SetLabel(std::string(st.range(0) ? "hexapod-generic" : "report-gantry") +
              ", 10^6 frames at rest after 100 s of holding");
}
BENCHMARK(BM_PipelineDecay)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
