#include "simulated_port.h"

#include <algorithm>
#include <cstring>

#include "errors.h"

namespace vp::robot {

SimulatedPort::SimulatedPort(SimulatedMagician& robot) : robot_(robot), clock_(robot.time()) {}

void SimulatedPort::requireLink() const {
    if (!robot_.linkUp(clock_))
        throw LinkError("simulated Magician: device disconnected (I/O error)");
}

void SimulatedPort::write(const uint8_t* data, size_t size) {
    requireLink();
    clock_ += size * kByteSeconds;
    robot_.receive(data, size, clock_);
}

size_t SimulatedPort::read(uint8_t* out, size_t capacity, double timeoutS) {
    const double deadline = clock_ + std::max(0.0, timeoutS);
    for (;;) {
        requireLink();
        if (pendingAt_ < pending_.size()) {
            const size_t n = std::min(capacity, pending_.size() - pendingAt_);
            std::memcpy(out, pending_.data() + pendingAt_, n);
            pendingAt_ += n;
            clock_ += n * kByteSeconds;
            robot_.advanceTo(clock_);
            return n;
        }
        pending_ = robot_.takeOutput(clock_);
        pendingAt_ = 0;
        if (!pending_.empty()) continue;
        const auto next = robot_.nextOutputTime();
        if (!next || *next > deadline) {
            clock_ = deadline;
            robot_.advanceTo(clock_);
            return 0;
        }
        clock_ = std::max(clock_, *next);
        robot_.advanceTo(clock_);
    }
}

void SimulatedPort::discardInput() {
    pending_.clear();
    pendingAt_ = 0;
    robot_.takeOutput(clock_);
}

void SimulatedPort::reopen() {
    pending_.clear();
    pendingAt_ = 0;
    if (!robot_.linkUp(clock_))
        throw LinkError("simulated Magician: no device on the port (still disconnected)");
}

void SimulatedPort::sleep(double seconds) {
    clock_ += std::max(0.0, seconds);
    robot_.advanceTo(clock_);
}

}  // namespace vp::robot
