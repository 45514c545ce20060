#include "drivers/magnetometer/mag_voter.hpp"

namespace adcs::drivers {

std::int32_t MagVoter::max_axis_diff(const std::int32_t a[3], const std::int32_t b[3]) {
  std::int64_t m = 0;
  for (int i = 0; i < 3; ++i) {
    std::int64_t d = std::int64_t{a[i]} - b[i];
    d = d < 0 ? -d : d;
    m = d > m ? d : m;
  }
  return m > 0x7FFFFFFF ? 0x7FFFFFFF : static_cast<std::int32_t>(m);
}

MagCounts MagVoter::remember(const MagCounts& m) {
  if (m.valid) {
    last_ = m;
    have_last_ = true;
  }
  return m;
}

MagCounts MagVoter::pick(const MagCounts& a, const MagCounts& b) {
  const TimeUs t = a.t_us > b.t_us ? a.t_us : b.t_us;
  const bool fresh = have_last_ && t >= last_.t_us && t - last_.t_us <= cfg_.history_max_age_us;
  if (fresh) {
    const std::int32_t da = max_axis_diff(a.b_B, last_.b_B);
    const std::int32_t db = max_axis_diff(b.b_B, last_.b_B);
    const bool a_wins = da <= db;
    if ((a_wins ? da : db) <= cfg_.history_counts) {
      ++faults_.disagree_resolved;
      ++faults_.blamed[a_wins ? 1 : 0];
      vote_ = a_wins ? MagVote::kPickedA : MagVote::kPickedB;
      return a_wins ? a : b;
    }
  }
  ++faults_.disagree_unresolved;
  vote_ = MagVote::kUnresolved;
  MagCounts out{};
  out.t_us = t;
  out.error = MagError::kRange;
  return out;
}

MagCounts MagVoter::vote(const MagCounts& a, const MagCounts& b) {
  if (!a.valid && !b.valid) {
    ++faults_.none;
    vote_ = MagVote::kNone;
    MagCounts out{};
    out.t_us = a.t_us > b.t_us ? a.t_us : b.t_us;
    out.error = a.error != MagError::kAbsent ? a.error : b.error;
    return out;
  }
  if (a.valid != b.valid) {
    ++faults_.single;
    vote_ = a.valid ? MagVote::kSingleA : MagVote::kSingleB;
    return remember(a.valid ? a : b);
  }
  if (max_axis_diff(a.b_B, b.b_B) > cfg_.agree_counts) {
    return remember(pick(a, b));
  }
  ++faults_.agree;
  if (!cfg_.average) {
    vote_ = MagVote::kPrimary;
    return remember(a);
  }
  vote_ = MagVote::kAverage;
  MagCounts out = a;
  for (int i = 0; i < 3; ++i) {
    const std::int32_t s = a.b_B[i] + b.b_B[i];  // |counts| < 2^15: no overflow
    out.b_B[i] = s >= 0 ? (s + 1) / 2 : -((-s + 1) / 2);  // round half away from zero
  }
  out.t_us = a.t_us > b.t_us ? a.t_us : b.t_us;
  return remember(out);
}

}  // namespace adcs::drivers
