#pragma once
// Point lists for the command line: one point per line as "x,y,z" in mm (commas or
// whitespace between the numbers). Blank lines and lines starting with '#' are skipped, and so
// is a first line that is not numeric (a header such as "x,y,z").

#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp::cli {

/// \throw IoError naming the file and line of a malformed or non-finite entry, or an
/// unreadable file.
std::vector<Vec3> readPointsCsv(const std::string& path);

}  // namespace vp::cli
