#include "firmware/common/qemu_boot.hpp"

#include <cstring>

namespace adcs::fw {
namespace {

bool starts_with(const char* s, const char* prefix) {
  return std::strncmp(s, prefix, std::strlen(prefix)) == 0;
}

const char* skip_word(const char* s) {
  int i = 0;
  while (i < 256 && s[i] != '\0' && s[i] != ' ') {
    ++i;
  }
  while (i < 256 && s[i] == ' ') {
    ++i;
  }
  return s + i;
}

}  // namespace

BootRequest parse_boot_request(const char* cmdline) {
  BootRequest req;
  // QEMU passes "<kernel path> <append...>" as the semihosting command line.
  for (int w = 0; w < 4 && cmdline[0] != '\0'; ++w) {
    if (starts_with(cmdline, "selftest")) {
      req.mode = BootMode::SelfTest;
      return req;
    }
    if (starts_with(cmdline, "run")) {
      const char* n = skip_word(cmdline);
      std::uint32_t v = 0;
      for (int i = 0; i < 9 && n[i] >= '0' && n[i] <= '9'; ++i) {
        v = v * 10U + static_cast<std::uint32_t>(n[i] - '0');
      }
      req.mode = BootMode::Run;
      req.seconds = v;
      return req;
    }
    cmdline = skip_word(cmdline);
  }
  return req;
}

}  // namespace adcs::fw
