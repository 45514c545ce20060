#include "can_protocol/router.hpp"

namespace adcs::csp {

Router::Router(const RouterConfig& cfg, PacketSink out, Services* services)
    : cfg_(cfg), out_(out), services_(services) {}

Status Router::bind(std::uint8_t port_no, Socket& s) {
  if (port_no > port::kMax) {
    return Status::OutOfRange;
  }
  if (ports_[port_no] != nullptr) {
    return Status::Busy;
  }
  ports_[port_no] = &s;
  return Status::Ok;
}

void Router::unbind(std::uint8_t port_no) {
  if (port_no <= port::kMax) {
    ports_[port_no] = nullptr;
  }
}

std::size_t Router::free_connections() const {
  std::size_t n = 0;
  for (const Connection& c : conns_) {
    n += c.open ? 0u : 1u;
  }
  return n;
}

Connection* Router::find_conn(std::uint16_t peer, std::uint8_t peer_port,
                              std::uint8_t local_port) {
  for (Connection& c : conns_) {
    if (c.open && c.peer == peer && c.peer_port == peer_port && c.local_port == local_port) {
      return &c;
    }
  }
  return nullptr;
}

Connection* Router::new_conn() {
  for (Connection& c : conns_) {
    if (!c.open) {
      // Field by field: a Connection{} temporary would put 568 bytes on the stack.
      c.open = true;
      c.accepted = false;
      c.peer = 0;
      c.peer_port = 0;
      c.local_port = 0;
      c.flags = 0;
      c.rx.clear();
      return &c;
    }
  }
  ++counters_.conn_table_full;
  return nullptr;
}

bool Router::opts_ok(const Packet& p, std::uint32_t opts) const {
  if ((opts & sockopt::kHmacRequired) != 0u && (p.id.flags & flags::kHmac) == 0u) {
    return false;
  }
  return (opts & sockopt::kCrc32Required) == 0u || (p.id.flags & flags::kCrc32) != 0u;
}

Status Router::deliver_to_socket(Socket& s, const Packet& p, std::uint64_t now_us) {
  if (s.connection_less()) {
    if (!s.queue_.push(p)) {
      ++counters_.queue_full;
      return Status::NoResource;
    }
    ++counters_.delivered;
    return Status::Ok;
  }
  if (s.backlog_n_ == kMaxConns) {
    ++counters_.conn_table_full;
    return Status::NoResource;
  }
  Connection* c = new_conn();
  if (c == nullptr) {
    return Status::NoResource;
  }
  c->peer = p.id.src;
  c->peer_port = p.id.sport;
  c->local_port = p.id.dport;
  c->prio = p.id.prio;
  c->flags = p.id.flags;
  c->last_us = now_us;
  (void)c->rx.push(p);  // fresh queue: cannot be full
  s.backlog_[s.backlog_n_++] = c;
  ++counters_.delivered;
  return Status::Ok;
}

Status Router::input(Packet& p, std::uint64_t now_us, IfCounters& c) {
  if (p.id.dst != cfg_.address && p.id.dst != max_address(cfg_.version)) {
    ++counters_.not_for_us;
    return Status::InvalidArgument;
  }
  if (!ok(check_trailers(p, cfg_.version, cfg_.security, c))) {
    ++counters_.rejected;
    return Status::Crc;
  }
  Connection* conn = find_conn(p.id.src, p.id.sport, p.id.dport);
  Socket* s = ports_[p.id.dport & port::kMax];
  if (conn != nullptr) {
    if (s != nullptr && !opts_ok(p, s->opts())) {
      ++counters_.rejected;
      return Status::InvalidArgument;
    }
    conn->last_us = now_us;
    if (!conn->rx.push(p)) {
      ++counters_.queue_full;
      return Status::NoResource;
    }
    ++counters_.delivered;
    return Status::Ok;
  }
  if (s != nullptr) {
    if (!opts_ok(p, s->opts())) {
      ++counters_.rejected;
      return Status::InvalidArgument;
    }
    return deliver_to_socket(*s, p, now_us);
  }
  if (services_ != nullptr && cfg_.services_enabled && p.id.dport <= port::kUptime) {
    return serve(p, now_us);
  }
  ++counters_.no_port;
  return Status::NotReady;
}

// Reply header as libcsp builds a server connection's idout: addresses and ports swapped,
// priority and flags of the request kept (so a CRC32/HMAC request gets a CRC32/HMAC reply).
Status Router::serve(const Packet& req, std::uint64_t now_us) {
  Packet reply;
  if (services_->handle(req, now_us, reply) != Status::Ok) {
    return Status::NotReady;
  }
  reply.id.prio = req.id.prio;
  reply.id.dst = req.id.src;
  reply.id.dport = req.id.sport;
  reply.id.sport = req.id.dport;
  reply.id.flags = req.id.flags;
  ++counters_.served;
  return sendto(reply);
}

Status Router::sendto(Packet& p, std::uint16_t via) {
  p.id.src = cfg_.address;
  const Status s = apply_trailers(p, cfg_.version, cfg_.security);
  if (!ok(s)) {
    return s;
  }
  return out_.transmit(p, via);
}

Connection* Router::accept(Socket& s) {
  if (s.backlog_n_ == 0) {
    return nullptr;
  }
  Connection* c = s.backlog_[0];
  for (std::size_t i = 1; i < s.backlog_n_; ++i) {
    s.backlog_[i - 1] = s.backlog_[i];
  }
  --s.backlog_n_;
  c->accepted = true;
  return c;
}

Connection* Router::connect(std::uint16_t dst, std::uint8_t dport, std::uint8_t prio,
                            std::uint8_t flg, std::uint64_t now_us) {
  Connection* c = new_conn();
  if (c == nullptr) {
    return nullptr;
  }
  // Ephemeral source ports cycle through 17..63, skipping ones in use.
  bool found = false;
  for (std::size_t tries = 0; tries <= port::kMax && !found; ++tries) {
    const std::uint8_t sp = next_ephemeral_;
    next_ephemeral_ =
        static_cast<std::uint8_t>(sp >= port::kMax ? kFirstEphemeralPort : sp + 1u);
    if (ports_[sp] == nullptr && find_conn(dst, dport, sp) == nullptr) {
      c->local_port = sp;
      found = true;
    }
  }
  if (!found) {
    c->open = false;
    return nullptr;
  }
  c->peer = dst;
  c->peer_port = dport;
  c->prio = prio;
  c->flags = flg;
  c->last_us = now_us;
  c->accepted = true;
  return c;
}

Status Router::send(Connection& conn, Packet& p, std::uint64_t now_us) {
  if (!conn.open) {
    return Status::NotReady;
  }
  conn.last_us = now_us;
  p.id.prio = conn.prio;
  p.id.dst = conn.peer;
  p.id.dport = conn.peer_port;
  p.id.sport = conn.local_port;
  p.id.flags = conn.flags;
  return sendto(p);
}

void Router::close(Connection& conn) {
  conn.open = false;
  conn.rx.clear();
}

void Router::tick(std::uint64_t now_us) {
  for (Connection& c : conns_) {
    if (c.open && now_us - c.last_us > cfg_.conn_idle_timeout_us) {
      ++counters_.conn_timeouts;
      // Purge it from any socket backlog so accept() never returns a closed connection.
      for (Socket* s : ports_) {
        if (s == nullptr) {
          continue;
        }
        std::size_t k = 0;
        for (std::size_t i = 0; i < s->backlog_n_; ++i) {
          if (s->backlog_[i] != &c) {
            s->backlog_[k++] = s->backlog_[i];
          }
        }
        s->backlog_n_ = k;
      }
      close(c);
    }
  }
}

}  // namespace adcs::csp
