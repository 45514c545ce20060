#include "host_sim/bus/sim_can_bus.hpp"

#include "host_sim/bus/can_bit_timing.hpp"

namespace adcs::sim {

Status SimCanEndpoint::send(const hal::CanFrame& frame) {
  if (bus_off_) {
    return Status::Io;
  }
  if (frame.id > 0x1FFFFFFFu || frame.dlc > 8u) {
    return Status::InvalidArgument;
  }
  if (tx_.size() >= bus_.cfg_.tx_depth) {
    return Status::Busy;
  }
  tx_.push_back(Pending{frame, bus_.now_ns_});
  return Status::Ok;
}

Status SimCanEndpoint::receive(hal::CanFrame& frame) {
  if (rx_.empty()) {
    return Status::NotReady;
  }
  frame = rx_.front().frame;
  rx_.pop_front();
  return Status::Ok;
}

hal::CanErrorCounters SimCanEndpoint::error_counters() const {
  hal::CanErrorCounters c;
  if (bus_off_) {
    c.tec = 255;
    c.state = hal::CanBusState::BusOff;
  }
  return c;
}

void SimCanEndpoint::request_recovery() { ++recovery_requests_; }

void SimCanEndpoint::set_bus_off(bool off) {
  bus_off_ = off;
  if (off) {
    tx_.clear();
  }
}

std::uint64_t SimCanEndpoint::oldest_rx_time_ns() const {
  return rx_.empty() ? 0u : rx_.front().t_ns;
}

SimCanBus::SimCanBus(const SimCanBusConfig& cfg) : cfg_(cfg) {
  if (cfg_.bitrate_bps == 0u) {
    cfg_.bitrate_bps = 1000000u;
  }
}

SimCanEndpoint& SimCanBus::attach(const std::string& name) {
  nodes_.push_back(std::unique_ptr<SimCanEndpoint>(new SimCanEndpoint(*this, name)));
  return *nodes_.back();
}

std::uint64_t SimCanBus::bits_to_ns(std::uint64_t n) const {
  return (n * 1000000000ull + cfg_.bitrate_bps - 1u) / cfg_.bitrate_bps;
}

std::size_t SimCanBus::frame_bits(const hal::CanFrame& f, std::size_t* stuff) const {
  if (cfg_.worst_case_stuffing) {
    const std::size_t total = can_frame_bits_worst(f.dlc);
    *stuff = total - (kCanExtStuffableBase + kCanTrailerBits + 8u * f.dlc);
    return total;
  }
  const CanFrameBits b = can_frame_bits(f);
  *stuff = b.stuff_bits;
  return b.total;
}

std::uint64_t SimCanBus::frame_time_ns(const hal::CanFrame& f) const {
  std::size_t stuff = 0;
  return bits_to_ns(frame_bits(f, &stuff));
}

int SimCanBus::arbitrate(std::uint64_t t_ns) {
  int winner = -1;
  std::size_t contenders = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const auto& q = nodes_[i]->tx_;
    if (q.empty() || q.front().t_ns > t_ns) {
      continue;
    }
    ++contenders;
    if (winner < 0 || q.front().frame.id < nodes_[static_cast<std::size_t>(winner)]->tx_.front().frame.id) {
      winner = static_cast<int>(i);
    }
  }
  if (contenders > 1u) {
    stats_.arbitrations_lost += contenders - 1u;
  }
  return winner;
}

void SimCanBus::advance_to(std::uint64_t t_ns) {
  if (t_ns < now_ns_) {
    return;
  }
  for (;;) {
    // Earliest instant the bus is idle with some head frame pending.
    std::uint64_t start = UINT64_MAX;
    for (const auto& n : nodes_) {
      if (!n->tx_.empty()) {
        const std::uint64_t s = n->tx_.front().t_ns > free_at_ns_ ? n->tx_.front().t_ns : free_at_ns_;
        start = s < start ? s : start;
      }
    }
    if (start == UINT64_MAX || start > t_ns) {
      break;
    }
    const std::size_t lost_before = stats_.arbitrations_lost;
    const int w = arbitrate(start);
    SimCanEndpoint& tx = *nodes_[static_cast<std::size_t>(w)];
    const hal::CanFrame f = tx.tx_.front().frame;
    std::size_t stuff = 0;
    const std::size_t bits = frame_bits(f, &stuff);
    const std::uint64_t eof_ns = start + bits_to_ns(bits - kCanIfsBits);
    if (eof_ns > t_ns) {
      stats_.arbitrations_lost = lost_before;  // decided again when time reaches the EOF
      break;
    }
    tx.tx_.pop_front();
    ++tx.tx_frames_;
    for (auto& n : nodes_) {
      if (n.get() == &tx) {
        continue;
      }
      if (n->rx_.size() >= cfg_.rx_depth) {
        ++n->rx_overflows_;
        continue;
      }
      n->rx_.push_back(SimCanEndpoint::Pending{f, eof_ns});
      ++n->rx_frames_;
    }
    free_at_ns_ = start + bits_to_ns(bits);
    ++stats_.frames;
    stats_.bits += bits;
    stats_.stuff_bits += stuff;
    stats_.busy_ns += free_at_ns_ - start;
  }
  now_ns_ = t_ns;
}

}  // namespace adcs::sim
