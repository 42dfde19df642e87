#pragma once
/// @file motion_system.hpp
/// The motion system, whole: the law with its parameters, the index S's weights, the machine
/// (its limits, park pose, actuator lag), the referee that judges what it sends; built by one
/// call (`motion_system`) from what a user chose (the parameter table's choices, a preset by
/// name or file, a machine by name or file), and the one builder of what runs it: the law's
/// pipeline (`build_pipeline`, `lane_pipeline`) and the platform side (`platform_stage`).
/// Every front end (the CLI, the live bridge, the judges, the C, Fortran and Python
/// interfaces, a C++ host) takes its motion system from here; nothing else constructs a
/// pipeline or a platform stage (tests/one_builder.sh).

#include <optional>
#include <string>
#include <variant>
#include <washout/classical.hpp>
#include <washout/machine.hpp>
#include <washout/parameters.hpp>
#include <washout/pipeline.hpp>
#include <washout/platform.hpp>
#include <washout/playback.hpp>
#include <washout/stepper.hpp>
#include <washout/vestibular.hpp>

#include "parameter_table.hpp"
#include "referees.hpp"

namespace washout::app {

/// One motion system: the law with its parameters (the quasi-optimum, the classical
/// washout, or a schedule of poses played: the offline optimum; the heading stage and
/// gravity are the law's), the index S's weights and d kept apart from the law's (so that S
/// is comparable whatever the law), the machine or none (none: the law's command, unlimited,
/// as in the report), and the referee.
struct MotionSystem {
  std::variant<Parameters, ClassicalParameters, PlaybackLaw> law;
  Parameters index;  ///< its h and g are the law's
  std::optional<Machine> machine;
  RefereeChoice referee;

  /// The quasi-optimum with p, its own index.
  [[nodiscard]] static MotionSystem quasi_optimum(const Parameters& p,
                                                  std::optional<Machine> machine = std::nullopt);
  [[nodiscard]] static MotionSystem classical(const ClassicalParameters& c, Parameters index,
                                              std::optional<Machine> machine = std::nullopt);
  [[nodiscard]] static MotionSystem playback(PlaybackLaw law, Parameters index,
                                             std::optional<Machine> machine = std::nullopt);
  /// The law `algorithm` names of resolved laws (the classical's index is laws.quasi).
  [[nodiscard]] static MotionSystem of(const Laws& laws, Algorithm algorithm,
                                       std::optional<Machine> machine = std::nullopt);
  /// Which law runs (a playback is none of the table's).
  [[nodiscard]] std::optional<Algorithm> algorithm() const;
  /// The law's step, s.
  [[nodiscard]] double h() const { return index.h; }
};

/// The one call every front end makes: the choices' preset file (if any) applied under them
/// (app::with_preset_file), the laws resolved at the host's `step` (app::resolve; a step
/// within hosts::kRateResolution of a whole rate's period at that period), the algorithm chosen
/// (or the file's), on the machine chosen (a built-in name or a machine file; none:
/// unlimited).  Throws OptionError naming the option at fault (--machine for a machine file).
[[nodiscard]] MotionSystem motion_system(const Choices& c, double step);
/// The same on a machine already loaded (the judges' and tuner's machines); the choices'
/// own machine, if any, is not read.
[[nodiscard]] MotionSystem motion_system(const Choices& c, double step,
                                         std::optional<Machine> machine);

/// The choices with their preset file applied (nothing to do without one): the file's
/// algorithm, preset and values under the choices' own (app::with_preset_file).
[[nodiscard]] Choices expanded(const Choices& c);

/// A machine by name (built-in) or by file (machine_file.hpp); none for an empty name.
/// Throws OptionError ("--machine") naming the file and what is wrong.
[[nodiscard]] std::optional<Machine> load_machine(const std::string& name_or_file);

/// The running pipeline of a motion system, whichever its law.
using AnyPipeline =
    std::variant<Pipeline<Stepperd>, Pipeline<ClassicalStepper>, Pipeline<PlaybackLaw>>;

/// The law of `system` stepped as `law` (a lane of a batch of quasi-optimum laws stepped
/// together, batch.hpp) on the system's machine (the fade, the limit stage), or unlimited
/// without one: the rule build_pipeline applies to every law.
template <class Law>
[[nodiscard]] Pipeline<Law> lane_pipeline(Law law, const MotionSystem& system) {
  return system.machine ? Pipeline<Law>(std::move(law), *system.machine)
                        : Pipeline<Law>::unlimited(std::move(law));
}

/// The system's law on its machine, or unlimited without one.
[[nodiscard]] AnyPipeline build_pipeline(const MotionSystem& system);

/// The platform side of the system at the platform's own tick (platform.hpp): its machine's
/// limit stage at the tick, the law's poses at the law's step in.  Throws
/// std::invalid_argument for a system without a machine (nothing to drive).
[[nodiscard]] PlatformStage platform_stage(const MotionSystem& system, const PlatformClock& clock);

}  // namespace washout::app
