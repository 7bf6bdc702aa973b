#pragma once
// Rest passes: ball positions for the axial vertices the margin and axial passes leave
// uncut by more than the scallop height (rest machining; docs/method.md §19).
// Where the floor is a groove as tight as the ball — the chamfer a ball-ended bur leaves along
// the margin — the isoparametric passes' balls crowd into the groove's centre line, and on a
// faceted floor the facets' chords lie closer to that line than the vertices (by the sagitta
// e²/8R of an edge of length e), so a few vertices stay a few µm beyond R + scallop of every
// ball. Each such vertex gets the ball that touches it: its centre R out along the vertex's
// pseudo-normal, settled on the floor, lowered toward the vertex by at most the dip the gouge
// check leaves free when settling alone does not reach it.

#include <vector>

#include "mesh/triangle_mesh.h"
#include "surface_distance.h"

namespace vp {

struct RestPassOptions {
    double ballRadiusMm = 0.6;
    double scallopMm = 0.01;       ///< a vertex is cut when within R + scallop of a ball centre
    double maxDipMm = 0.0025;      ///< how far a rest ball may reach below the floor
    double pointSpacingMm = 0.24;  ///< largest distance between consecutive points of a pass
    double joinMm = 1.0;           ///< rest balls nearer than this are joined into one pass
};

struct RestPasses {
    /// In cutting order from the start: chains of ball centres, consecutive ones joined by
    /// points placed on the floor at most pointSpacingMm apart.
    std::vector<std::vector<Vec3>> passes;
    /// Vertices (indices) no ball reaches within R + scallop without going deeper than
    /// maxDipMm below the floor around them: the floor is a groove tighter than the ball there.
    std::vector<int> unreachable;
    double maxUnreachableMm = 0.0;  ///< the farthest of them from its ball, minus R
};

/// The rest passes; none when every vertex is within R + scallop of some segment of `passes`.
/// \pre the vertices lie on `floor`; passes are ball-centre polylines.
RestPasses planRestPasses(const std::vector<Vec3>& vertices,
                          const std::vector<std::vector<Vec3>>& passes,
                          const SurfaceDistance& floor, const Vec3& start,
                          const RestPassOptions& options);

}  // namespace vp
