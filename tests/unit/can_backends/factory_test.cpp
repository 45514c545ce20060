// open_can_backend() spec parsing and error messages.
#include <gtest/gtest.h>

#include "hal/host/can/can_backend.hpp"
#include "tests/unit/can_backends/bus_test_util.hpp"

namespace adcs::hal {
namespace {

std::string open_error(const std::string& spec) {
  std::string err;
  auto b = open_can_backend(spec, err);
  EXPECT_EQ(b, nullptr) << spec;
  return err;
}

TEST(CanBackendFactory, RejectsMalformedSpecsWithAReason) {
  EXPECT_NE(open_error("").find("unknown CAN backend spec"), std::string::npos);
  EXPECT_NE(open_error("vcan0").find("expected socketcan:IFACE or udp:PORT"), std::string::npos);
  EXPECT_NE(open_error("tcp:1234").find("unknown"), std::string::npos);
  EXPECT_NE(open_error("udp:").find("not a port"), std::string::npos);
  EXPECT_NE(open_error("udp:12ab").find("not a port"), std::string::npos);
  EXPECT_NE(open_error("udp:0").find("not a port"), std::string::npos);
  EXPECT_NE(open_error("udp:70000").find("not a port"), std::string::npos);
  EXPECT_NE(open_error("udp:65530").find("outside"), std::string::npos);  // 16 slots overflow
  EXPECT_NE(open_error("unix:bus").find("use udp:PORT"), std::string::npos);
  EXPECT_NE(open_error("socketcan:").find("invalid interface"), std::string::npos);
  EXPECT_NE(open_error("socketcan:a_very_long_interface_name").find("invalid interface"),
            std::string::npos);
}

TEST(CanBackendFactory, OpensUdpBus) {
  const int port = test::free_bus_port();
  ASSERT_GT(port, 0);
  std::string err;
  auto b = open_can_backend("udp:" + std::to_string(port), err);
  ASSERT_NE(b, nullptr) << err;
  EXPECT_GE(b->fd(), 0);
  EXPECT_EQ(b->describe().rfind("udp:" + std::to_string(port), 0), 0u) << b->describe();
}

}  // namespace
}  // namespace adcs::hal
