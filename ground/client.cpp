#include "ground/client.hpp"

#include <poll.h>

#include <chrono>
#include <cstring>

#include "ground/errors.hpp"

namespace adcs::ground {

Client::Client(const std::string& bus_spec, csp::Version version, std::uint16_t own_address)
    : version_(version), own_(own_address) {
  std::string err;
  backend_ = hal::open_can_backend(bus_spec, err);
  if (!backend_) {
    throw CommError("bus", "cannot open bus '" + bus_spec + "': " + err);
  }
  can_if_ = std::make_unique<csp::CanInterface>(*backend_, csp::CanInterfaceConfig{version, own_address});
  csp::RouterConfig rc;
  rc.version = version;
  rc.address = own_address;
  rc.services_enabled = false;
  router_ = std::make_unique<csp::Router>(rc, can_if_->sink(), nullptr);
}

std::uint64_t Client::now_us() const {
  using namespace std::chrono;
  return static_cast<std::uint64_t>(
      duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count());
}

bool Client::transact(std::uint16_t dst, std::uint8_t dport, const std::uint8_t* data,
                      std::size_t n, double timeout_s, csp::Packet& reply, const Signer& sign) {
  if (n > csp::kMtu) {
    throw UsageError("request of " + std::to_string(n) + " bytes exceeds the CSP MTU");
  }
  const std::uint64_t t0 = now_us();
  csp::Connection* c = router_->connect(dst, dport, static_cast<std::uint8_t>(csp::Prio::Norm), 0, t0);
  if (c == nullptr) {
    throw CommError("protocol", "no free CSP connection");
  }
  csp::Packet p;
  if (n > 0u) {
    std::memcpy(p.data, data, n);
  }
  p.length = static_cast<std::uint16_t>(n);
  if (sign) {
    sign(own_, dst, c->local_port, dport, p);
    if (p.length > csp::kMtu) {
      router_->close(*c);
      throw UsageError("signed request exceeds the CSP MTU");
    }
  }
  const Status s = router_->send(*c, p, t0);
  if (!ok(s)) {
    router_->close(*c);
    throw CommError("bus", std::string("send failed: ") + to_string(s));
  }
  const std::uint64_t deadline = t0 + static_cast<std::uint64_t>(timeout_s * 1e6);
  bool got = false;
  while (!got) {
    const std::uint64_t now = now_us();
    if (now >= deadline) {
      break;
    }
    pollfd pfd{backend_->fd(), POLLIN, 0};
    const int wait_ms = static_cast<int>((deadline - now + 999) / 1000);
    (void)::poll(&pfd, 1, wait_ms);
    csp::Packet in;
    while (!got && can_if_->poll(now_us(), in) == Status::Ok) {
      (void)router_->input(in, now_us(), can_if_->counters());
      got = c->recv(reply);
    }
    can_if_->tick(now_us());
  }
  router_->close(*c);
  return got;
}

}  // namespace adcs::ground
