#pragma once
/// @file hosts.hpp
/// What real hosts publish, converted to the `AircraftSample` the washout takes (the
/// report's r̈_A: inertial acceleration, ft/s², x forward along the reference heading,
/// y right, z down, zero in 1-g flight).  Units and signs are stated here, where the
/// data enters, and nowhere after (docs/hosts.md lists each host's signals).
///
/// Gravity: a host's specific force f = r̈ − g⃗ is turned into r̈ = Cᵀ f + (0, 0, g)
/// with the host's own g (JSBSim's varies with latitude and height), so that level
/// 1-g flight gives r̈ = 0 exactly whatever g the host uses; the law's g then enters
/// only where the law puts it.

#include <cmath>

#include "washout/frames.hpp"
#include "washout/gravity.hpp"
#include "washout/stepper.hpp"

namespace washout::hosts {

inline constexpr double kFeetPerMetre = 1.0 / 0.3048;
inline constexpr double kRadiansPerDegree = M_PI / 180.0;
using washout::kStandardGravity;  // washout/gravity.hpp
/// JSBSim's reference gravity GM/a² (GM = 14.0764417572e15 ft³/s², a = 6378137 m, the
/// WGS-84 equatorial radius), the divisor of its n-pilot-*-norm load factors in Debian's
/// JSBSim (FlightGear 2020.3): checked on every row of a recorded log, where
/// a-pilot/n-pilot = 32.14660590283 (tests/hosts_test.cpp).
inline constexpr double kJsbsimReferenceGravity =
    14.0764417572e15 / ((6378137.0 / 0.3048) * (6378137.0 / 0.3048));

/// An angle wrapped into (−π, π], rad.
[[nodiscard]] inline double wrap_angle(double a) {
  const double w = std::remainder(a, 2.0 * M_PI);  // [−π, π]
  return w == -M_PI ? M_PI : w;
}

/// Conventional yaw-pitch-roll Euler angles from degrees; the heading wrapped.
[[nodiscard]] inline ConventionalAnglesd angles_from_degrees(double phi_deg, double theta_deg,
                                                             double psi_deg) {
  return {phi_deg * kRadiansPerDegree, theta_deg * kRadiansPerDegree,
          wrap_angle(psi_deg * kRadiansPerDegree)};
}

namespace detail {
// C*(λ*) of a host's attitude with libm's sines and cosines: the conversion the replay
// files of data/ were written with, to the bit.
[[nodiscard]] inline Matrix3d host_dcm(const ConventionalAnglesd& attitude) {
  return C_body_inertial_conventional(AngleTrig<double>::libm(attitude));
}
}  // namespace detail

/// r̈ from the specific force in body axes (x forward, y right, z down; about (0, 0, −g)
/// in level flight), as JSBSim's accelerations/a-pilot-{x,y,z}-ft_sec2 and FlightGear's
/// /accelerations/pilot/{x,y,z}-accel-fps_sec publish it, with the host's g.
[[nodiscard]] inline Vector3d inertial_from_specific_force(const ConventionalAnglesd& attitude,
                                                           const Vector3d& f_body, double g) {
  return detail::host_dcm(attitude).transpose() * f_body + Vector3d(0.0, 0.0, g);
}

/// r̈ from load factors n = f/g_n in body axes, z down (level flight (0, 0, −1)), as
/// JSBSim's accelerations/n-pilot-{x,y,z}-norm with g_n = kJsbsimReferenceGravity; `g`
/// is the host's gravity at the aircraft.
[[nodiscard]] inline Vector3d inertial_from_load_factor(const ConventionalAnglesd& attitude,
                                                        const Vector3d& n_body, double g_n,
                                                        double g) {
  return inertial_from_specific_force(attitude, g_n * n_body, g);
}

/// r̈ from a kinematic acceleration in body axes (x forward, y right, z down): no
/// gravity in it, so only the rotation.
[[nodiscard]] inline Vector3d inertial_from_body_acceleration(const ConventionalAnglesd& attitude,
                                                              const Vector3d& a_body) {
  return detail::host_dcm(attitude).transpose() * a_body;
}

/// r̈ from a kinematic acceleration in north-east-down axes, m/s² or ft/s² (`scale`
/// converts to ft/s²): the report's inertial axes with x north.
[[nodiscard]] inline Vector3d inertial_from_ned(const Vector3d& a_ned, double scale = 1.0) {
  return scale * a_ned;
}

/// A host's start-up, s: JSBSim and FlightGear count their time from the start of a run,
/// and their first seconds are the flight model settling from its initial conditions, which
/// no washout could or should cue (JSBSim's approach: the pilot's specific force from 0.40 g
/// at t = 0 to 1.06 g at 1 s).  Measured on the five recorded JSBSim flights: under the
/// default referee the still cab's Σẽ² stops growing by 3 s (docs/perception.md, "A host's
/// start-up").
inline constexpr double kHostStartup = 3.0;

/// Whether a frame at host time t is in its host's start-up: not flown.  A replay of a
/// host's log or recording begins after it (replay::FrameReader, live::recorded_frames),
/// and the live bridge begins no engagement on such a frame (live::Bridge; it measures the
/// host's step on them): so neither the start-up nor a washout's answer to it reaches the
/// cab, in every front end that reads host time.
[[nodiscard]] inline bool in_startup(double t) {
  return t < kHostStartup;
}

/// The step of a host's frames from an interval of their times and the times' printing
/// (`resolution`, the finer of the times' io::printed_resolution; 0: exact): 1/n s for the
/// whole rate n Hz that the interval is within `resolution` of (JSBSim's 120 Hz, printed
/// 0.008333333333 − 0 at the start of a log and 3.008333333 − 3 after its start-up), else
/// the interval rounded to `resolution`.  So the step does not depend on which frames it is
/// measured on: a replay measures its first two, the live bridge the median of its first few.
[[nodiscard]] inline double step_of(double interval, double resolution) {
  if (!(resolution > 0 && interval > 0)) return interval;
  const double rate = std::round(1.0 / interval);
  if (rate >= 1.0 && std::abs(1.0 / rate - interval) <= resolution) return 1.0 / rate;
  return std::round(interval / resolution) * resolution;
}

/// How near a step must be to a whole rate's period to be that period, relative: the law's
/// step from a host's (app::motion_system) is hosts::step_of(step, kRateResolution · step),
/// so a front end handed 3.008333333 − 3 (a converted log's times, the C host's and Python's
/// dt) runs the same 1/120-s law as the CLI that read the times' printing.  1 ppm: far
/// above a double's rounding of a period (1e-16) and a 9-digit print's (4e-8 at 120 Hz),
/// far below any rate a host is set to (the nearest whole rates to 1 kHz differ by 1e-3).
inline constexpr double kRateResolution = 1e-6;

/// The plausibility ranges of a host's frame: what no flight gives, so that a frame
/// beyond them is corrupt or hostile, not motion (the live bridge refuses it).  Chosen
/// wide of every aircraft: Euler angles as hosts publish them (φ, ψ within ±2π, θ within
/// ±π/2 and 0.01 rad of rounding), body rates up to 20 rad/s (1 146 °/s, past any roll
/// rate flown), inertial acceleration up to 30 g on each axis (past what a crew survives),
/// gravity within 0.5…2 standard g, host time within ±1e10 s; and the law's step a host
/// may set (its frame interval, or a C host's dt) within 1e-4…0.1 s (10 kHz … 10 Hz).
struct Plausible {
  static constexpr double kStepMin = 1e-4, kStepMax = 0.1;  ///< s
  static constexpr double kAngle = 2.0 * M_PI;
  static constexpr double kPitch = 0.5 * M_PI + 0.01;
  static constexpr double kRate = 20.0;                             ///< rad/s
  static constexpr double kAcceleration = 30.0 * kStandardGravity;  ///< ft/s²
  static constexpr double kGravityMin = 0.5 * kStandardGravity,
                          kGravityMax = 2.0 * kStandardGravity;
  static constexpr double kTime = 1e10;  ///< s
};

/// The first field of a frame outside Plausible's ranges ("phi", "q", "accel_z", "t",
/// "gravity", …), or nullptr if it is plausible.  Non-finite values are outside.
[[nodiscard]] inline const char* implausible(double t, const AircraftSampled& s, double gravity) {
  auto within = [](double v, double r) { return std::abs(v) <= r; };  // false for NaN
  if (!within(t, Plausible::kTime)) return "t";
  if (!within(s.attitude.phi, Plausible::kAngle)) return "phi";
  if (!within(s.attitude.theta, Plausible::kPitch)) return "theta";
  if (!within(s.attitude.psi, Plausible::kAngle)) return "psi";
  static constexpr const char* kRates[] = {"p", "q", "r"};
  static constexpr const char* kAccels[] = {"accel_x", "accel_y", "accel_z"};
  for (int i = 0; i < 3; ++i) {
    if (!within(s.omega[i], Plausible::kRate)) return kRates[i];
    if (!within(s.accel[i], Plausible::kAcceleration)) return kAccels[i];
  }
  if (!(gravity >= Plausible::kGravityMin && gravity <= Plausible::kGravityMax)) return "gravity";
  return nullptr;
}

/// One frame as JSBSim publishes it: attitude/{phi,theta,psi}-rad, velocities/{p,q,r}-rad_sec,
/// accelerations/a-pilot-{x,y,z}-ft_sec2 and accelerations/gravity-ft_sec2.
[[nodiscard]] inline AircraftSampled sample_from_jsbsim(const Vector3d& euler_rad,
                                                        const Vector3d& pqr_rad_s,
                                                        const Vector3d& a_pilot_ft_s2,
                                                        double gravity_ft_s2) {
  const ConventionalAnglesd att{euler_rad.x(), euler_rad.y(), wrap_angle(euler_rad.z())};
  return {att, inertial_from_specific_force(att, a_pilot_ft_s2, gravity_ft_s2), pqr_rad_s};
}

/// The axes of a host's body frame as columns in ours (x forward, y right, z down):
/// v_ours = M · v_host.  X-Plane's are OpenGL's, right-handed: x right, y up, z aft.
/// MSFS's are left-handed: x right, y up, z forward.
inline const Matrix3d kXplaneBodyAxes = (Matrix3d() << 0, 0, -1, 1, 0, 0, 0, -1, 0).finished();
inline const Matrix3d kMsfsBodyAxes = (Matrix3d() << 0, 0, 1, 1, 0, 0, 0, -1, 0).finished();

/// One frame as X-Plane publishes it (datarefs sim/flightmodel/position/phi, theta, psi in
/// degrees, P, Q, R in deg/s, and sim/flightmodel/forces/g_axil, g_side, g_nrml in g along
/// its body axes: g_nrml = +1 in level flight, g_axil < 0 when accelerating forward).
/// `g_n` is the g the load factors are divided by, `g` the gravity at the aircraft (both
/// ft/s²; the standard gravity unless the host says otherwise).  Signs from X-Plane's
/// axes and from integrations that read these datarefs (docs/hosts.md); not checked
/// against a recorded X-Plane flight.
[[nodiscard]] inline AircraftSampled sample_from_xplane(const Vector3d& euler_deg,
                                                        const Vector3d& pqr_deg_s, double g_axil,
                                                        double g_side, double g_nrml,
                                                        double g_n = kStandardGravity,
                                                        double g = kStandardGravity) {
  const ConventionalAnglesd att = angles_from_degrees(euler_deg.x(), euler_deg.y(), euler_deg.z());
  const Vector3d n_body = kXplaneBodyAxes * Vector3d(g_side, g_nrml, g_axil);
  return {att, inertial_from_load_factor(att, n_body, g_n, g), kRadiansPerDegree * pqr_deg_s};
}

/// DCS World's body axes (its export functions' "x forward, y up, z right", right-handed)
/// as columns in ours: v_ours = M · v_dcs.
inline const Matrix3d kDcsBodyAxes = (Matrix3d() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished();

/// One frame as DCS World's export functions give it (Scripts/Export.lua's comments):
/// LoGetSelfData()'s Pitch, Bank and Heading (rad; heading true, clockwise from north),
/// LoGetAngularVelocity() (rad/s along DCS's body axes: x roll, y yaw, z pitch, by the
/// right-hand rule, so ω_y > 0 yaws left) and LoGetAccelerationUnits() (load factors in g
/// along the same axes: (0, 1, 0) in level flight).  `g_n` is the g the load factors are
/// divided by, `g` the gravity at the aircraft (ft/s²).  Signs from DCS's axes as its
/// documentation and integrations state them (docs/hosts.md); not checked against a
/// recorded DCS flight.
[[nodiscard]] inline AircraftSampled sample_from_dcs(
    double pitch_rad, double bank_rad, double heading_rad, const Vector3d& omega_dcs_rad_s,
    const Vector3d& n_dcs, double g_n = kStandardGravity, double g = kStandardGravity) {
  const ConventionalAnglesd att{bank_rad, pitch_rad, wrap_angle(heading_rad)};
  return {att, inertial_from_load_factor(att, kDcsBodyAxes * n_dcs, g_n, g),
          kDcsBodyAxes * omega_dcs_rad_s};
}

/// One frame as Microsoft Flight Simulator's SimConnect publishes it: PLANE BANK DEGREES
/// (positive left wing down), PLANE PITCH DEGREES (positive nose down) and PLANE HEADING
/// DEGREES TRUE, all in degrees; ROTATION VELOCITY BODY X/Y/Z in deg/s and ACCELERATION
/// BODY X/Y/Z, the kinematic acceleration (no gravity in it), in ft/s², both along its
/// left-handed body axes.  The rates follow the left-hand rule: x positive pitching down,
/// y positive yawing right, z positive rolling left.  Signs from Microsoft's SDK
/// documentation (docs/hosts.md); not checked against a recorded MSFS flight.
[[nodiscard]] inline AircraftSampled sample_from_msfs(double bank_deg, double pitch_deg,
                                                      double heading_deg,
                                                      const Vector3d& rotation_body_deg_s,
                                                      const Vector3d& accel_body_ft_s2) {
  const ConventionalAnglesd att = angles_from_degrees(-bank_deg, -pitch_deg, heading_deg);
  // A left-handed frame's angular velocity is minus its right-handed mirror's.
  const Vector3d omega = -kRadiansPerDegree * (kMsfsBodyAxes * rotation_body_deg_s);
  return {att, inertial_from_body_acceleration(att, kMsfsBodyAxes * accel_body_ft_s2), omega};
}

}  // namespace washout::hosts
