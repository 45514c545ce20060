#include <gtest/gtest.h>

#include "common/containers/ring_buffer.hpp"
#include "common/containers/static_vector.hpp"
#include "common/core/stamped.hpp"
#include "common/core/status.hpp"

using adcs::RingBuffer;
using adcs::StaticVector;

TEST(StaticVector, RefusesPastCapacity) {
  StaticVector<int, 3> v;
  EXPECT_TRUE(v.push_back(1));
  EXPECT_TRUE(v.push_back(2));
  EXPECT_TRUE(v.push_back(3));
  EXPECT_FALSE(v.push_back(4));
  EXPECT_EQ(v.size(), 3U);
  EXPECT_EQ(v[2], 3);
  EXPECT_TRUE(v.erase(0));
  EXPECT_EQ(v[0], 2);
  EXPECT_FALSE(v.erase(5));
  int sum = 0;
  for (int x : v) sum += x;
  EXPECT_EQ(sum, 5);
  EXPECT_TRUE(v.pop_back());
  EXPECT_TRUE(v.pop_back());
  EXPECT_FALSE(v.pop_back());
}

TEST(StaticVectorDeathTest, OutOfRangeIndexAsserts) {
  StaticVector<int, 2> v;
  EXPECT_DEATH({ (void)v[0]; }, "ADCS_ASSERT failed");
}

TEST(RingBuffer, FifoOrderAndOverwrite) {
  RingBuffer<int, 3> r;
  int out = 0;
  EXPECT_FALSE(r.pop(out));
  for (int i = 1; i <= 3; ++i) EXPECT_TRUE(r.push(i));
  EXPECT_FALSE(r.push(4));
  r.push_overwrite(4);  // drops 1
  EXPECT_EQ(r.overwrites(), 1U);
  EXPECT_EQ(r[0], 2);
  EXPECT_EQ(r.newest(), 4);
  EXPECT_TRUE(r.pop(out));
  EXPECT_EQ(out, 2);
  EXPECT_EQ(r.size(), 2U);
  // wrap-around many times
  for (int i = 0; i < 100; ++i) {
    r.push_overwrite(i);
  }
  EXPECT_EQ(r[0], 97);
  EXPECT_EQ(r[2], 99);
}

TEST(Result, CarriesValueOrStatus) {
  adcs::Result<int> good(5);
  adcs::Result<int> bad(adcs::Status::OutOfRange);
  EXPECT_TRUE(good.ok());
  EXPECT_EQ(good.value(), 5);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.status(), adcs::Status::OutOfRange);
  EXPECT_EQ(bad.value_or(-1), -1);
  EXPECT_STREQ(adcs::to_string(bad.status()), "out_of_range");
}

TEST(Stamped, InvalidUntilSet) {
  adcs::Stamped<float> s;
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.t_us, 0U);
}
