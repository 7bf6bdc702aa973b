#pragma once
// libserialport backend of Transport (docs/robot-protocol.md §1): 115200 8N1, no flow control, DTR
// and RTS driven low right after opening (on some boards they reset the STM32 into its bootloader),
// both buffers flushed and a short settling wait. Devices without modem lines (a
// pseudo-terminal) are accepted: only the DTR/RTS calls may fail on them. libserialport 0.1
// itself refuses a pseudo-terminal (no /sys/class/tty entry, no TIOCMGET); the serial tests
// preload a shim that answers those two calls (tests/robot/pty_modem_shim.cpp).

#include <memory>
#include <string>
#include <vector>

#include "transport.h"

struct sp_port;

namespace vp::robot {

/// One serial port as listed by the system, with its USB ids when it has them.
struct PortInfo {
    std::string name;         ///< e.g. /dev/ttyUSB0
    std::string description;  ///< the driver's or USB product description
    int usbVid = -1, usbPid = -1;
    /// One of the Magician's USB-UART bridges: CP210x 10C4:EA60, CH340 1A86:7523,
    /// CH9102 1A86:55D4.
    bool knownDobotId = false;
};

/// Every serial port on the system, Dobot bridges first. \throw LinkError on enumeration failure.
std::vector<PortInfo> listSerialPorts();

class SerialPort : public Transport {
  public:
    /// Opens and configures `path`. \throw LinkError naming the path and the reason (missing
    /// device, permission: the dialout group, busy: e.g. brltty holding it).
    explicit SerialPort(std::string path, double settleSeconds = 0.2);
    ~SerialPort() override;
    SerialPort(const SerialPort&) = delete;
    SerialPort& operator=(const SerialPort&) = delete;

    void write(const uint8_t* data, size_t size) override;
    size_t read(uint8_t* out, size_t capacity, double timeoutS) override;
    void discardInput() override;
    void reopen() override;
    double now() const override;
    void sleep(double seconds) override;
    std::string name() const override { return path_; }

  private:
    void open();
    void close();

    std::string path_;
    double settleSeconds_;
    sp_port* port_ = nullptr;
};

}  // namespace vp::robot
