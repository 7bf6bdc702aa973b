#pragma once
// Serves a SimulatedMagician on a pseudo-terminal, so the serial backend, or any other Dobot
// client, can talk to it as to a real arm: `veneerprep-cli robot simulate` prints devicePath()
// and calls serve(). Simulated time is wall time times timeScale (1 = real time). The slave
// side is held open and raw, so clients may open and close it at will.

#include <functional>
#include <string>

#include "simulated_magician.h"

namespace vp::robot {

class PseudoTerminalSimulator {
  public:
    /// Opens the pseudo-terminal. \throw LinkError when the system refuses one.
    /// \pre timeScale > 0.
    PseudoTerminalSimulator(SimulatorOptions options, double timeScale);
    ~PseudoTerminalSimulator();
    PseudoTerminalSimulator(const PseudoTerminalSimulator&) = delete;
    PseudoTerminalSimulator& operator=(const PseudoTerminalSimulator&) = delete;

    /// e.g. /dev/pts/3
    const std::string& devicePath() const { return path_; }
    /// Serves until `stop()` returns true; it is asked every few milliseconds. `watchFd`, when
    /// >= 0, is also polled and serving ends when it reaches end of file (stdin closed).
    void serve(const std::function<bool()>& stop, int watchFd = -1);
    const SimulatedMagician& robot() const { return robot_; }

  private:
    double simulatedNow() const;

    SimulatedMagician robot_;
    double timeScale_;
    int master_ = -1, slave_ = -1;
    std::string path_;
    double start_ = 0;
};

}  // namespace vp::robot
