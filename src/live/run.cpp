// The bridge's loop (live.hpp's run): the host's datagrams on one UDP socket, control
// datagrams on another, the platform's ticks on the wall clock, signals taken between them.
#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "live.hpp"
#include "platform_output.hpp"

namespace washout::live {

namespace {

std::atomic<bool> g_interrupted{false};
// The last control signal not yet taken: 0, or SIGUSR1 (park), SIGUSR2 (engage), SIGQUIT.
std::atomic<int> g_control{0};
extern "C" void on_sigint(int) {
  g_interrupted.store(true);
}
extern "C" void on_control(int sig) {
  g_control.store(sig);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Socket {
  int fd = -1;
  Socket() : fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0)) {
    if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  }
  ~Socket() { ::close(fd); }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
};

}  // namespace

void run(Bridge& bridge, const Options& options, const Endpoints& endpoints,
         const PlatformEncoder& encoder, PlatformSink* sink) {
  const sockaddr_in listen = resolve_udp(endpoints.listen, "--listen");
  Socket in;
  const int big = 1 << 22;
  (void)::setsockopt(in.fd, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  if (::bind(in.fd, reinterpret_cast<const sockaddr*>(&listen), sizeof listen) != 0) {
    throw std::runtime_error("--listen " + endpoints.listen + ": " + std::strerror(errno));
  }
  std::optional<Socket> control;
  if (!endpoints.control.empty()) {
    const sockaddr_in at = resolve_udp(endpoints.control, "--control");
    control.emplace();
    if (::bind(control->fd, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0)
      throw std::runtime_error("--control " + endpoints.control + ": " + std::strerror(errno));
  }
  if (sink && !encoder.start().empty()) sink->send(encoder.start());
  g_interrupted.store(false);
  g_control.store(0);
  struct Handler {
    int sig;
    void (*f)(int);
    struct sigaction old;
  };
  Handler handlers[] = {{SIGINT, on_sigint, {}},
                        {SIGTERM, on_sigint, {}},
                        {SIGUSR1, on_control, {}},
                        {SIGUSR2, on_control, {}},
                        {SIGQUIT, on_control, {}}};
  for (Handler& h : handlers) {
    struct sigaction sa {};
    sa.sa_handler = h.f;
    sigemptyset(&sa.sa_mask);
    sigaction(h.sig, &sa, &h.old);
  }

  const double period = 1.0 / options.rate;
  double next_tick = wall_seconds();
  std::vector<char> buf(65536);
  while (!bridge.done()) {
    if (g_interrupted.exchange(false)) bridge.interrupt();
    switch (g_control.exchange(0)) {
      case SIGUSR1: (void)bridge.control("park"); break;
      case SIGUSR2: (void)bridge.control("engage"); break;
      case SIGQUIT: (void)bridge.control("estop"); break;
      default: break;
    }
    const double wait = next_tick - wall_seconds();
    pollfd p[2] = {{in.fd, POLLIN, 0}, {control ? control->fd : -1, POLLIN, 0}};
    // Sub-millisecond ticks wait in poll's millisecond steps and then spin.
    const int timeout_ms = wait > 0 ? static_cast<int>(std::floor(wait * 1000.0)) : 0;
    const int ready = ::poll(p, control ? 2 : 1, timeout_ms);
    if (ready > 0 && (p[0].revents & POLLIN)) {
      while (true) {
        const ssize_t n = ::recv(in.fd, buf.data(), buf.size(), MSG_DONTWAIT);
        if (n < 0) break;
        bridge.receive(std::string_view(buf.data(), static_cast<std::size_t>(n)), wall_seconds());
      }
    }
    if (ready > 0 && control && (p[1].revents & POLLIN)) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n = ::recvfrom(control->fd, buf.data(), buf.size(), MSG_DONTWAIT,
                                   reinterpret_cast<sockaddr*>(&from), &len);
      if (n >= 0) {
        std::string_view cmd(buf.data(), static_cast<std::size_t>(n));
        while (!cmd.empty() && (cmd.back() == '\n' || cmd.back() == '\r' || cmd.back() == ' '))
          cmd.remove_suffix(1);
        const std::string reply = bridge.control(cmd) + "\n";
        (void)::sendto(control->fd, reply.data(), reply.size(), 0,
                       reinterpret_cast<const sockaddr*>(&from), len);
      }
    }
    const double now = wall_seconds();
    if (now >= next_tick) {
      const PlatformCommand& c = bridge.tick(now);
      if (sink) sink->send(encoder.encode(bridge.seq(), c));
      next_tick += period;
      if (next_tick < now) next_tick = now + period;  // fell behind: no burst to catch up
    }
  }
  if (sink && !encoder.stop().empty()) sink->send(encoder.stop());
  for (Handler& h : handlers) sigaction(h.sig, &h.old, nullptr);
}

}  // namespace washout::live
