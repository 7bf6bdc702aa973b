#include "margin_points.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

// Splits a line at commas (spaces and tabs around fields are ignored).
std::vector<std::string> fields(std::string_view line) {
    std::vector<std::string> out(1);
    for (char c : line) {
        if (c == ',') {
            out.emplace_back();
        } else if (c != ' ' && c != '\t' && c != '\r') {
            out.back() += c;
        }
    }
    return out;
}

bool parseNumber(const std::string& text, double& value) {
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && errno == 0;
}

}  // namespace

std::vector<Vec3> parseMarginPoints(std::string_view text, const std::string& name) {
    std::vector<Vec3> points;
    int lineNumber = 0;
    bool first = true;
    while (!text.empty()) {
        const size_t end = text.find('\n');
        const std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        ++lineNumber;
        const std::vector<std::string> f = fields(line);
        if (f.size() == 1 && f[0].empty()) continue;  // blank line
        double xyz[3];
        const bool numeric = f.size() == 3 && parseNumber(f[0], xyz[0]) &&
                             parseNumber(f[1], xyz[1]) && parseNumber(f[2], xyz[2]);
        double ignored;
        if (first && !parseNumber(f[0], ignored)) {  // header
            first = false;
            continue;
        }
        first = false;
        if (!numeric)
            throw IoError(name, "line " + std::to_string(lineNumber) +
                                    ": expected three numbers x,y,z in mm, got '" +
                                    std::string(line) + "'");
        const Vec3 p(xyz[0], xyz[1], xyz[2]);
        if (!p.allFinite())
            throw IoError(name, "line " + std::to_string(lineNumber) + ": non-finite coordinate");
        points.push_back(p);
    }
    if (points.empty()) throw IoError(name, "no margin points");
    return points;
}

std::vector<Vec3> readMarginPoints(const std::string& path) {
    return parseMarginPoints(readFileBytes(path), path);
}

void writeMarginPoints(const std::string& path, const std::vector<Vec3>& points) {
    std::string text = "x,y,z\n";
    char line[128];
    for (const Vec3& p : points) {
        std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f\n", p.x(), p.y(), p.z());
        text += line;
    }
    writeFileAtomically(path, text);
}

}  // namespace vp
