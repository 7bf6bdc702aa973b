#include "points_csv.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp::cli {

namespace {

// Parses up to three numbers; returns how many were read, −1 when a field is not a number.
int parseLine(const std::string& line, double out[3]) {
    std::string text = line;
    for (char& c : text)
        if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    std::istringstream in(text);
    std::string field;
    int n = 0;
    while (in >> field) {
        if (n == 3) return -1;
        char* end = nullptr;
        out[n] = std::strtod(field.c_str(), &end);
        if (end != field.c_str() + field.size()) return -1;
        ++n;
    }
    return n;
}

}  // namespace

std::vector<Vec3> readPointsCsv(const std::string& path) {
    std::istringstream in(readFileBytes(path));
    std::vector<Vec3> points;
    std::string line;
    int lineNumber = 0;
    bool firstContent = true;
    while (std::getline(in, line)) {
        ++lineNumber;
        const size_t start = line.find_first_not_of(" \t\r");
        if (start == std::string::npos || line[start] == '#') continue;
        double v[3];
        const int n = parseLine(line, v);
        const bool header = firstContent && n < 0;
        firstContent = false;
        if (header) continue;
        if (n != 3)
            throw IoError(path, "line " + std::to_string(lineNumber) +
                                    ": expected three numbers x,y,z (mm), got '" + line + "'");
        if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
            throw IoError(path, "line " + std::to_string(lineNumber) + ": coordinate not finite");
        points.emplace_back(v[0], v[1], v[2]);
    }
    return points;
}

}  // namespace vp::cli
