// Ground-side CSP client: one CanInterface + Router on a host CAN backend, request/reply
// transactions with a timeout (connection with an ephemeral source port, as libcsp's
// csp_transaction does). Host-only code.
#pragma once
#include <cstdint>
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

  /// Send data to dst:dport and wait for the reply (timeout_s). Returns false on timeout.
  bool transact(std::uint16_t dst, std::uint8_t dport, const std::uint8_t* data,
                std::size_t n, double timeout_s, csp::Packet& reply);
  std::string describe() const { return backend_->describe(); }
  csp::Version version() const { return version_; }

 private:
  std::uint64_t now_us() const;

  std::unique_ptr<hal::CanBackend> backend_;
  csp::Version version_;
  std::unique_ptr<csp::CanInterface> can_if_;
  std::unique_ptr<csp::Router> router_;
};

}  // namespace adcs::ground
