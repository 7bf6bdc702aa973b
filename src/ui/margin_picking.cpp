#include "margin_picking.h"

#include <algorithm>
#include <limits>

namespace vp {

namespace {

double distanceToSegment(const ScreenPoint& p, const ScreenPoint& a, const ScreenPoint& b) {
    const ScreenPoint ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

}  // namespace

int nearestScreenPoint(const std::vector<ScreenPoint>& points, const ScreenPoint& click,
                       double tolerancePixels) {
    int best = -1;
    double bestDistance = tolerancePixels;
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
        const double d = (points[i] - click).norm();
        if (d <= bestDistance) {
            best = i;
            bestDistance = d;
        }
    }
    return best;
}

int marginInsertionIndex(const std::vector<ScreenPoint>& points, bool closed,
                         const ScreenPoint& click, double tolerancePixels) {
    const int n = static_cast<int>(points.size());
    const int segments = closed && n > 2 ? n : n - 1;
    int index = n;
    double best = tolerancePixels;
    for (int i = 0; i < segments; ++i) {
        const double d = distanceToSegment(click, points[i], points[(i + 1) % n]);
        if (d <= best) {
            best = d;
            index = i + 1;
        }
    }
    return index;
}

}  // namespace vp
