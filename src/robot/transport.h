#pragma once
// The byte link between the driver and a Magician: a serial port (serial_port.h) or the
// in-process simulator (simulated_port.h). The link also owns the clock the driver measures
// deadlines and poll intervals with, so a simulated link runs on simulated time and a test of
// a 3 s timeout or a minute of cutting takes no wall time.

#include <cstddef>
#include <cstdint>
#include <string>

namespace vp::robot {

class Transport {
  public:
    virtual ~Transport() = default;
    /// Writes all bytes. \throw LinkError when the device is gone.
    virtual void write(const uint8_t* data, size_t size) = 0;
    /// Reads what is available, waiting at most timeoutS seconds for the first byte.
    /// \return the number of bytes read, 0 on timeout. \throw LinkError when the device is gone.
    virtual size_t read(uint8_t* out, size_t capacity, double timeoutS) = 0;
    /// Drops bytes received but not yet read.
    virtual void discardInput() = 0;
    /// Closes and opens the device again (after a lost connection). \throw LinkError.
    virtual void reopen() = 0;
    /// Seconds on this link's clock (monotonic wall time or simulated time).
    virtual double now() const = 0;
    /// Lets seconds pass on this link's clock.
    virtual void sleep(double seconds) = 0;
    /// The device path or "simulated Magician", for messages.
    virtual std::string name() const = 0;
};

}  // namespace vp::robot
