#include "common/core/assert.hpp"

#include <gtest/gtest.h>

#include <csetjmp>

namespace {
std::jmp_buf g_jump;
int g_line = 0;
void jumping_handler(const char* /*file*/, int line) {
  g_line = line;
  std::longjmp(g_jump, 1);
}
}  // namespace

TEST(Assert, RoutesToInstalledHandlerAndCounts) {
  const auto before = adcs::assert_count();
  auto previous = adcs::set_fault_handler(&jumping_handler);
  volatile int expected_line = 0;
  if (setjmp(g_jump) == 0) {
    expected_line = __LINE__ + 1;
    ADCS_ASSERT(1 + 1 == 3);
    FAIL() << "assert did not fire";
  }
  adcs::set_fault_handler(previous);
  EXPECT_EQ(adcs::assert_count(), before + 1);
  EXPECT_EQ(g_line, expected_line);
}

TEST(Assert, PassingAssertDoesNothing) {
  const auto before = adcs::assert_count();
  ADCS_ASSERT(2 > 1);
  EXPECT_EQ(adcs::assert_count(), before);
}

TEST(AssertDeathTest, DefaultHandlerAborts) {
  EXPECT_DEATH(ADCS_ASSERT(false), "ADCS_ASSERT failed at .*assert_test.cpp");
}
