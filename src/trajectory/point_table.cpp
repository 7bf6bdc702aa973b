#include "point_table.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

std::string trim(const std::string& s) {
    size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::vector<std::string> splitFields(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) fields.push_back(trim(field));
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
}

}  // namespace

std::vector<NamedPoint> readPointTable(const std::string& path) {
    const std::string bytes = readFileBytes(path);
    std::vector<NamedPoint> points;
    std::stringstream in(bytes);
    std::string line;
    int lineNumber = 0;
    bool first = true;
    static const char* kAxes[3] = {"x", "y", "z"};
    while (std::getline(in, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string content = trim(line);
        if (content.empty() || content[0] == '#') continue;
        const std::vector<std::string> fields = splitFields(content);
        const std::string where = "line " + std::to_string(lineNumber) + ": ";
        if (first && fields.size() == 4 && lower(fields[0]) == "point" && lower(fields[1]) == "x" &&
            lower(fields[2]) == "y" && lower(fields[3]) == "z") {
            first = false;
            continue;
        }
        first = false;
        if (fields.size() != 4)
            throw IoError(path,
                          where + std::to_string(fields.size()) + " fields, expected point,x,y,z");
        if (fields[0].empty()) throw IoError(path, where + "empty point name");
        NamedPoint p;
        p.name = fields[0];
        p.line = lineNumber;
        for (int i = 0; i < 3; ++i) {
            const std::string& text = fields[i + 1];
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
                throw IoError(path, where + kAxes[i] + " '" + text + "' is not a finite number");
            p.position[i] = value;
        }
        points.push_back(std::move(p));
    }
    if (points.empty()) throw IoError(path, "no point rows");
    return points;
}

void writePointTable(const std::string& path, const std::vector<NamedPoint>& points) {
    std::string out = "point,x,y,z\n";
    char buffer[128];
    for (const NamedPoint& p : points) {
        if (p.name.empty() || p.name.find_first_of(",\r\n") != std::string::npos)
            throw InvalidInputError("point table: name '" + p.name +
                                    "' is empty or holds a comma or line break");
        std::snprintf(buffer, sizeof buffer, ",%.6f,%.6f,%.6f\n", p.position.x(), p.position.y(),
                      p.position.z());
        out += p.name;
        out += buffer;
    }
    writeFileAtomically(path, out);
}

}  // namespace vp
