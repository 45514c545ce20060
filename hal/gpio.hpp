// HAL: one GPIO line (driver enables, arbitration line, sensor enables).
#pragma once

namespace adcs::hal {

class GpioPin {
 public:
  virtual void write(bool high) = 0;
  virtual bool read() const = 0;

 protected:
  ~GpioPin() = default;
};

}  // namespace adcs::hal
