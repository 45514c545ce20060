// Bounded packet queue behind a bound port or a connection. No heap: Packets are copied in.
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/csp_config.hpp"
#include "can_protocol/csp_types.hpp"

namespace adcs::csp {

/// Socket options (subset of libcsp CSP_SO_*): reject packets missing a trailer.
namespace sockopt {
inline constexpr std::uint32_t kNone = 0;
inline constexpr std::uint32_t kHmacRequired = 0x0004;  //!< libcsp CSP_SO_HMACREQ
inline constexpr std::uint32_t kCrc32Required = 0x0040;  //!< libcsp CSP_SO_CRC32REQ
inline constexpr std::uint32_t kConnLess = 0x0100;       //!< libcsp CSP_SO_CONN_LESS
}  // namespace sockopt

class PacketQueue {
 public:
  [[nodiscard]] bool push(const Packet& p) {
    if (count_ == kSocketDepth) {
      ++overflows_;
      return false;
    }
    q_[(head_ + count_) % kSocketDepth] = p;
    ++count_;
    return true;
  }
  [[nodiscard]] bool pop(Packet& p) {
    if (count_ == 0) {
      return false;
    }
    p = q_[head_];
    head_ = (head_ + 1) % kSocketDepth;
    --count_;
    return true;
  }
  void clear() { head_ = count_ = 0; }
  std::size_t size() const { return count_; }
  std::size_t free() const { return kSocketDepth - count_; }
  std::uint32_t overflows() const { return overflows_; }

 private:
  Packet q_[kSocketDepth]{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::uint32_t overflows_ = 0;
};

struct Connection;

/// A bound port. Connection-less (kConnLess): packets queue here and are read with recv().
/// Connection-oriented: each first-seen (peer, peer port) pair opens a Connection that accept()
/// hands out; its packets queue on the connection.
class Socket {
 public:
  explicit Socket(std::uint32_t opts = sockopt::kConnLess) : opts_(opts) {}
  [[nodiscard]] bool recv(Packet& p) { return queue_.pop(p); }
  bool connection_less() const { return (opts_ & sockopt::kConnLess) != 0u; }
  std::uint32_t opts() const { return opts_; }
  PacketQueue& queue() { return queue_; }

 private:
  friend class Router;
  std::uint32_t opts_;
  PacketQueue queue_{};
  Connection* backlog_[kMaxConns]{};  //!< connections opened but not yet accepted
  std::size_t backlog_n_ = 0;
};

/// Connection-oriented session (no RDP: a 4-tuple with an idle timeout).
struct Connection {
  bool open = false;
  bool accepted = false;
  std::uint16_t peer = 0;        //!< remote address
  std::uint8_t peer_port = 0;
  std::uint8_t local_port = 0;
  std::uint8_t prio = 2;
  std::uint8_t flags = 0;        //!< header flags used for outgoing packets
  std::uint64_t last_us = 0;     //!< [us] last traffic, for the idle timeout
  PacketQueue rx{};
  [[nodiscard]] bool recv(Packet& p) { return rx.pop(p); }
};

}  // namespace adcs::csp
