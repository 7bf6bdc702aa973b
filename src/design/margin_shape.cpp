#include "margin_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/errors.h"
#include "number_text.h"

namespace vp {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

double typicalCrownLengthMm(int fdiTooth) {
    // Crown lengths (mm) by tooth number 1 … 8 (permanent) and 1 … 5 (deciduous), upper and
    // lower jaw, from Wheeler's Dental Anatomy, Physiology and Occlusion (tables of the teeth's
    // measurements).
    static const double upper[8] = {10.5, 9.0, 10.0, 8.5, 8.5, 7.5, 7.0, 6.5};
    static const double lower[8] = {9.0, 9.5, 11.0, 8.5, 8.0, 7.5, 7.0, 7.0};
    static const double upperDeciduous[5] = {6.0, 5.6, 6.5, 5.1, 5.7};
    static const double lowerDeciduous[5] = {5.0, 5.2, 6.0, 6.0, 5.5};
    const int quadrant = fdiTooth / 10, number = fdiTooth % 10;
    const bool deciduous = quadrant >= 5;
    if (quadrant < 1 || quadrant > 8 || number < 1 || number > (deciduous ? 5 : 8))
        throw InvalidInputError("FDI tooth number " + std::to_string(fdiTooth) +
                                " is not valid (quadrant 1-8, tooth 1-8, deciduous 1-5)");
    const bool maxillary = quadrant % 4 == 1 || quadrant % 4 == 2;
    if (deciduous) return (maxillary ? upperDeciduous : lowerDeciduous)[number - 1];
    return (maxillary ? upper : lower)[number - 1];
}

CervicalLimit cervicalLimit(const TriangleMesh& scan, const Vec3& incisal, int fdiTooth) {
    CervicalLimit limit;
    limit.incisal = incisal;
    limit.crownLengthMm = typicalCrownLengthMm(fdiTooth);
    limit.incisalTipMm = -std::numeric_limits<double>::infinity();
    for (const Vec3& p : scan.positions)
        limit.incisalTipMm = std::max(limit.incisalTipMm, p.dot(incisal));
    return limit;
}

std::vector<MarginWarning> checkMarginShape(const std::vector<Vec3>& points,
                                            const CervicalLimit& crown,
                                            const MarginShapeLimits& limits) {
    std::vector<MarginWarning> warnings;
    const int n = static_cast<int>(points.size());
    for (int i = 0; i < n; ++i) {
        const double fromTip = crown.incisalTipMm - points[i].dot(crown.incisal);
        const double beyond = fromTip - crown.crownLengthMm;
        if (beyond <= 0.0) continue;
        warnings.push_back(
            {MarginWarning::Kind::OnRoot, i, beyond,
             "Margin point " + std::to_string(i + 1) + " is on the root: " + fixedText(fromTip, 1) +
                 " mm from the incisal edge along the long axis, " + fixedText(beyond, 1) +
                 " mm beyond the cervical line (a crown of this tooth is " +
                 fixedText(crown.crownLengthMm, 1) + " mm long)."});
    }
    if (n < 3) return warnings;
    for (int i = 0; i < n; ++i) {
        const Vec3 back = points[(i + n - 1) % n] - points[i];
        const Vec3 ahead = points[(i + 1) % n] - points[i];
        const double lengths = back.norm() * ahead.norm();
        if (lengths == 0.0) continue;  // coincident points: the cut refuses them by name
        const double angleDeg =
            std::acos(std::clamp(back.dot(ahead) / lengths, -1.0, 1.0)) * 180.0 / kPi;
        if (angleDeg >= limits.minInteriorAngleDeg) continue;
        warnings.push_back({MarginWarning::Kind::Sliver, i, angleDeg,
                            "The margin turns back at point " + std::to_string(i + 1) + ": " +
                                fixedText(angleDeg, 0) + "° between its sides (a sliver; the bur " +
                                "follows no turn under " +
                                fixedText(limits.minInteriorAngleDeg, 0) + "°)."});
    }
    return warnings;
}

}  // namespace vp
