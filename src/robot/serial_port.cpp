#include "serial_port.h"

#include <libserialport.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "errors.h"

namespace vp::robot {

namespace {

std::string lastError(const std::string& what, const std::string& path) {
    char* msg = sp_last_error_message();
    std::string text = msg ? msg : "unknown error";
    sp_free_error_message(msg);
    std::string hint;
    if (text.find("ermission") != std::string::npos)
        hint = " (add the user to the dialout group)";
    else if (text.find("busy") != std::string::npos)
        hint = " (another program holds it; brltty is known to grab USB-serial bridges)";
    return path + ": " + what + ": " + text + hint;
}

void check(sp_return r, const char* what, const std::string& path) {
    if (r < 0) throw LinkError(lastError(what, path));
}

bool isDobotBridge(int vid, int pid) {
    return (vid == 0x10C4 && pid == 0xEA60) || (vid == 0x1A86 && (pid == 0x7523 || pid == 0x55D4));
}

}  // namespace

std::vector<PortInfo> listSerialPorts() {
    sp_port** ports = nullptr;
    if (sp_list_ports(&ports) < 0) throw LinkError(lastError("listing ports", "serial"));
    std::vector<PortInfo> out;
    for (sp_port** p = ports; *p; ++p) {
        PortInfo info;
        info.name = sp_get_port_name(*p);
        const char* desc = sp_get_port_description(*p);
        info.description = desc ? desc : "";
        if (sp_get_port_transport(*p) == SP_TRANSPORT_USB)
            sp_get_port_usb_vid_pid(*p, &info.usbVid, &info.usbPid);
        info.knownDobotId = isDobotBridge(info.usbVid, info.usbPid);
        out.push_back(info);
    }
    sp_free_port_list(ports);
    std::stable_sort(out.begin(), out.end(), [](const PortInfo& a, const PortInfo& b) {
        return a.knownDobotId > b.knownDobotId;
    });
    return out;
}

SerialPort::SerialPort(std::string path, double settleSeconds)
    : path_(std::move(path)), settleSeconds_(settleSeconds) {
    open();
}

SerialPort::~SerialPort() {
    close();
}

void SerialPort::open() {
    if (sp_get_port_by_name(path_.c_str(), &port_) < 0) {
        std::string msg = lastError("no such serial port", path_);
        // libserialport only knows ports listed in /sys/class/tty, with modem lines.
        if (path_.rfind("/dev/pts/", 0) == 0)
            msg +=
                " (a pseudo-terminal: libserialport opens only ports with a /sys/class/tty "
                "entry and modem lines, which a pseudo-terminal has not)";
        port_ = nullptr;
        throw LinkError(msg);
    }
    if (sp_open(port_, SP_MODE_READ_WRITE) < 0) {
        const std::string msg = lastError("cannot open", path_);
        sp_free_port(port_);
        port_ = nullptr;
        throw LinkError(msg);
    }
    try {
        check(sp_set_baudrate(port_, 115200), "setting 115200 baud", path_);
        check(sp_set_bits(port_, 8), "setting 8 data bits", path_);
        check(sp_set_parity(port_, SP_PARITY_NONE), "setting no parity", path_);
        check(sp_set_stopbits(port_, 1), "setting 1 stop bit", path_);
        check(sp_set_flowcontrol(port_, SP_FLOWCONTROL_NONE), "disabling flow control", path_);
    } catch (...) {
        close();
        throw;
    }
    // A pseudo-terminal or a bridge without modem lines refuses these; that is harmless.
    sp_set_dtr(port_, SP_DTR_OFF);
    sp_set_rts(port_, SP_RTS_OFF);
    if (settleSeconds_ > 0) sleep(settleSeconds_);
    sp_flush(port_, SP_BUF_BOTH);
}

void SerialPort::close() {
    if (!port_) return;
    sp_close(port_);
    sp_free_port(port_);
    port_ = nullptr;
}

void SerialPort::write(const uint8_t* data, size_t size) {
    if (!port_) throw LinkError(path_ + ": port is closed");
    const sp_return r = sp_blocking_write(port_, data, size, 1000);
    if (r < 0) throw LinkError(lastError("write failed", path_));
    if (static_cast<size_t>(r) != size)
        throw LinkError(path_ + ": write timed out after " + std::to_string(r) + " of " +
                        std::to_string(size) + " bytes");
}

size_t SerialPort::read(uint8_t* out, size_t capacity, double timeoutS) {
    if (!port_) throw LinkError(path_ + ": port is closed");
    const unsigned ms = static_cast<unsigned>(std::max(1.0, std::ceil(timeoutS * 1000.0)));
    const sp_return first = sp_blocking_read_next(port_, out, 1, ms);
    if (first < 0) throw LinkError(lastError("read failed", path_));
    if (first == 0) return 0;
    const sp_return rest = sp_nonblocking_read(port_, out + 1, capacity - 1);
    if (rest < 0) throw LinkError(lastError("read failed", path_));
    return 1 + static_cast<size_t>(rest);
}

void SerialPort::discardInput() {
    if (port_) sp_flush(port_, SP_BUF_INPUT);
}

void SerialPort::reopen() {
    close();
    open();
}

double SerialPort::now() const {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

void SerialPort::sleep(double seconds) {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

}  // namespace vp::robot
