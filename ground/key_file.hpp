// Telecommand key files (host only; docs/MODES.md "Key provisioning"):
//   # comment
//   id 1
//   key 0123...ef        (64 hex digits = 32 bytes)
// The ground tool keeps its sequence counter next to the key in FILE.seq (last number used,
// decimal), advanced under an flock and fsync'ed before a command is signed, so a number is
// never used twice even if the tool is killed.
#pragma once
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace adcs::ground {

struct KeyFile {
  std::uint8_t id = 0;
  std::array<std::uint8_t, 32> key{};
};

inline int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Throws std::runtime_error naming the file and the problem.
inline KeyFile read_key_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read key file '" + path + "'");
  KeyFile k;
  bool have_id = false, have_key = false;
  std::string line;
  while (std::getline(f, line)) {
    std::istringstream ls(line);
    std::string word, value;
    if (!(ls >> word) || word[0] == '#') continue;
    ls >> value;
    if (word == "id") {
      const long v = std::strtol(value.c_str(), nullptr, 0);
      if (v < 1 || v > 255) throw std::runtime_error(path + ": id must be 1..254 (255 for a root key)");
      k.id = static_cast<std::uint8_t>(v);
      have_id = true;
    } else if (word == "key") {
      if (value.size() != 64) throw std::runtime_error(path + ": key must be 64 hex digits");
      for (std::size_t i = 0; i < 32; ++i) {
        const int hi = hex_digit(value[2 * i]), lo = hex_digit(value[2 * i + 1]);
        if (hi < 0 || lo < 0) throw std::runtime_error(path + ": key must be 64 hex digits");
        k.key[i] = static_cast<std::uint8_t>(hi * 16 + lo);
      }
      have_key = true;
    } else {
      throw std::runtime_error(path + ": unknown line '" + word + "' (expected 'id N' and 'key HEX')");
    }
  }
  if (!have_id || !have_key) throw std::runtime_error(path + ": needs an 'id' and a 'key' line");
  return k;
}

/// Write a new key file (mode 0600; refuses to overwrite).
inline void write_key_file(const std::string& path, const KeyFile& k) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw std::runtime_error("cannot create key file '" + path + "' (exists?)");
  std::string s = "# adcs telecommand key (docs/MODES.md): keep secret\nid " + std::to_string(k.id) + "\nkey ";
  static const char* hx = "0123456789abcdef";
  for (std::uint8_t b : k.key) {
    s += hx[b >> 4];
    s += hx[b & 15];
  }
  s += "\n";
  const bool ok = ::write(fd, s.data(), s.size()) == static_cast<ssize_t>(s.size()) && ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) throw std::runtime_error("cannot write key file '" + path + "'");
}

/// Advance FILE.seq to max(stored + 1, at_least) and return it (persisted before return).
inline std::uint64_t next_sequence(const std::string& key_path, std::uint64_t at_least = 0) {
  const std::string path = key_path + ".seq";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT, 0600);
  if (fd < 0 || ::flock(fd, LOCK_EX) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot lock sequence file '" + path + "'");
  }
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::uint64_t last = n > 0 ? std::strtoull(buf, nullptr, 10) : 0;
  std::uint64_t next = last + 1 > at_least ? last + 1 : at_least;
  const std::string text = std::to_string(next) + "\n";
  const bool ok = ::ftruncate(fd, 0) == 0 &&
                  ::pwrite(fd, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) throw std::runtime_error("cannot write sequence file '" + path + "'");
  return next;
}

}  // namespace adcs::ground
