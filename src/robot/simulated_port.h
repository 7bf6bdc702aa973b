#pragma once
// In-process Transport onto a SimulatedMagician, on simulated time: writing costs the bytes'
// time on a 115200 8N1 line (10 bits per byte), reading waits (in simulated time only) until
// the simulator's next reply or the timeout, and sleep() lets the simulated robot run. A
// whole layer of cutting therefore runs as fast as the computer can simulate it, and a run
// is deterministic. While an injected disconnect holds, read and write throw LinkError, as an
// unplugged USB bridge does, and reopen() fails until the simulator's link is back.

#include <vector>

#include "simulated_magician.h"
#include "transport.h"

namespace vp::robot {

class SimulatedPort : public Transport {
  public:
    /// \pre robot outlives the port.
    explicit SimulatedPort(SimulatedMagician& robot);

    void write(const uint8_t* data, size_t size) override;
    size_t read(uint8_t* out, size_t capacity, double timeoutS) override;
    void discardInput() override;
    void reopen() override;
    double now() const override { return clock_; }
    void sleep(double seconds) override;
    std::string name() const override { return "simulated Magician"; }

    /// Seconds per byte at 115200 baud, 8N1.
    static constexpr double kByteSeconds = 10.0 / 115200.0;

  private:
    void requireLink() const;

    SimulatedMagician& robot_;
    double clock_ = 0;
    std::vector<uint8_t> pending_;
    size_t pendingAt_ = 0;
};

}  // namespace vp::robot
