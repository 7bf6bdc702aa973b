#pragma once
// The dentist's margin points on disk: CSV, one point a line as `x,y,z` in mm, an optional
// header line (any line whose first field is not a number, first in the file). Used for the
// example margins in data/ and the `segment` command's --margin and --margin-out.

#include <string>
#include <string_view>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

/// \throw IoError naming the file and line: missing file, a line without exactly three
///        numbers, a non-finite coordinate, no points at all.
std::vector<Vec3> readMarginPoints(const std::string& path);
/// The parser behind readMarginPoints, on a file's text; `name` is used in messages.
std::vector<Vec3> parseMarginPoints(std::string_view text, const std::string& name);
/// Writes `x,y,z` lines under an `x,y,z` header, 6 decimals (nm), atomically. \throw IoError.
void writeMarginPoints(const std::string& path, const std::vector<Vec3>& points);

}  // namespace vp
