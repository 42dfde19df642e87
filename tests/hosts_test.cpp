// The host converters: against constructions of level flight, a coordinated turn and an
// accelerating climb built with Eigen::AngleAxis (not C(λ)), and against recorded JSBSim
// logs: its load factors, its own NED velocities, and the committed replay files.

#include "washout/hosts.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <string>

#include "csv.hpp"
#include "replay.hpp"
#include "test_utils.hpp"

namespace washout {
namespace {

// Body-to-inertial rotation of conventional yaw-pitch-roll angles, built independently.
Matrix3d R_inertial_body(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(psi, Vector3d::UnitZ()) * Eigen::AngleAxisd(theta, Vector3d::UnitY()) *
          Eigen::AngleAxisd(phi, Vector3d::UnitX()))
      .toRotationMatrix();
}

// The specific force a body senses for an inertial acceleration a (z down): f = Rᵀ(a − g⃗).
Vector3d specific_force(double phi, double theta, double psi, const Vector3d& a, double g) {
  return R_inertial_body(phi, theta, psi).transpose() * (a - Vector3d(0, 0, g));
}

TEST(Hosts, LevelFlightIsZeroAcceleration) {
  const double g = 32.1282;  // JSBSim's at 4000 ft, 37.6° N
  EXPECT_EQ(hosts::inertial_from_specific_force({0, 0, 1.2}, Vector3d(0, 0, -g), g),
            Vector3d::Zero());
  for (double theta : {-0.1, 0.02, 0.15}) {
    for (double psi : {-3.0, 0.0, 2.0}) {
      const Vector3d f = specific_force(0, theta, psi, Vector3d::Zero(), g);
      EXPECT_EIGEN_NEAR(hosts::inertial_from_specific_force({0, theta, psi}, f, g),
                        Vector3d::Zero(), 1e-13);
    }
  }
}

TEST(Hosts, CoordinatedTurnIsCentripetal) {
  const double g = 32.174;
  for (double phi : {-0.8, -0.3, 0.4, 0.785}) {
    for (double psi : {0.0, 1.0, -2.5}) {
      // No side force: the lift alone, g/cos φ along −z body.
      const Vector3d f(0, 0, -g / std::cos(phi));
      const Vector3d a = hosts::inertial_from_specific_force({phi, 0, psi}, f, g);
      // Toward the inside of the turn (right for φ > 0), g tan φ, horizontal.
      const Vector3d inward(-std::sin(psi), std::cos(psi), 0);
      EXPECT_EIGEN_NEAR(a, g * std::tan(phi) * inward, 1e-12);
    }
  }
}

TEST(Hosts, AcceleratingClimbRoundTrips) {
  const double g = 32.1, gamma = 0.12, alpha = 0.06, psi = 2.2, phi = 0.1;
  const Vector3d a = 3.0 * Vector3d(std::cos(gamma) * std::cos(psi),
                                    std::cos(gamma) * std::sin(psi), -std::sin(gamma));
  const Vector3d f = specific_force(phi, gamma + alpha, psi, a, g);
  EXPECT_EIGEN_NEAR(hosts::inertial_from_specific_force({phi, gamma + alpha, psi}, f, g), a, 1e-13);
  // The same through load factors and through a kinematic body acceleration.
  EXPECT_EIGEN_NEAR(hosts::inertial_from_load_factor({phi, gamma + alpha, psi}, f / 32.0, 32.0, g),
                    a, 1e-13);
  const Vector3d a_body = R_inertial_body(phi, gamma + alpha, psi).transpose() * a;
  EXPECT_EIGEN_NEAR(hosts::inertial_from_body_acceleration({phi, gamma + alpha, psi}, a_body), a,
                    1e-13);
}

TEST(Hosts, AnglesAndUnits) {
  EXPECT_DOUBLE_EQ(hosts::wrap_angle(3 * M_PI / 2), -M_PI / 2);
  EXPECT_DOUBLE_EQ(hosts::wrap_angle(-M_PI), M_PI);
  EXPECT_DOUBLE_EQ(hosts::wrap_angle(7.0), 7.0 - 2 * M_PI);
  const ConventionalAnglesd a = hosts::angles_from_degrees(30, -10, 280);
  EXPECT_DOUBLE_EQ(a.phi, M_PI / 6);
  EXPECT_NEAR(a.psi, -80 * M_PI / 180, 1e-15);
  EXPECT_EIGEN_NEAR(hosts::inertial_from_ned(Vector3d(1, 2, 3), hosts::kFeetPerMetre),
                    Vector3d(1, 2, 3) / 0.3048, 1e-15);
  EXPECT_NEAR(hosts::kStandardGravity, 32.17404855, 1e-8);
}

// A host's step from its printed times: the whole rate within the printing, else the
// interval at the printing's resolution (the intervals written out by hand).
TEST(Hosts, StepOfPrintedTimes) {
  EXPECT_EQ(hosts::step_of(0.008333333333 - 0, 1e-12), 1.0 / 120);  // JSBSim at t = 0
  EXPECT_EQ(hosts::step_of(3.008333333 - 3, 1e-9), 1.0 / 120);      // after its start-up
  EXPECT_EQ(hosts::step_of(100.0083 - 100, 1e-4), 1.0 / 120);       // 7 digits on a socket
  EXPECT_EQ(hosts::step_of(0.0075, 1e-4), 1.0 / 133);  // 1/133 = 0.0075188: within the print
  EXPECT_EQ(hosts::step_of(0.0075, 1e-6), 0.0075);     // no whole rate within 1e-6
  EXPECT_NEAR(hosts::step_of(0.0075004, 1e-6), 0.0075, 1e-15);     // rounded to the print
  EXPECT_EQ(hosts::step_of(3.008333333 - 3, 0), 3.008333333 - 3);  // exact times: as given
  // The law's step (app::motion_system): within hosts::kRateResolution of 1/120 is 1/120.
  EXPECT_EQ(hosts::step_of(3.008333333 - 3, hosts::kRateResolution * 0.008333333), 1.0 / 120);
  EXPECT_EQ(hosts::step_of(0.00834, hosts::kRateResolution * 0.00834), 0.00834);
}

// Euler angles (yaw-pitch-roll) of a body-to-inertial rotation, by Eigen.
Vector3d euler_of(const Matrix3d& R) {
  const Vector3d zyx = R.eulerAngles(2, 1, 0);  // ψ, θ, φ
  return {zyx[2], zyx[1], zyx[0]};
}

// X-Plane's load factors for a specific force f in our body axes, written out from its
// documented axes (x right, y up, z aft) and not from hosts::kXplaneBodyAxes.
struct XplaneLoads {
  double axil, side, nrml;
};
XplaneLoads xplane_loads(const Vector3d& f, double g_n) {
  return {-f.x() / g_n, f.y() / g_n, -f.z() / g_n};
}

TEST(HostsXplane, LevelTurnAndClimb) {
  const double g = 32.174;
  // Level flight at a pitch θ: f = g(sin θ, 0, −cos θ), read as g_axil = −sin θ, g_nrml = cos θ.
  for (double theta : {-0.05, 0.0, 0.12}) {
    const AircraftSampled level =
        hosts::sample_from_xplane(Vector3d(0, theta * 180 / M_PI, 250), Vector3d::Zero(),
                                  -std::sin(theta), 0.0, std::cos(theta), g, g);
    EXPECT_EIGEN_NEAR(level.accel, Vector3d::Zero(), 1e-13);
  }
  for (double phi : {-0.7, 0.5}) {
    for (double psi : {-2.0, 0.3, 3.0}) {
      // Coordinated level turn: lift only, n = 1/cos φ.
      const Vector3d f = specific_force(
          phi, 0, psi, g * std::tan(phi) * Vector3d(-std::sin(psi), std::cos(psi), 0), g);
      const XplaneLoads n = xplane_loads(f, g);
      EXPECT_NEAR(n.nrml, 1 / std::cos(phi), 1e-12);
      const AircraftSampled s = hosts::sample_from_xplane(
          Vector3d(phi, 0, psi) * 180 / M_PI, Vector3d(1, -2, 3), n.axil, n.side, n.nrml, g, g);
      EXPECT_EIGEN_NEAR(s.accel, g * std::tan(phi) * Vector3d(-std::sin(psi), std::cos(psi), 0),
                        1e-11);
      EXPECT_EIGEN_NEAR(s.omega, Vector3d(1, -2, 3) * M_PI / 180, 1e-15);
    }
  }
  // Accelerating climb, with load factors divided by a g other than the local one.
  const double gamma = 0.1, alpha = 0.05, psi = -1.2, phi = 0.2, g_local = 32.1;
  const Vector3d a = 4.0 * Vector3d(std::cos(gamma) * std::cos(psi),
                                    std::cos(gamma) * std::sin(psi), -std::sin(gamma));
  const Vector3d f = specific_force(phi, gamma + alpha, psi, a, g_local);
  const XplaneLoads n = xplane_loads(f, g);
  const AircraftSampled s =
      hosts::sample_from_xplane(Vector3d(phi, gamma + alpha, psi) * 180 / M_PI, Vector3d::Zero(),
                                n.axil, n.side, n.nrml, g, g_local);
  EXPECT_EIGEN_NEAR(s.accel, a, 1e-12);
  EXPECT_LT(n.axil, 0.0);  // accelerating forward: g_axil negative, as X-Plane reads it
}

// DCS World: its body axes as its export functions state them (x forward, y up, z right),
// written out component by component here and not from hosts::kDcsBodyAxes.  Level
// flight reads Ny = 1 and gives zero; a coordinated turn the centripetal g tan φ; the
// rates (roll x, yaw y, pitch z by the right-hand rule: ω_y > 0 yaws left) come out as p,
// q, r; an accelerating climb round-trips.
TEST(HostsDcs, LevelTurnRatesAndClimb) {
  const double g = hosts::kStandardGravity;
  auto dcs = [&](const Vector3d& f) {  // load factors along DCS's axes for f in ours
    return Vector3d(f.x() / g, -f.z() / g, f.y() / g);
  };
  for (double theta : {-0.05, 0.0, 0.12}) {
    const AircraftSampled level = hosts::sample_from_dcs(
        theta, 0.0, 4.0, Vector3d::Zero(), Vector3d(std::sin(theta), std::cos(theta), 0));
    EXPECT_EIGEN_NEAR(level.accel, Vector3d::Zero(), 1e-13);
    EXPECT_NEAR(level.attitude.psi, 4.0 - 2 * M_PI, 1e-15);  // heading wrapped
  }
  for (double phi : {-0.7, 0.5}) {
    const double psi = 0.3;
    const Vector3d a = g * std::tan(phi) * Vector3d(-std::sin(psi), std::cos(psi), 0);
    const AircraftSampled s = hosts::sample_from_dcs(0.0, phi, psi, Vector3d(0.1, -0.2, 0.3),
                                                     dcs(specific_force(phi, 0, psi, a, g)));
    EXPECT_EIGEN_NEAR(s.accel, a, 1e-11);
    EXPECT_EIGEN_NEAR(s.omega, Vector3d(0.1, 0.3, 0.2), 1e-15);  // p = ω_x, q = ω_z, r = −ω_y
    EXPECT_DOUBLE_EQ(s.attitude.phi, phi);
  }
  const double gamma = 0.1, alpha = 0.05, psi = -1.2, phi = 0.2, g_local = 32.1;
  const Vector3d a = 4.0 * Vector3d(std::cos(gamma) * std::cos(psi),
                                    std::cos(gamma) * std::sin(psi), -std::sin(gamma));
  const AircraftSampled s =
      hosts::sample_from_dcs(gamma + alpha, phi, psi, Vector3d::Zero(),
                             dcs(specific_force(phi, gamma + alpha, psi, a, g_local)), g, g_local);
  EXPECT_EIGEN_NEAR(s.accel, a, 1e-12);
}

// MSFS: attitude and rates from its documented signs, checked for consistency with each
// other on a rotating body: the body rates it would publish, converted, equal the
// angular velocity of the converted attitudes (finite difference of Rᵀ Ṙ).
TEST(HostsMsfs, AttitudeRatesAndAcceleration) {
  const Matrix3d R0 = R_inertial_body(0.4, -0.2, 2.5);
  for (const Vector3d& omega : {Vector3d(0.3, 0, 0), Vector3d(0, -0.2, 0), Vector3d(0, 0, 0.25),
                                Vector3d(0.2, 0.1, -0.3)}) {
    const double dt = 1e-5;
    auto msfs_at = [&](double t) {
      const Matrix3d R =
          R0 * Eigen::AngleAxisd(omega.norm() * t, omega.normalized()).toRotationMatrix();
      const Vector3d e = euler_of(R) * 180 / M_PI;  // φ, θ, ψ in degrees
      // MSFS: bank positive left wing down, pitch positive nose down.
      // Rates along its axes (x right, y up, z forward), left-hand rule: x positive
      // pitching down (−q), y positive yawing right (r), z positive rolling left (−p).
      const Vector3d rot(-omega.y(), omega.z(), -omega.x());
      return hosts::sample_from_msfs(-e.x(), -e.y(), e.z(), rot * 180 / M_PI, Vector3d::Zero());
    };
    const AircraftSampled s0 = msfs_at(-dt), s1 = msfs_at(dt), s = msfs_at(0);
    const Matrix3d Ra = R_inertial_body(s0.attitude.phi, s0.attitude.theta, s0.attitude.psi);
    const Matrix3d Rb = R_inertial_body(s1.attitude.phi, s1.attitude.theta, s1.attitude.psi);
    const Matrix3d W =
        R_inertial_body(s.attitude.phi, s.attitude.theta, s.attitude.psi).transpose() * (Rb - Ra) /
        (2 * dt);  // the skew matrix of ω, body axes
    EXPECT_EIGEN_NEAR(Vector3d(W(2, 1), W(0, 2), W(1, 0)), omega, 1e-8);
    EXPECT_EIGEN_NEAR(s.omega, omega, 1e-15);
  }
  // Kinematic body acceleration (no gravity): a forward-right-down acceleration a, in the
  // axes MSFS documents (right, up, forward), converted back.
  const double phi = -0.3, theta = 0.15, psi = 1.1;
  const Vector3d a(2.0, -1.0, 0.5);
  const Vector3d a_body = R_inertial_body(phi, theta, psi).transpose() * a;
  const AircraftSampled s =
      hosts::sample_from_msfs(-phi * 180 / M_PI, -theta * 180 / M_PI, psi * 180 / M_PI,
                              Vector3d::Zero(), Vector3d(a_body.y(), -a_body.z(), a_body.x()));
  EXPECT_EIGEN_NEAR(s.accel, a, 1e-13);
  // Level flight reads zero: no gravity in ACCELERATION BODY.
  EXPECT_EIGEN_NEAR(hosts::sample_from_msfs(0, -3, 90, Vector3d::Zero(), Vector3d::Zero()).accel,
                    Vector3d::Zero(), 0.0);
}

std::string flight(const std::string& name) {
  return std::string(WASHOUT_DATA_DIR) + "/jsbsim/" + name;
}

// JSBSim's n-pilot-*-norm is its a-pilot-* divided by its reference gravity GM/R², not by
// the local gravity it also publishes: checked on every row of a recorded flight.
TEST(HostsJsbsimLog, LoadFactorsAreSpecificForceOverReferenceGravity) {
  io::CsvReader csv(flight("stall.jsbsim.csv"));
  const std::string pre = "/fdm/jsbsim/accelerations/";
  const char* axes[] = {"x", "y", "z"};
  long rows = 0;
  while (csv.next()) {
    for (const char* ax : axes) {
      const double a = csv.number(csv.column(pre + "a-pilot-" + ax + "-ft_sec2"));
      const double n = csv.number(csv.column(pre + "n-pilot-" + ax + "-norm"));
      ASSERT_NEAR(n * hosts::kJsbsimReferenceGravity, a, 1e-9 * std::max(1.0, std::abs(a)));
    }
    ++rows;
  }
  EXPECT_EQ(rows, 12002);
}

// The converted inertial acceleration integrates to JSBSim's own NED velocity change
// over 10-s windows of the steep turn (up to 110° of change of direction): frames and
// signs.  What may remain: JSBSim's velocity is relative to the rotating Earth, so the
// Coriolis (2ΩV) and centrifugal (Ω²R cos lat) accelerations over the window, and the
// eye point's velocity ω × r differs from the CG's (the c172p's eye is 1.2 ft from its
// CG), at both ends of the window.
TEST(HostsJsbsimLog, AccelerationIntegratesToTheHostsVelocity) {
  double h = 0;
  const auto frames = replay::load_frames(flight("steep-turn.jsbsim.csv"), std::nullopt, &h,
                                          replay::InputFormat::kJsbsim);
  io::CsvReader csv(flight("steep-turn.jsbsim.csv"));
  const std::size_t ct = csv.column("Time"), cn = csv.column("/fdm/jsbsim/velocities/v-north-fps"),
                    ce = csv.column("/fdm/jsbsim/velocities/v-east-fps"),
                    cd = csv.column("/fdm/jsbsim/velocities/v-down-fps");
  std::vector<Vector3d> v;  // the frames read: after the host's start-up
  while (csv.next())
    if (!hosts::in_startup(csv.number(ct)))
      v.emplace_back(csv.number(cn), csv.number(ce), csv.number(cd));
  ASSERT_EQ(v.size(), frames.size());
  const std::size_t window = static_cast<std::size_t>(std::lround(10.0 / h));
  double worst = 0, largest_change = 0;
  for (std::size_t start = 240; start + window < frames.size(); start += window) {
    Vector3d dv = Vector3d::Zero();
    for (std::size_t k = start; k < start + window; ++k)
      dv += 0.5 * h * (frames[k].sample.accel + frames[k + 1].sample.accel);
    const Vector3d host = v[start + window] - v[start];
    worst = std::max(worst, (dv - host).norm());
    largest_change = std::max(largest_change, host.norm());
  }
  double omega_max = 0;
  for (const auto& f : frames) omega_max = std::max(omega_max, f.sample.omega.norm());
  const double Omega = 7.292115e-5, R = 20925646.3, lat = 37.62 * M_PI / 180, T = 10.0;
  const double bound =
      T * (2 * Omega * 175.0 + Omega * Omega * R * std::cos(lat)) + 2 * omega_max * 1.2;
  EXPECT_GT(largest_change, 200.0);
  EXPECT_LT(worst, bound) << "largest change " << largest_change;
  std::printf("largest change %.1f ft/s, worst difference %.2f ft/s, bound %.2f ft/s\n",
              largest_change, worst, bound);
}

// A log converted to the replay format (as `washout convert` writes it: every value by
// io::format_double) reads back as the log's frames to the last digit: data/jsbsim/ keeps
// the logs alone, and a converted file replays as its log (CLI.ConvertedLogReplaysAsTheLog).
TEST(HostsJsbsimLog, ConvertedLogsReadAsTheLogs) {
  for (const char* name : {"steep-turn", "approach-touchdown", "turbulence", "stall", "holding"}) {
    double h1 = 0, h2 = 0;
    const auto log = replay::load_frames(flight(std::string(name) + ".jsbsim.csv"), std::nullopt,
                                         &h1, replay::InputFormat::kJsbsim);
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / (std::string(name) + ".hosts_test.replay.csv");
    {
      std::ofstream os(path);
      os << "t,phi,theta,psi,ax,ay,az,p,q,r\n";
      for (const auto& f : log) {
        const AircraftSampled& a = f.sample;
        os << io::format_double(f.t);
        for (double v : {a.attitude.phi, a.attitude.theta, a.attitude.psi, a.accel.x(), a.accel.y(),
                         a.accel.z(), a.omega.x(), a.omega.y(), a.omega.z()})
          os << ',' << io::format_double(v);
        os << '\n';
      }
    }
    const auto conv = replay::load_frames(path.string(), std::nullopt, &h2);
    std::filesystem::remove(path);
    ASSERT_EQ(log.size(), conv.size()) << name;
    EXPECT_EQ(h1, h2);
    for (std::size_t k = 0; k < log.size(); ++k) {
      ASSERT_EQ(log[k].t, conv[k].t) << name << " row " << k;
      ASSERT_EQ(log[k].sample.accel, conv[k].sample.accel) << name << " row " << k;
      ASSERT_EQ(log[k].sample.omega, conv[k].sample.omega) << name << " row " << k;
      ASSERT_EQ(log[k].sample.attitude.psi, conv[k].sample.attitude.psi) << name << " row " << k;
    }
  }
}

}  // namespace
}  // namespace washout
