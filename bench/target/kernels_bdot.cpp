// Detumble-chain kernels (issue D): what one 10 Hz control period costs on ADCS1 (Q fixed
// point) and on ADCS2 (float), from the magnetometer bytes to the PWM duties:
//   bdot_inputs      : the synthetic input bytes alone (bench overhead, subtract it)
//   bdot_decode_vote : decode two 6-byte HMC6343 responses, map to body axes, vote,
//                      counts -> B-dot field units
//   bdot_step        : Bdot<S>::step() (designed preset: k/|B|² gain, one division)
//   bdot_scale       : scale<S>() dipole -> duty
//   bdot_chain       : all of the above (one control period, excluding I2C/PWM transfers)
//   bdot_*_step_fast : decode_vote + step() in the fast-tumble branch (field turning ~0.3 rad
//                      per sample: cross-product Ḃ, no outlier window / SVF)
// Inputs: a field that moves by a few counts per call (integer triangle waves, no float on
// ADCS1), so the filter, outlier and gain paths all run; time advances 100 ms per call.
#include <cstdint>
#include <type_traits>

#include "bench/target/kernels.hpp"
#include "control/bdot/bdot.hpp"
#include "control/bdot/scaling.hpp"
#include "drivers/magnetometer/hmc6343.hpp"
#include "drivers/magnetometer/mag_units.hpp"
#include "drivers/magnetometer/mag_voter.hpp"

