#pragma once
// The bur path as a table (the Plan step's export): one row per ball-centre
// point, for a spreadsheet or another controller,
//
//   layer,depth_mm,pass,kind,point,x,y,z,speed_mm_s
//
// layer, pass and point count from 1 as the dentist does, in the order the robot plays them;
// x, y, z in mm in the path's frame (model or robot, named in a first comment line).

#include <string>

#include "tool_path.h"

namespace vp {

/// The CSV text of the path (coordinates to 1e-6 mm).
std::string trajectoryCsv(const ToolPath& path);

/// Writes the CSV atomically. \throw IoError; InvalidInputError when the path has no point.
void writeTrajectoryCsv(const std::string& filePath, const ToolPath& path);

}  // namespace vp
