#pragma once
// Runs veneerprep-cli as a user would and captures its output and exit status.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>

namespace vp::test {

struct CliResult {
    int status = -1;
    std::string out;  ///< stdout
    std::string err;  ///< stderr
};

inline CliResult runCli(const std::string& arguments) {
    char errTemplate[] = "/tmp/veneerprep-cli-stderr-XXXXXX";
    const int fd = mkstemp(errTemplate);
    if (fd < 0) return {};
    close(fd);
    const std::string errPath = errTemplate;
    const std::string command = std::string(VP_CLI) + " " + arguments + " 2>" + errPath;
    CliResult r;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buffer;
    size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
    const int raw = pclose(pipe);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    if (FILE* err = fopen(errPath.c_str(), "r")) {
        while ((n = fread(buffer.data(), 1, buffer.size(), err)) > 0)
            r.err.append(buffer.data(), n);
        fclose(err);
    }
    std::remove(errPath.c_str());
    return r;
}

/// The same run with stdout and stderr joined (stdout first), for tests that only look for text.
inline std::string runCli(const std::string& arguments, int* status) {
    const CliResult r = runCli(arguments);
    *status = r.status;
    return r.out + r.err;
}

}  // namespace vp::test
