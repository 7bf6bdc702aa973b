#include "insertion_axis.h"

#include <cmath>
#include <sstream>

#include "mesh/errors.h"

namespace vp {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 unit(const Vec3& v, const char* what) {
    if (!v.allFinite() || !(v.norm() > 1e-12))
        throw InvalidInputError(std::string("insertion axis: the ") + what +
                                " direction is not a finite, non-zero vector");
    return v.normalized();
}

}  // namespace

InsertionFrame insertionFrame(const Vec3& feed, const Vec3& incisal, const Vec3& mesial) {
    InsertionFrame f;
    f.feed = unit(feed, "feed");
    const Vec3 i = unit(incisal, "incisal");
    const Vec3 m = unit(mesial, "mesial");
    f.incisal = i - i.dot(f.feed) * f.feed;
    if (f.incisal.norm() < 1e-6)
        throw InvalidInputError("insertion axis: the incisal direction runs along the feed");
    f.incisal.normalize();
    // Across the tooth, on the mesial side.
    f.mesial = f.incisal.cross(f.feed);
    if (std::abs(f.mesial.dot(m)) < 1e-6)
        throw InvalidInputError(
            "insertion axis: the mesial direction runs along the feed or the incisal direction");
    if (f.mesial.dot(m) < 0.0) f.mesial = -f.mesial;
    return f;
}

// The veneer comes from −feed + tan(a)·mesial + tan(b)·incisal: each tilt is the angle seen in
// the view whose plane holds the feed and that direction (docs/method.md §31).
Vec3 insertionDirection(const InsertionFrame& frame, const InsertionTilt& tilt) {
    for (double deg : {tilt.mesialDeg, tilt.incisalDeg})
        if (!std::isfinite(deg) || !(std::abs(deg) < 90.0)) {
            std::ostringstream s;
            s << "insertion axis: a tilt must lie between -90° and 90°, not " << deg << "°";
            throw InvalidInputError(s.str());
        }
    const Vec3 from = -frame.feed + std::tan(tilt.mesialDeg * kPi / 180.0) * frame.mesial +
                      std::tan(tilt.incisalDeg * kPi / 180.0) * frame.incisal;
    return -from.normalized();
}

InsertionTilt insertionTilt(const InsertionFrame& frame, const Vec3& insertion) {
    const Vec3 from = -unit(insertion, "insertion");
    const double labial = -from.dot(frame.feed);
    if (!(labial > 1e-9))
        throw InvalidInputError(
            "insertion axis: the direction does not point into the tooth (90° or more from the "
            "feed direction)");
    return {std::atan2(from.dot(frame.mesial), labial) * 180.0 / kPi,
            std::atan2(from.dot(frame.incisal), labial) * 180.0 / kPi};
}

}  // namespace vp
