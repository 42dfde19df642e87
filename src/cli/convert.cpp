// washout convert INPUT -o OUTPUT [--format jsbsim|flightgear]
// A host's log in the replay format.

#include <cstdio>

#include "command.hpp"
#include "csv.hpp"
#include "options.hpp"

namespace washout::cli {

namespace {

// A host's log in the replay format: t, phi, theta, psi, ax, ay, az, p, q, r.
int cmd_convert(const std::string& input, const std::string& output, const std::string& format) {
  washout::replay::FrameReader reader(input, std::nullopt, input_format(format));
  washout::io::AtomicFile out(output);
  std::ostream& os = out.stream();
  os << "# converted from " << fs::path(input).filename().string() << " (" << format
     << "): rad, inertial ft/s^2 with z down, rad/s\n"
        "t,phi,theta,psi,ax,ay,az,p,q,r\n";
  washout::replay::Frame f;
  std::size_t rows = 0;
  while (reader.next(f)) {
    const auto& a = f.sample;
    os << washout::io::format_double(f.t);
    for (double v : {a.attitude.phi, a.attitude.theta, a.attitude.psi, a.accel.x(), a.accel.y(),
                     a.accel.z(), a.omega.x(), a.omega.y(), a.omega.z()})
      os << ',' << washout::io::format_double(v);
    os << '\n';
    ++rows;
  }
  out.commit();
  if (reader.standard_gravity_assumed())
    std::fprintf(stderr, "washout: %s has no gravity column: used the standard %.3f ft/s^2\n",
                 input.c_str(), washout::kStandardGravity);
  std::printf("wrote %s (%zu rows)\n", output.c_str(), rows);
  return 0;
}

class Convert : public Command {
 public:
  CLI::App* add(CLI::App& app) override {
    CLI::App* c = app.add_subcommand("convert", "convert a host's log to the replay format");
    c->add_option("INPUT", input_, "the host's log")->required();
    c->add_option("-o,--output", output_, "replay-format CSV")->required();
    add_format_option(*c, format_);
    return c;
  }
  int run() override { return cmd_convert(input_, output_, format_); }

 private:
  std::string input_, output_, format_ = "jsbsim";
};

}  // namespace

std::unique_ptr<Command> convert_command() {
  return std::make_unique<Convert>();
}

}  // namespace washout::cli
