// Parameter store: triple copies with CRC (seed 001 App. H.1.1), repair, scrubbing, atomic
// updates under torn page writes, security records that never default.
#include "modes/param_store.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "modes/adcs_params.hpp"
#include "modes/crc32.hpp"
#include "estimation/sgp4/tle.hpp"
#include "tests/support/tle_fixture.hpp"
#include "tests/support/verify.hpp"
#include "tests/unit/modes/fake_eeprom.hpp"

namespace adcs::modes {
namespace {

using Bytes = std::vector<std::uint8_t>;
using fakes::FakeEeprom;

Bytes get(const ParamStore& s, std::size_t idx) {
  Bytes b(adcs_record_specs()[idx].size);
  EXPECT_EQ(s.read(idx, b.data(), b.size()), Status::Ok);
  return b;
}

Bytes random_payload(std::mt19937_64& rng, std::size_t n) {
  Bytes b(n);
  for (auto& x : b) x = static_cast<std::uint8_t>(rng());
  return b;
}

TEST(Crc32, CheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(s), 9), 0xCBF43926U);  // CRC-32/ISO-HDLC
}

TEST(AdcsParams, RoundTripAndRanges) {
  ConfigParams c;
  EXPECT_EQ(validate(c), Status::Ok);
  c.omega_hys2_mdps = 1234;
  c.ref_q15[1][3] = -5;
  c.drivers_enabled = 0x1FF;
  std::uint8_t b[kConfigSize];
  encode(c, b);
  const ConfigParams d = decode_config(b);
  EXPECT_EQ(d.omega_hys2_mdps, 1234);
  EXPECT_EQ(d.ref_q15[1][3], -5);
  EXPECT_EQ(d.drivers_enabled, 0x1FF);
  EXPECT_EQ(d.ref_lon_e7[0], -517214000);
  ConfigParams bad = c;
  bad.default_adcs = 3;
  EXPECT_EQ(validate(bad), Status::OutOfRange);
  bad = c;
  bad.start_delay_s = 1799;
  EXPECT_EQ(validate(bad), Status::OutOfRange);
  bad = c;
  bad.omega_hys1_mdps = bad.omega_hys3_mdps;
  EXPECT_EQ(validate(bad), Status::OutOfRange);
  bad = c;
  bad.drivers_enabled = 0x200;  // driver 10 does not exist (Table H.1: 1..9)
  EXPECT_EQ(validate(bad), Status::OutOfRange);

  ModePersist p;
  p.boot_elapsed_s = 1799;
  p.boot_count = 65535;
  p.detumble_started = 1;
  p.last_uptime_s = 300;
  p.short_boot_streak = 2;
  std::uint8_t pb[kBootSize];
  encode(p, pb);
  const ModePersist q = decode_boot(pb);
  EXPECT_EQ(q.boot_elapsed_s, 1799U);
  EXPECT_EQ(q.boot_count, 65535);
  EXPECT_EQ(q.short_boot_streak, 2);
  ReplayRecord r{0x0123456789ABCDEFULL};
  std::uint8_t rb[kReplaySize];
  encode(r, rb);
  EXPECT_EQ(decode_replay(rb).last_seq, 0x0123456789ABCDEFULL);
  const ModeConfig mc = to_mode_config(c, ModeConfig{});
  EXPECT_EQ(mc.omega_hys2_mdps, 1234);
  EXPECT_EQ(validate(mc), Status::Ok);
}

TEST(ParamStore, BlankFirstBootGivesDefaults) {
  FakeEeprom e;
  ParamStore s(e, adcs_record_specs(), kRecCount);
  ASSERT_EQ(s.init(), Status::Ok);
  for (std::size_t i = 0; i < kRecCount; ++i) EXPECT_EQ(s.state(i), RecordState::Blank);
  EXPECT_FALSE(s.security_lost());
  const ConfigParams c = decode_config(get(s, kRecConfig).data());
  EXPECT_EQ(c.default_adcs, 1);          // Table H.2 defaults
  EXPECT_EQ(c.diagnostics, 1);
  EXPECT_EQ(c.drivers_enabled, 0x0007);  // drivers 1-3 enabled, 4-9 disabled
  EXPECT_EQ(c.magnetorquer_set, 1);
  EXPECT_EQ(decode_key(get(s, kRecKey).data()).key_set, 0);
  EXPECT_TRUE(s.events().empty()) << "a blank store is not an error";
  // Second boot: everything Ok, nothing rewritten.
  const std::uint64_t w = e.writes();
  ParamStore s2(e, adcs_record_specs(), kRecCount);
  ASSERT_EQ(s2.init(), Status::Ok);
  EXPECT_EQ(e.writes(), w);
  for (std::size_t i = 0; i < kRecCount; ++i) EXPECT_EQ(s2.state(i), RecordState::Ok);
}

