// Ground-side CSP client: one CanInterface + Router on a host CAN backend, request/reply
// transactions with a timeout (connection with an ephemeral source port, as libcsp's
// csp_transaction does). Host-only code.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "can_protocol/can_interface.hpp"
#include "can_protocol/router.hpp"
#include "hal/host/can/can_backend.hpp"

namespace adcs::ground {

class Client {
 public:
  /// Opens the bus; throws CommError (errors.hpp) if it cannot.
  Client(const std::string& bus_spec, csp::Version version, std::uint16_t own_address);

  /// Appends an authentication trailer to p (modes/tc_auth.hpp) once the header is known:
  /// (own address, destination, source port, destination port, packet).
  using Signer = std::function<void(std::uint16_t, std::uint16_t, std::uint8_t, std::uint8_t, csp::Packet&)>;

  /// Send data to dst:dport and wait for the reply (timeout_s). Returns false on timeout.
  bool transact(std::uint16_t dst, std::uint8_t dport, const std::uint8_t* data,
                std::size_t n, double timeout_s, csp::Packet& reply, const Signer& sign = nullptr);
  std::uint16_t address() const { return own_; }
  std::string describe() const { return backend_->describe(); }
  csp::Version version() const { return version_; }

 private:
  std::uint64_t now_us() const;

  std::unique_ptr<hal::CanBackend> backend_;
  csp::Version version_;
  std::uint16_t own_ = 0;
  std::unique_ptr<csp::CanInterface> can_if_;
  std::unique_ptr<csp::Router> router_;
};

}  // namespace adcs::ground
