#include "motion_system.hpp"

#include <stdexcept>
#include <utility>
#include <washout/hosts.hpp>

#include "machine_file.hpp"
#include "preset_file.hpp"

namespace washout::app {

MotionSystem MotionSystem::quasi_optimum(const Parameters& p, std::optional<Machine> machine) {
  return {p, p, std::move(machine), {}};
}

MotionSystem MotionSystem::classical(const ClassicalParameters& c, Parameters index,
                                     std::optional<Machine> machine) {
  index.h = c.h;  // S integrates over the law's step
  return {c, index, std::move(machine), {}};
}

MotionSystem MotionSystem::playback(PlaybackLaw law, Parameters index,
                                    std::optional<Machine> machine) {
  index.h = law.parameters().h;
  index.g = law.parameters().g;
  return {std::move(law), index, std::move(machine), {}};
}

MotionSystem MotionSystem::of(const Laws& laws, Algorithm algorithm,
                              std::optional<Machine> machine) {
  switch (algorithm) {
    case Algorithm::kClassical: return classical(laws.classical, laws.quasi, std::move(machine));
    case Algorithm::kQuasiOptimum: break;
  }
  return quasi_optimum(laws.quasi, std::move(machine));
}

std::optional<Algorithm> MotionSystem::algorithm() const {
  if (std::holds_alternative<Parameters>(law)) return Algorithm::kQuasiOptimum;
  if (std::holds_alternative<ClassicalParameters>(law)) return Algorithm::kClassical;
  return std::nullopt;
}

Choices expanded(const Choices& c) {
  const std::string file = c.preset_file();
  if (file.empty()) return c;
  Choices out = with_preset_file(c, file);
  out.words.erase("preset_file");
  return out;
}

std::optional<Machine> load_machine(const std::string& name_or_file) {
  if (name_or_file.empty()) return std::nullopt;
  try {
    return machine_file::load(name_or_file);
  } catch (const machine_file::MachineFileError& e) {
    throw OptionError("--machine", e.what());
  }
}

MotionSystem motion_system(const Choices& c, double step, std::optional<Machine> machine) {
  const Choices all = expanded(c);
  const double law_step = hosts::step_of(step, hosts::kRateResolution * step);
  MotionSystem system =
      MotionSystem::of(resolve(all, law_step), all.algorithm(), std::move(machine));
  system.referee = find_referee(all.referee());
  return system;
}

MotionSystem motion_system(const Choices& c, double step) {
  return motion_system(c, step, load_machine(c.machine()));
}

AnyPipeline build_pipeline(const MotionSystem& system) {
  return std::visit(
      [&](const auto& law) -> AnyPipeline {
        using Law = std::decay_t<decltype(law)>;
        if constexpr (std::is_same_v<Law, Parameters>) {
          return lane_pipeline(Stepperd(law), system);
        } else if constexpr (std::is_same_v<Law, ClassicalParameters>) {
          return lane_pipeline(ClassicalStepper(law), system);
        } else {
          return lane_pipeline(law, system);
        }
      },
      system.law);
}

PlatformStage platform_stage(const MotionSystem& system, const PlatformClock& clock) {
  if (!system.machine)
    throw std::invalid_argument("washout: a platform stage needs the machine it drives");
  return PlatformStage(*system.machine, clock, system.h());
}

}  // namespace washout::app