TEST(ParamStore, WritePersistsAndSecretIsNotPublic) {
  FakeEeprom e;
  ParamStore s(e, adcs_record_specs(), kRecCount);
  ASSERT_EQ(s.init(), Status::Ok);
  KeyRecord k;
  k.key[0] = 0x42;
  k.key_set = 1;
  std::uint8_t kb[kKeyRecSize];
  encode(k, kb);
  ASSERT_EQ(s.write(kRecKey, kb, sizeof kb), Status::Ok);
  EXPECT_EQ(s.read_public(kRecKey, kb, sizeof kb), Status::Unsupported);
  std::uint8_t cb[kConfigSize];
  EXPECT_EQ(s.read_public(kRecConfig, cb, sizeof cb), Status::Ok);
  EXPECT_EQ(s.write(kRecKey, kb, sizeof kb - 1), Status::InvalidArgument);
  ParamStore s2(e, adcs_record_specs(), kRecCount);
  ASSERT_EQ(s2.init(), Status::Ok);
  EXPECT_EQ(decode_key(get(s2, kRecKey).data()).key[0], 0x42);
  EXPECT_EQ(s2.sequence(kRecKey), s.sequence(kRecKey));
  // Two pages per copy for the 56-byte config record on 64-byte pages.
  EXPECT_EQ(s.copy_offset(kRecConfig, 1) - s.copy_offset(kRecConfig, 0), 128U);
}

TEST(ParamStore, LayoutMustFit) {
  FakeEeprom e(64, 26);  // needs 27 pages (the TLE record: three copies of 152 B, 3 pages each)
  ParamStore s(e, adcs_record_specs(), kRecCount);
  EXPECT_EQ(s.init(), Status::NoResource);
}

