// Recoverable failure in flight code: a [[nodiscard]] status code, and Result<T> that carries
// either a value or the reason there is none. No exceptions anywhere on the boards.
#pragma once
#include <cstdint>

namespace adcs {

enum class [[nodiscard]] Status : std::uint8_t {
  Ok = 0,
  InvalidArgument,  //!< caller passed something outside the documented domain
  OutOfRange,       //!< a value (date, index, parameter) is outside its valid range
  NotReady,         //!< not initialised / no data yet
  Timeout,
  Busy,
  NoResource,       //!< pool or buffer exhausted
  Io,               //!< peripheral transfer failed (I2C NACK, SPI error, ...)
  Crc,              //!< checksum or integrity failure
  Numerical,        //!< numerical trouble (non-SPD covariance, singular problem)
  Unsupported,
  Fault,            //!< generic internal fault
};

/// Short stable name of a status, for logs and telemetry.
constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::InvalidArgument: return "invalid_argument";
    case Status::OutOfRange: return "out_of_range";
    case Status::NotReady: return "not_ready";
    case Status::Timeout: return "timeout";
    case Status::Busy: return "busy";
    case Status::NoResource: return "no_resource";
    case Status::Io: return "io";
    case Status::Crc: return "crc";
    case Status::Numerical: return "numerical";
    case Status::Unsupported: return "unsupported";
    case Status::Fault: return "fault";
  }
  return "unknown";
}

constexpr bool ok(Status s) { return s == Status::Ok; }

/// A value or a failure status. T must be default-constructible and copyable
/// (fixed-size flight types are). Reading value() of a failed Result is a contract violation.
template <class T>
class [[nodiscard]] Result {
 public:
  constexpr Result(const T& v) : value_(v), status_(Status::Ok) {}  // NOLINT(google-explicit-constructor)
  constexpr Result(Status s) : value_(), status_(s) {}              // NOLINT(google-explicit-constructor)

  constexpr bool ok() const { return status_ == Status::Ok; }
  constexpr Status status() const { return status_; }
  constexpr const T& value() const { return value_; }
  constexpr T& value() { return value_; }
  constexpr const T& value_or(const T& fallback) const { return ok() ? value_ : fallback; }

 private:
  T value_;
  Status status_;
};

}  // namespace adcs
