#pragma once
// Warnings about the shape of the dentist's margin points (docs/method.md §5): a point beyond
// the cervical line of the crown (on the root of a whole-tooth scan) and a point where the
// margin turns back on itself (a sliver). Both still give a margin the core can cut, which is
// why they are warnings next to the point and not refusals.
//
// Where the crown ends: a scan carries no enamel–cementum boundary (a CBCT segmentation is one
// surface from incisal edge to apex), so the cervical line is placed where it lies on the
// average tooth of that type: the crown's length (labial cemento-enamel junction to incisal
// edge, along the long axis; Wheeler's Dental Anatomy, the table of crown dimensions) measured
// from the scan's incisal tip along the long axis. A point farther from the tip is on the root.
// On the labial and lingual faces, where veneer margins run, the cervical line lies at that
// height; on the proximal faces it curves incisally (by up to 3.5 mm on an upper central
// incisor), which this height does not follow. A crown scan cut at the gingiva ends before the
// height, and a margin reaching its open border is refused by the cut (margin_line.h).
//
// Slivers: the interior angle at a point between its two chords, in space. A veneer margin is
// a smooth curve; its tightest legitimate turns, at the incisal-proximal corners of a window,
// are near 90°. Below 30° the two sides of the tongue are closer than a 1.2 mm bur for the
// first 2.3 mm from the point (2·L·sin 15° < 1.2 mm for L < 2.3 mm), so neither the layers nor
// the bur can follow the margin there: the point was inserted out of order or misplaced.

#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

/// Where the crown of the scanned tooth ends, along its long axis.
struct CervicalLimit {
    Vec3 incisal = Vec3::UnitZ();  ///< unit, along the long axis towards the incisal edge
    double incisalTipMm = 0.0;     ///< largest p·incisal over the scan's vertices
    double crownLengthMm = 10.5;   ///< from the incisal tip to the cervical line
};

/// The average crown length (mm, labial cemento-enamel junction to incisal edge or cusp tip)
/// of the tooth with FDI number `fdiTooth` (11 … 48, 51 … 85), from Wheeler's table.
/// \throw InvalidInputError on an invalid FDI number.
double typicalCrownLengthMm(int fdiTooth);

/// The cervical limit of `scan`: its incisal tip along `incisal` and the typical crown length of
/// tooth `fdiTooth`. \pre `incisal` is a unit vector, scan has vertices.
/// \throw InvalidInputError on an invalid FDI number.
CervicalLimit cervicalLimit(const TriangleMesh& scan, const Vec3& incisal, int fdiTooth);

struct MarginShapeLimits {
    double minInteriorAngleDeg = 30.0;  ///< a smaller angle at a point is a sliver
};

struct MarginWarning {
    enum class Kind { OnRoot, Sliver };
    Kind kind = Kind::Sliver;
    int point = 0;        ///< index into the margin points (the message counts from 1)
    double value = 0.0;   ///< OnRoot: mm beyond the cervical line; Sliver: the angle, degrees
    std::string message;  ///< for the dentist, naming the point from 1 and the figures
};

/// The points of the closed margin through `points` (mm, in order) that lie beyond `crown`'s
/// cervical line, then those where the interior angle between the chords to the previous and
/// the next point is below limits.minInteriorAngleDeg; each point at most once per kind.
/// Fewer than 3 points give no sliver warnings. \pre the points are finite.
std::vector<MarginWarning> checkMarginShape(const std::vector<Vec3>& points,
                                            const CervicalLimit& crown,
                                            const MarginShapeLimits& limits = {});

}  // namespace vp
