#pragma once
// The veneer's insertion direction set by two angles, as the dentist tilts it from the bur's feed
// direction (docs/method.md §31): toward mesial (negative: distal), as seen in the incisal view,
// and toward incisal (negative: cervical), as seen in the mesial view. The veneer then comes
// from that side; the direction itself points into the tooth.

#include "mesh/triangle_mesh.h"

namespace vp {

/// The largest tilt the window and a project take, degrees: beyond it the veneer would slide in
/// along the labial face rather than onto it.
constexpr double kMaxInsertionTiltDeg = 60.0;

/// Tilts of the insertion direction from the feed direction, degrees, each in (−90, 90): the
/// angle of the direction the veneer comes from, projected on the plane of the feed and the
/// mesial (incisal) direction, from the labial normal. 0, 0: the feed direction.
struct InsertionTilt {
    double mesialDeg = 0.0;
    double incisalDeg = 0.0;
    bool isFeed() const { return mesialDeg == 0.0 && incisalDeg == 0.0; }
    bool operator==(const InsertionTilt& o) const {
        return mesialDeg == o.mesialDeg && incisalDeg == o.incisalDeg;
    }
    bool operator!=(const InsertionTilt& o) const { return !(*this == o); }
};

/// The tilts' frame: the feed direction (into the tooth) and the mesial and incisal directions
/// made perpendicular to it and to each other (incisal kept, mesial across).
struct InsertionFrame {
    Vec3 feed, mesial, incisal;
};
/// \throw InvalidInputError when a direction is not finite or zero, or the three are degenerate
///        (mesial and incisal along the feed, or along each other).
InsertionFrame insertionFrame(const Vec3& feed, const Vec3& incisal, const Vec3& mesial);

/// The unit insertion direction of `tilt` in `frame`.
/// \throw InvalidInputError when a tilt is not finite or not within (−90°, 90°).
Vec3 insertionDirection(const InsertionFrame& frame, const InsertionTilt& tilt);

/// The tilts of `insertion` (any length) in `frame`: the inverse of insertionDirection.
/// \throw InvalidInputError when it does not point into the tooth (its angle to the feed is 90°
///        or more), saying so.
InsertionTilt insertionTilt(const InsertionFrame& frame, const Vec3& insertion);

}  // namespace vp
