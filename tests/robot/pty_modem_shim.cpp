// Preloaded into the command-line client in the serial tests: lets libserialport open a
// Linux pseudo-terminal, which it otherwise refuses for two reasons the kernel gives it: a
// pty slave has no /sys/class/tty entry (its port lookup lstat()s and reads that link) and no
// modem lines (its configuration reads them with TIOCMGET). The shim answers those calls for
// pty slaves only (char major 136..143) as a modem-less native port would; open, termios
// settings, reads, writes and flushes all run unchanged on the real pseudo-terminal.

#include <dlfcn.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cstdarg>
#include <cstring>

namespace {

bool isPtyLink(const char* path) {
    return std::strncmp(path, "/sys/class/tty/pts/", 19) == 0;
}

bool isPtySlave(int fd) {
    struct stat st {};
    return fstat(fd, &st) == 0 && S_ISCHR(st.st_mode) && major(st.st_rdev) >= 136 &&
           major(st.st_rdev) <= 143;
}

ssize_t ptyLink(const char* path, char* buf, size_t size) {
    if (!isPtyLink(path)) return -2;
    const char target[] = "../../devices/virtual/tty/pts";
    const size_t n = std::min(size, sizeof target - 1);
    std::memcpy(buf, target, n);
    return ssize_t(n);
}

}  // namespace

extern "C" int ioctl(int fd, unsigned long request, ...) {
    va_list ap;
    va_start(ap, request);
    void* arg = va_arg(ap, void*);
    va_end(ap);
    using Real = int (*)(int, unsigned long, ...);
    static const Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "ioctl"));
    const bool modem =
        request == TIOCMGET || request == TIOCMSET || request == TIOCMBIS || request == TIOCMBIC;
    if (modem && isPtySlave(fd)) {
        if (request == TIOCMGET) *static_cast<int*>(arg) = 0;
        return 0;
    }
    return real(fd, request, arg);
}

extern "C" ssize_t readlink(const char* path, char* buf, size_t size) {
    const ssize_t pty = ptyLink(path, buf, size);
    if (pty != -2) return pty;
    using Real = ssize_t (*)(const char*, char*, size_t);
    static const Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "readlink"));
    return real(path, buf, size);
}

extern "C" ssize_t __readlink_chk(const char* path, char* buf, size_t size, size_t bufsize) {
    const ssize_t pty = ptyLink(path, buf, std::min(size, bufsize));
    if (pty != -2) return pty;
    using Real = ssize_t (*)(const char*, char*, size_t, size_t);
    static const Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "__readlink_chk"));
    return real(path, buf, size, bufsize);
}

extern "C" int __lxstat(int version, const char* path, struct stat* buf) {
    if (isPtyLink(path)) {
        std::memset(buf, 0, sizeof *buf);
        buf->st_mode = S_IFLNK | 0777;
        return 0;
    }
    using Real = int (*)(int, const char*, struct stat*);
    static const Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "__lxstat"));
    return real(version, path, buf);
}