// Acceptance: random single-bit flips, each followed by a read (vote) and a scrub.
TEST(ParamStore, RandomSingleBitFlipsAreRepairedAndReported) {
  const long n = adcs::test::scaled(10000L, 1000000L);
  FakeEeprom e;
  ParamStore s(e, adcs_record_specs(), kRecCount);
  ASSERT_EQ(s.init(), Status::Ok);
  std::mt19937_64 rng(7);
  std::vector<Bytes> truth(kRecCount);
  for (std::size_t i = 0; i < kRecCount; ++i) {
    truth[i] = random_payload(rng, adcs_record_specs()[i].size);
    ASSERT_EQ(s.write(i, truth[i].data(), truth[i].size()), Status::Ok);
  }
  long wrong = 0, repaired = 0, reported = 0;
  std::uint8_t out[kMaxRecordSize];
  for (long it = 0; it < n; ++it) {
    const std::size_t r = rng() % kRecCount, c = rng() % kCopies;
    const std::size_t off = s.copy_offset(r, c) + rng() % s.copy_length(r);
    e.flip(off, static_cast<int>(rng() % 8));
    Vote v;
    ASSERT_EQ(s.vote(r, v, out), Status::Ok);
    if (!v.have_value || std::memcmp(out, truth[r].data(), truth[r].size()) != 0) ++wrong;
    ASSERT_EQ(s.scrub_record(r), Status::Ok);
    StoreEvent ev;
    int events = 0;
    while (s.events().pop(ev)) {
      ++events;
      if (ev.kind == StoreEventKind::CopyRepairedCrc && ev.record == r && ev.copy == c) ++reported;
    }
    EXPECT_EQ(events, 1);
    ASSERT_EQ(s.vote(r, v, out), Status::Ok);
    if (v.good_mask == 0x7) ++repaired;
    if (it % 97 == 0) {  // values change now and then
      const std::size_t w = rng() % kRecCount;
      truth[w] = random_payload(rng, truth[w].size());
      ASSERT_EQ(s.write(w, truth[w].data(), truth[w].size()), Status::Ok);
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(repaired, n);
  EXPECT_EQ(reported, n);
  std::printf("bit flips: %ld, wrong %ld, repaired %ld, reported %ld\n", n, wrong, repaired, reported);
  adcs::test::report("F.store.single_flip_wrong_values", static_cast<double>(wrong), "", "0", wrong == 0);
  adcs::test::report("F.store.single_flip_repaired", 100.0 * repaired / n, "%", "100 %", repaired == n);
}

// Flips accumulated in two copies of one record: the third copy carries the value; with all
// three damaged the value is never wrong (defaults, or "security lost").
TEST(ParamStore, AccumulatedFlipsNeverGiveAWrongValue) {
  std::mt19937_64 rng(11);
  const int trials = adcs::test::scaled(2000, 20000);
  long wrong = 0, detected_all3 = 0;
  for (int t = 0; t < trials; ++t) {
    FakeEeprom e;
    ParamStore s(e, adcs_record_specs(), kRecCount);
    ASSERT_EQ(s.init(), Status::Ok);
    const std::size_t r = rng() % kRecCount;
    const Bytes val = random_payload(rng, adcs_record_specs()[r].size);
    ASSERT_EQ(s.write(r, val.data(), val.size()), Status::Ok);
    const bool all3 = t % 2 == 1;
    for (std::size_t c = 0; c < (all3 ? 3U : 2U); ++c) {
      const int flips = 1 + static_cast<int>(rng() % 8);
      for (int f = 0; f < flips; ++f) {
        e.flip(s.copy_offset(r, c) + rng() % s.copy_length(r), static_cast<int>(rng() % 8));
      }
    }
    ParamStore s2(e, adcs_record_specs(), kRecCount);
    (void)s2.init();
    const bool security = (adcs_record_specs()[r].flags & kRecSecurity) != 0;
    Bytes got(val.size());
    const Status rs = s2.read(r, got.data(), got.size());
    if (got == val && rs == Status::Ok) continue;  // repaired from a surviving copy
    // Otherwise the store must say so.
    if (security) {
      if (!(rs == Status::Crc && s2.security_lost() && s2.state(r) == RecordState::SecurityLost)) ++wrong;
    } else {
      const auto* d = adcs_record_specs()[r].defaults;
      if (!(s2.state(r) == RecordState::DefaultsLoaded && std::memcmp(got.data(), d, got.size()) == 0)) {
        ++wrong;
      }
    }
    if (all3) ++detected_all3;
    if (!all3) ++wrong;  // with one intact copy the value must have come back
  }
  EXPECT_EQ(wrong, 0);
  std::printf("accumulated flips: %d trials, %ld with all three copies hit detected\n", trials, detected_all3);
  adcs::test::report("F.store.two_copy_flips_wrong_values", static_cast<double>(wrong), "", "0", wrong == 0);
}

TEST(ParamStore, SecurityLostUntilRekeyed) {
  FakeEeprom e;
  {
    ParamStore s(e, adcs_record_specs(), kRecCount);
    ASSERT_EQ(s.init(), Status::Ok);
    KeyRecord k;
    k.key_set = 1;
    std::uint8_t kb[kKeyRecSize];
    encode(k, kb);
    ASSERT_EQ(s.write(kRecKey, kb, sizeof kb), Status::Ok);
    for (std::size_t c = 0; c < kCopies; ++c) e.flip(s.copy_offset(kRecKey, c) + 12, 3);
  }
  ParamStore s(e, adcs_record_specs(), kRecCount);
  EXPECT_EQ(s.init(), Status::Crc);
  EXPECT_TRUE(s.security_lost());
  std::uint8_t kb[kKeyRecSize];
  EXPECT_EQ(s.read(kRecKey, kb, sizeof kb), Status::Crc);
  StoreEvent ev;
  bool lost_event = false;
  while (s.events().pop(ev)) lost_event = lost_event || ev.kind == StoreEventKind::SecurityLost;
  EXPECT_TRUE(lost_event);
  EXPECT_EQ(s.scrub_record(kRecKey), Status::Crc) << "scrubbing does not invent a key";
  KeyRecord k;
  k.key_set = 1;
  k.key_id = 2;
  encode(k, kb);
  ASSERT_EQ(s.write(kRecKey, kb, sizeof kb), Status::Ok);
  EXPECT_FALSE(s.security_lost());
}

TEST(ParamStore, VersionMismatchFallsBackToDefaults) {
  FakeEeprom e;
  std::array<RecordSpec, kRecCount> specs{};
  for (std::size_t i = 0; i < kRecCount; ++i) specs[i] = adcs_record_specs()[i];
  {
    ParamStore s(e, specs.data(), kRecCount);
    ASSERT_EQ(s.init(), Status::Ok);
    Bytes v(kConfigSize, 0x11);
    ASSERT_EQ(s.write(kRecConfig, v.data(), v.size()), Status::Ok);
  }
  specs[kRecConfig].version = 2;  // new firmware with a new layout
  ParamStore s(e, specs.data(), kRecCount);
  ASSERT_EQ(s.init(), Status::Ok);
  EXPECT_EQ(s.state(kRecConfig), RecordState::DefaultsLoaded);
  EXPECT_EQ(decode_config(get(s, kRecConfig).data()).default_adcs, 1);
}

TEST(ParamStore, ScrubStepIsOneRecordPerCall) {
  FakeEeprom e;
  ParamStore s(e, adcs_record_specs(), kRecCount);
  ASSERT_EQ(s.init(), Status::Ok);
  e.flip(s.copy_offset(0, 1) + 3, 0);
  e.flip(s.copy_offset(3, 2) + 3, 0);
  ASSERT_EQ(s.scrub_step(), Status::Ok);  // record 0
  Vote v;
  std::uint8_t out[kMaxRecordSize];
  ASSERT_EQ(s.vote(0, v, out), Status::Ok);
  EXPECT_EQ(v.good_mask, 0x7);
  ASSERT_EQ(s.vote(3, v, out), Status::Ok);
  EXPECT_EQ(v.good_mask, 0x3) << "record 3 not yet scrubbed";
  for (int i = 0; i < 3; ++i) ASSERT_EQ(s.scrub_step(), Status::Ok);
  ASSERT_EQ(s.vote(3, v, out), Status::Ok);
  EXPECT_EQ(v.good_mask, 0x7);
  EXPECT_EQ(s.events().size(), 2U);
}

// Acceptance: a power cut at every page-write position of a 1,000-update script, each from a
// snapshot taken before that update: afterwards every value is the old or the new one.
TEST(ParamStore, PowerCutAtEveryPageWriteKeepsOldOrNew) {
  const int updates = 1000;
  const int stride = adcs::test::scaled(25, 1);
  std::mt19937_64 rng(3);
  FakeEeprom e;
  ParamStore s(e, adcs_record_specs(), kRecCount);
  ASSERT_EQ(s.init(), Status::Ok);
  struct Step {
    Bytes image;                // EEPROM before the update
    std::vector<Bytes> before;  // all values before
    std::size_t rec;
    Bytes value;
    std::uint64_t writes;       // page writes of this update
  };
  std::vector<Step> script;
  std::vector<Bytes> truth(kRecCount);
  for (std::size_t i = 0; i < kRecCount; ++i) truth[i] = get(s, i);
  for (int u = 0; u < updates; ++u) {
    Step st;
    st.image = e.raw();
    st.before = truth;
    st.rec = rng() % kRecCount;
    st.value = random_payload(rng, truth[st.rec].size());
    const std::uint64_t w0 = e.writes();
    ASSERT_EQ(s.write(st.rec, st.value.data(), st.value.size()), Status::Ok);
    st.writes = e.writes() - w0;
    truth[st.rec] = st.value;
    script.push_back(std::move(st));
  }
  long cases = 0, bad = 0, took_new = 0, not_converged = 0;
  const std::size_t cut_bytes[] = {0, 1, 9, 31, 63};
  for (int u = 0; u < updates; u += stride) {
    const Step& st = script[static_cast<std::size_t>(u)];
    for (std::uint64_t j = 0; j < st.writes; ++j) {
      for (std::size_t b : cut_bytes) {
        FakeEeprom f;
        f.raw() = st.image;
        {
          ParamStore a(f, adcs_record_specs(), kRecCount);
          ASSERT_EQ(a.init(), Status::Ok);
          f.arm_cut(static_cast<std::size_t>(j), b);
          EXPECT_EQ(a.write(st.rec, st.value.data(), st.value.size()), Status::Io);
        }
        f.revive();
        ParamStore r(f, adcs_record_specs(), kRecCount);
        ASSERT_EQ(r.init(), Status::Ok);  // reboot after the cut
        ++cases;
        for (std::size_t i = 0; i < kRecCount; ++i) {
          const Bytes got = get(r, i);
          if (i == st.rec) {
            if (got == st.value) {
              ++took_new;
            } else if (got != st.before[i]) {
              ++bad;
            }
          } else if (got != st.before[i]) {
            ++bad;
          }
          Vote v;
          std::uint8_t out[kMaxRecordSize];
          ASSERT_EQ(r.vote(i, v, out), Status::Ok);
          if (v.good_mask != 0x7) ++not_converged;
        }
      }
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(not_converged, 0) << "init repairs the torn copy";
  EXPECT_GT(took_new, 0);
  std::printf("power cuts: %ld cases, %ld read the new value, %ld wrong\n", cases, took_new, bad);
  adcs::test::report("F.store.torn_write_wrong_values", static_cast<double>(bad), "", "0 (old or new)", bad == 0);
}

// ADCS_TLE record (kRecTle, 138 B: three pages per copy): a power cut at every page write and
// at every byte of that page (0..63) while TLE B replaces TLE A -> after the reboot the record
// is A or B, both copies of the others intact, and what is read parses strictly.
TEST(ParamStore, TornTleUpdateLeavesOldOrNewTle) {
  const auto a = adcs::test::tle_bytes(adcs::test::kTleA1, adcs::test::kTleA2);
  const auto b = adcs::test::tle_bytes(adcs::test::kTleB1, adcs::test::kTleB2);
  FakeEeprom e;
  ParamStore s(e, adcs_record_specs(), kRecCount);
  ASSERT_EQ(s.init(), Status::Ok);
  ASSERT_EQ(s.write(kRecTle, a.data(), a.size()), Status::Ok);
  const Bytes image = e.raw();  // TLE A stored
  const std::uint64_t w0 = e.writes();
  ASSERT_EQ(s.write(kRecTle, b.data(), b.size()), Status::Ok);
  const std::uint64_t writes = e.writes() - w0;
  ASSERT_EQ(writes, 9U) << "3 copies x 3 pages";
  long cases = 0, old_tle = 0, new_tle = 0, bad = 0;
  for (std::uint64_t j = 0; j < writes; ++j) {
    for (std::size_t cut = 0; cut < 64; ++cut) {
      FakeEeprom f;
      f.raw() = image;
      {
        ParamStore w(f, adcs_record_specs(), kRecCount);
        ASSERT_EQ(w.init(), Status::Ok);
        f.arm_cut(static_cast<std::size_t>(j), cut);
        EXPECT_EQ(w.write(kRecTle, b.data(), b.size()), Status::Io);
      }
      f.revive();
      ParamStore r(f, adcs_record_specs(), kRecCount);
      ASSERT_EQ(r.init(), Status::Ok);
      ++cases;
      TleRecord t;
      ASSERT_EQ(r.read(kRecTle, t.lines, sizeof t.lines), Status::Ok);
      const bool is_a = std::memcmp(t.lines, a.data(), a.size()) == 0;
      const bool is_b = std::memcmp(t.lines, b.data(), b.size()) == 0;
      old_tle += is_a ? 1 : 0;
      new_tle += is_b ? 1 : 0;
      char l1[70] = {}, l2[70] = {};
      std::memcpy(l1, t.lines, 69);
      std::memcpy(l2, t.lines + 69, 69);
      est::Tle parsed;
      if ((!is_a && !is_b) || !t.present() || !est::parse_tle(l1, l2, parsed).ok()) ++bad;
      Vote v;
      std::uint8_t out[kMaxRecordSize];
      ASSERT_EQ(r.vote(kRecTle, v, out), Status::Ok);
      EXPECT_EQ(v.good_mask, 0x7) << "init repaired the torn copy";
      EXPECT_EQ(r.state(kRecConfig), RecordState::Ok);
    }
  }
  EXPECT_EQ(cases, 9 * 64);
  EXPECT_EQ(bad, 0);
  EXPECT_GT(old_tle, 0);
  EXPECT_GT(new_tle, 0);
  std::printf("torn TLE updates: %ld cuts, %ld old TLE, %ld updated TLE, %ld wrong\n", cases, old_tle, new_tle, bad);
}

TEST(ParamStore, BootRecordThroughModeMachine) {
  FakeEeprom e;
  ModePersist p;
  {
    ParamStore s(e, adcs_record_specs(), kRecCount);
    ASSERT_EQ(s.init(), Status::Ok);
    ModeMachine m(ModeConfig{});
    m.power_on(0, ResetCause::PowerOn, decode_boot(get(s, kRecBoot).data()));
    StepInput in;
    in.diag = DiagResult::Pass;
    for (std::uint64_t t = 100; t <= 65000; t += 100) {
      in.t_ms = t;
      m.step(in);
      if (m.persist_due()) {
        std::uint8_t b[kBootSize];
        encode(m.persist(), b);
        ASSERT_EQ(s.write(kRecBoot, b, sizeof b), Status::Ok);
        m.persist_written();
      }
    }
    p = m.persist();
  }
  ParamStore s(e, adcs_record_specs(), kRecCount);
  ASSERT_EQ(s.init(), Status::Ok);
  const ModePersist q = decode_boot(get(s, kRecBoot).data());
  EXPECT_EQ(q.boot_count, 1);
  EXPECT_EQ(q.boot_elapsed_s, p.boot_elapsed_s);
  EXPECT_GE(q.boot_elapsed_s, 60U);
}

}  // namespace
}  // namespace adcs::modes
