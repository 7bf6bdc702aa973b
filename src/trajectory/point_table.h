#pragma once
// Named points as CSV, `point,x,y,z` in mm: the feature points of a layer (FEATURES.csv,
// one row per point) and their repeated measurements (MEAS.csv, several rows per point).

#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

struct NamedPoint {
    std::string name;
    Vec3 position;  ///< mm
    int line = 0;   ///< line in the file it was read from (0 when not read from a file)
};

/// Reads `point,x,y,z` rows. A first row `point,x,y,z` (any case) is a header; blank lines
/// and lines starting with '#' are skipped; fields may be padded with spaces.
/// \throw IoError naming the file and line: wrong field count, empty name, a value that is
/// not a finite number, no rows at all.
std::vector<NamedPoint> readPointTable(const std::string& path);

/// Writes the header and one row per point with 6 decimals (µm resolution is below the
/// robot's and scanner's precision by an order of magnitude), atomically.
/// \throw IoError; InvalidInputError for a name containing a comma or a line break.
void writePointTable(const std::string& path, const std::vector<NamedPoint>& points);

}  // namespace vp
