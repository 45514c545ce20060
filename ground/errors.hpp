// Error kinds of the ground tool and their exit statuses (docs in README.md):
//   UsageError -> exit 2 (unknown node/command/parameter, bad or out-of-range argument)
//   CommError  -> exit 1 (bus cannot be opened, timeout, NACK / refused by the node)
#pragma once
#include <stdexcept>
#include <string>

namespace adcs::ground {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CommError : std::runtime_error {
  CommError(const std::string& kind_, const std::string& msg) : std::runtime_error(msg), kind(kind_) {}
  std::string kind;  //!< "timeout", "nack", "bus", "protocol"
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitComm = 1;
inline constexpr int kExitUsage = 2;

}  // namespace adcs::ground
