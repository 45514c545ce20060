#include "hal/host/can/udp_bus_slots.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace adcs::hal::detail {
namespace {

struct flock byte_lock(short type, int slot) {
  struct flock l {};
  l.l_type = type;
  l.l_whence = SEEK_SET;
  l.l_start = slot;
  l.l_len = 1;
  l.l_pid = 0;  // required 0 for OFD locks
  return l;
}

}  // namespace

std::string udp_bus_lock_path(int base_port) {
  return "/tmp/adcs-udpbus-" + std::to_string(base_port) + ".lock";
}

UniqueFd open_udp_bus_lock(int base_port, std::string& error) {
  const std::string path = udp_bus_lock_path(base_port);
  // Read access suffices for read locks, so another user's file works too. With
  // fs.protected_regular, O_CREAT on someone else's file in /tmp fails: retry without.
  int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0 && errno == EACCES) fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) error = errno_message(("udp: cannot open lock file " + path).c_str(), errno);
  return UniqueFd(fd);
}

bool lock_udp_bus_slot(int lock_fd, int slot) {
  struct flock l = byte_lock(F_RDLCK, slot);
  return ::fcntl(lock_fd, F_OFD_SETLK, &l) == 0;
}

bool udp_bus_slot_live(int lock_fd, int slot) {
  // A write lock would conflict with any lock held through another open file description.
  struct flock l = byte_lock(F_WRLCK, slot);
  if (::fcntl(lock_fd, F_OFD_GETLK, &l) != 0) return true;  // unknown: send anyway
  return l.l_type != F_UNLCK;
}

}  // namespace adcs::hal::detail
