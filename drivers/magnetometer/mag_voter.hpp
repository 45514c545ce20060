// Dual-magnetometer selection (seed 001 §3.5.2: each MCU has two 3-axis magnetometers on
// separate interfaces, "robustness towards I2C bus-errors" and cross-comparison).
// Integer only (body-axes counts), the same code on both boards.
//
//   both valid, max-axis |a − b| <= agree_counts      -> average (or unit A if !average)
//   both valid, disagree                               -> the unit closer to the last
//        output (history, if younger than history_max_age_us) when that unit is within
//        history_counts of it; the other unit is blamed. No usable history or neither
//        close: invalid output (disagree_unresolved).
//   one valid                                          -> that one (single)
//   none valid                                         -> invalid (none)
//
// A stuck or dead unit is already invalid from its driver (Hmc6343 stuck/range/Io checks),
// so "one dead -> use the other" is the single case.
#pragma once
#include <cstdint>

#include "drivers/magnetometer/hmc6343.hpp"

namespace adcs::drivers {

// Defaults sized for the seed's magnetometer noise (3° angular σ, seed 001 §4.6.1: about
// 2 uT per axis at 36 uT; two units differ by σ_d ≈ 2.7 uT per axis): 15 uT is 5.6 σ_d, so
// only gross faults (spikes, offsets, wrong axis) disagree. Tighten with the real noise.
struct MagVoterConfig {
  std::int32_t agree_counts = 150;     //!< [counts] 15 uT: two healthy units agree within this
  std::int32_t history_counts = 200;   //!< [counts] 20 uT: max step from the last output
  std::uint32_t history_max_age_us = 300000;  //!< [us] older history is not trusted
  bool average = true;                 //!< agree: average (true) or take unit A (false)
};

enum class MagVote : std::uint8_t {
  kAverage,       //!< both agree, averaged
  kPrimary,       //!< both agree, unit A taken
  kSingleA,       //!< only A valid
  kSingleB,       //!< only B valid
  kPickedA,       //!< disagreement resolved by history: A
  kPickedB,       //!< disagreement resolved by history: B
  kUnresolved,    //!< disagreement, no decision: invalid
  kNone,          //!< no valid unit: invalid
};

struct MagVoterFaults {
  std::uint32_t agree = 0;
  std::uint32_t single = 0;               //!< one unit missing/invalid
  std::uint32_t disagree_resolved = 0;
  std::uint32_t disagree_unresolved = 0;
  std::uint32_t none = 0;                 //!< no valid unit
  std::uint32_t blamed[2] = {0, 0};       //!< unit rejected in a resolved disagreement
};

class MagVoter {
 public:
  explicit MagVoter(const MagVoterConfig& cfg = {}) : cfg_(cfg) {}

  /// Combines the samples of units A and B of one period. The output's t_us is the newer
  /// valid input time; error is kNone when valid.
  MagCounts vote(const MagCounts& a, const MagCounts& b);

  MagVote last_vote() const { return vote_; }
  const MagVoterFaults& faults() const { return faults_; }
  const MagVoterConfig& config() const { return cfg_; }
  void reset_history() { have_last_ = false; }

  /// max_i |a_i − b_i| (saturating at INT32_MAX).
  static std::int32_t max_axis_diff(const std::int32_t a[3], const std::int32_t b[3]);

 private:
  MagCounts pick(const MagCounts& a, const MagCounts& b);
  MagCounts remember(const MagCounts& m);

  MagVoterConfig cfg_;
  MagVoterFaults faults_{};
  MagVote vote_ = MagVote::kNone;
  MagCounts last_{};
  bool have_last_ = false;
};

}  // namespace adcs::drivers