namespace adcs::bench {
namespace {

namespace cb = control::bdot;

template <class S>
struct ChainCtx {
  static constexpr cb::BdotConfig<S> kCfg = cb::BdotConfig<S>::designed();
  static constexpr cb::ScalingConfig<S> kScale = cb::ScalingConfig<S>::seed();
  cb::Bdot<S> bdot{};
  drivers::MagVoter voter{};
  drivers::Hmc6343Config mag_cfg{};
  std::int64_t m_q26 = drivers::uT_per_count_q26(100);
  cb::MagSample<S> sample{};
  cb::BdotOutput<S> out{};
  cb::CoilCommand cmd{};
  std::uint8_t bytes[2][6] = {};
  TimeUs t_us = 0;
  std::uint32_t k = 0;
  bool fast = false;  //!< inputs of a fast tumble (large steps every sample)
};

/// Triangle wave of amplitude a counts, period 4a calls.
std::int32_t tri(std::uint32_t k, std::int32_t a) {
  const std::int32_t p = static_cast<std::int32_t>(k % static_cast<std::uint32_t>(4 * a));
  return p < 2 * a ? p - a : 3 * a - p;
}

void put_be16(std::uint8_t* p, std::int32_t v) {
  const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(v));
  p[0] = static_cast<std::uint8_t>(u >> 8);
  p[1] = static_cast<std::uint8_t>(u & 0xFF);
}

template <class S>
void make_bytes(ChainCtx<S>& c) {
  ++c.k;
  // fast: ~100 counts (10 uT) per axis and sample on a ~300-count field (≈ 0.3 rad/sample)
  const std::uint32_t s = c.fast ? 100U : 1U;
  const std::int32_t v[3] = {200 + tri(s * c.k, 60 * static_cast<std::int32_t>(s > 1 ? 5 : 1)),
                             -50 + tri(s * (c.k + 17), 45 * static_cast<std::int32_t>(s > 1 ? 5 : 1)),
                             300 + tri(s * (c.k + 5), 30)};
  for (int u = 0; u < 2; ++u) {
    for (int i = 0; i < 3; ++i) {
      put_be16(&c.bytes[u][2 * i], v[i] + u);  // unit B one count off: they agree
    }
  }
  c.t_us += 100000;
}

template <class S>
typename cb::Num<S>::Field to_field(const ChainCtx<S>& c, std::int32_t counts) {
  if constexpr (std::is_same_v<S, float>) {
    return drivers::counts_to_uT(counts, c.mag_cfg.lsb_nT);
  } else {
    return drivers::counts_to_uT_q16(counts, c.m_q26);
  }
}

template <class S>
void decode_vote(ChainCtx<S>& c) {
  drivers::MagCounts m[2];
  for (int u = 0; u < 2; ++u) {
    std::int16_t raw[3];
    drivers::Hmc6343::decode(c.bytes[u], raw);
    m[u].valid = drivers::Hmc6343::to_body(c.mag_cfg, raw, m[u].b_B);
    m[u].t_us = c.t_us;
  }
  const drivers::MagCounts v = c.voter.vote(m[0], m[1]);
  for (int i = 0; i < 3; ++i) {
    c.sample.b_B_uT[i] = to_field(c, v.b_B[i]);
  }
  c.sample.valid = v.valid;
}

template <class S>
void k_inputs(void* ctx) {
  auto& c = *static_cast<ChainCtx<S>*>(ctx);
  make_bytes(c);
  do_not_optimize(c.bytes);
}

template <class S>
void k_decode_vote(void* ctx) {
  auto& c = *static_cast<ChainCtx<S>*>(ctx);
  make_bytes(c);
  decode_vote(c);
  do_not_optimize(c.sample);
}

template <class S>
void k_step(void* ctx) {
  auto& c = *static_cast<ChainCtx<S>*>(ctx);
  make_bytes(c);
  decode_vote(c);
  c.out = c.bdot.step(c.sample, c.t_us);
  do_not_optimize(c.out);
}

template <class S>
void k_scale(void* ctx) {
  auto& c = *static_cast<ChainCtx<S>*>(ctx);
  c.cmd = cb::scale<S>(c.out.m_B.value, ChainCtx<S>::kScale);
  do_not_optimize(c.cmd);
}

template <class S>
void k_chain(void* ctx) {
  auto& c = *static_cast<ChainCtx<S>*>(ctx);
  make_bytes(c);
  decode_vote(c);
  c.out = c.bdot.step(c.sample, c.t_us);
  c.cmd = cb::scale<S>(c.out.m_B.value, ChainCtx<S>::kScale);
  do_not_optimize(c.cmd);
}

template <class S>
void run_fast_step(TargetBench& b, const char* name) {
  static ChainCtx<S> c;
  c.fast = true;
  if (c.bdot.configure(ChainCtx<S>::kCfg) != Status::Ok) {
    return;
  }
  for (int i = 0; i < 8; ++i) {  // enter the fast branch (4 large steps in a row) before timing
    k_step<S>(&c);
  }
  if (!c.out.fast_tumble) {
    return;  // not in the branch: no number rather than a wrong one
  }
  b.run({name, &k_step<S>, &c, 200});
}

template <class S>
void run_chain(TargetBench& b, const char* const names[5]) {
  static ChainCtx<S> c;  // static: too large for the ADCS1 stack
  if (c.bdot.configure(ChainCtx<S>::kCfg) != Status::Ok) {
    return;
  }
  // make_bytes() (the synthetic input, not flight code) is in every kernel but scale;
  // *_inputs measures it alone: subtract it, and decode_vote from decode_vote_step for step().
  b.run({names[0], &k_inputs<S>, &c, 200});
  b.run({names[1], &k_decode_vote<S>, &c, 200});
  b.run({names[2], &k_step<S>, &c, 200});
  b.run({names[3], &k_scale<S>, &c, 200});
  b.run({names[4], &k_chain<S>, &c, 200});
}

}  // namespace

void run_bdot_kernels(TargetBench& b) {
  static const char* const kFixed[5] = {"bdot_q_inputs", "bdot_q_decode_vote", "bdot_q_decode_vote_step",
                                        "bdot_q_scale", "bdot_q_chain"};
  run_chain<cb::QB>(b, kFixed);
  run_fast_step<cb::QB>(b, "bdot_q_decode_vote_step_fast");
#if defined(ADCS_BOARD_ADCS2)
  static const char* const kFloat[5] = {"bdot_f_inputs", "bdot_f_decode_vote", "bdot_f_decode_vote_step",
                                        "bdot_f_scale", "bdot_f_chain"};
  run_chain<float>(b, kFloat);
  run_fast_step<float>(b, "bdot_f_decode_vote_step_fast");
#endif
}

}  // namespace adcs::bench
