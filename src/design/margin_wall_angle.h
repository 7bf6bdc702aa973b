#pragma once
// The angle of the margin wall at a point of the margin (docs/method.md §46): the wall a layer
// stitches between its offset border and the margin (PreparationRegion::MarginWall), measured
// against the direction the veneer is inserted along. 0° is a wall parallel to the insertion
// direction (a butt shoulder cut straight in); the angle grows as the wall leans towards the
// floor. The wall near the point is the area-weighted mean plane of its faces within a radius,
// which smooths the facets a 0.3 mm wall is made of.

#include <optional>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

struct MarginWallAngle {
    double angleDeg = 0.0;            ///< between the wall's mean plane and the insertion direction
    Vec3 wallNormal = Vec3::UnitZ();  ///< unit, area-weighted mean of the faces' normals
    Vec3 wallPoint = Vec3::Zero();    ///< area-weighted centroid of the faces used, mm
    double wallAreaMm2 = 0.0;         ///< area of the faces used
    int faces = 0;                    ///< wall faces within the radius
};

/// The wall angle of `layerMesh` at `point`: its faces labelled MarginWall in `regions` (one
/// label per face, PreparationRegion values) that come within `radiusMm` of `point`. None when no
/// wall face is that near (the point is not on the margin). \pre `insertion` is a unit vector;
/// radiusMm > 0. \throw InvalidInputError when `regions` does not have one label per face.
std::optional<MarginWallAngle> marginWallAngleAt(const TriangleMesh& layerMesh,
                                                 const std::vector<int>& regions, const Vec3& point,
                                                 const Vec3& insertion, double radiusMm = 0.5);

}  // namespace vp
