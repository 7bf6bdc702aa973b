#include "simulator_pty.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "errors.h"

namespace vp::robot {

namespace {

double wallSeconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

[[noreturn]] void fail(const char* what) {
    throw LinkError(std::string("pseudo-terminal: ") + what + ": " + std::strerror(errno));
}

}  // namespace

PseudoTerminalSimulator::PseudoTerminalSimulator(SimulatorOptions options, double timeScale)
    : robot_(std::move(options)), timeScale_(timeScale) {
    assert(timeScale > 0);
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0) fail("posix_openpt");
    if (grantpt(master_) != 0 || unlockpt(master_) != 0) {
        ::close(master_);
        fail("grantpt/unlockpt");
    }
    const char* name = ptsname(master_);
    if (!name) {
        ::close(master_);
        fail("ptsname");
    }
    path_ = name;
    slave_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY);
    if (slave_ < 0) {
        ::close(master_);
        fail("opening the slave side");
    }
    termios t{};
    if (tcgetattr(slave_, &t) == 0) {
        cfmakeraw(&t);
        cfsetispeed(&t, B115200);
        cfsetospeed(&t, B115200);
        tcsetattr(slave_, TCSANOW, &t);
    }
    fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
    start_ = wallSeconds();
}

PseudoTerminalSimulator::~PseudoTerminalSimulator() {
    if (slave_ >= 0) ::close(slave_);
    if (master_ >= 0) ::close(master_);
}

double PseudoTerminalSimulator::simulatedNow() const {
    return (wallSeconds() - start_) * timeScale_;
}

void PseudoTerminalSimulator::serve(const std::function<bool()>& stop, int watchFd) {
    std::vector<uint8_t> unsent;
    uint8_t buf[4096];
    while (!stop()) {
        pollfd fds[2] = {{master_, POLLIN, 0}, {watchFd, POLLIN, 0}};
        const int nfds = watchFd >= 0 ? 2 : 1;
        if (!unsent.empty()) fds[0].events |= POLLOUT;
        int timeoutMs = 5;
        if (auto next = robot_.nextOutputTime()) {
            const double wait = (*next - simulatedNow()) / timeScale_;
            timeoutMs = std::clamp(int(std::ceil(wait * 1000)), 0, 5);
        }
        if (::poll(fds, nfds, timeoutMs) < 0 && errno != EINTR) fail("poll");
        if (nfds == 2 && (fds[1].revents & (POLLIN | POLLHUP))) {
            const ssize_t n = ::read(watchFd, buf, sizeof buf);
            if (n <= 0) return;  // stdin closed
        }
        if (fds[0].revents & POLLIN) {
            const ssize_t n = ::read(master_, buf, sizeof buf);
            if (n > 0) robot_.receive(buf, size_t(n), simulatedNow());
        }
        robot_.advanceTo(simulatedNow());
        const std::vector<uint8_t> out = robot_.takeOutput(simulatedNow());
        unsent.insert(unsent.end(), out.begin(), out.end());
        if (!unsent.empty()) {
            const ssize_t n = ::write(master_, unsent.data(), unsent.size());
            if (n > 0) unsent.erase(unsent.begin(), unsent.begin() + n);
        }
    }
}

}  // namespace vp::robot
