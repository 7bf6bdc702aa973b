#include "trajectory_csv.h"

#include <cstdio>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

std::string trajectoryCsv(const ToolPath& path) {
    std::string out = path.robotFrame ? "# frame: robot\n" : "# frame: model\n";
    out += "layer,depth_mm,pass,kind,point,x,y,z,speed_mm_s\n";
    char row[192];
    for (size_t l = 0; l < path.layers.size(); ++l) {
        const LayerPath& layer = path.layers[l];
        for (size_t p = 0; p < layer.passes.size(); ++p) {
            const PathPass& pass = layer.passes[p];
            for (size_t k = 0; k < pass.points.size(); ++k) {
                const Vec3& x = pass.points[k];
                std::snprintf(row, sizeof row, "%zu,%.4f,%zu,%s,%zu,%.6f,%.6f,%.6f,%.3f\n", l + 1,
                              layer.depthMm, p + 1, passKindName(pass.kind), k + 1, x.x(), x.y(),
                              x.z(), pass.speedMmS);
                out += row;
            }
        }
    }
    return out;
}

void writeTrajectoryCsv(const std::string& filePath, const ToolPath& path) {
    int points = 0;
    for (const LayerPath& layer : path.layers) points += pointCount(layer);
    if (points == 0)
        throw InvalidInputError("trajectory CSV " + filePath + ": the path has no point");
    writeFileAtomically(filePath, trajectoryCsv(path));
}

}  // namespace vp
