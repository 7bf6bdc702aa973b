#include "kinematics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace vp::robot {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

}  // namespace

double distanceMm(const Pose& a, const Pose& b) {
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                     (a.z - b.z) * (a.z - b.z));
}

std::string pointText(const Pose& p) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "(" << p.x << ", " << p.y << ", " << p.z << ") mm";
    return s.str();
}

std::string Reach::reason() const {
    std::ostringstream m;
    m << std::fixed << std::setprecision(2);
    switch (failure) {
        case ReachFailure::None:
            m << "reachable";
            break;
        case ReachFailure::OutOfReach:
            m << "wrist " << value << " mm from the shoulder, outside the arm's reach " << min
              << ".." << max << " mm";
            break;
        case ReachFailure::OnBaseAxis:
            m << "wrist " << value << " mm from the base axis, on or behind it";
            break;
        case ReachFailure::JointLimit:
            m << "J" << joint << " = " << value << "° beyond its limit " << min << ".." << max
              << "°";
            break;
        case ReachFailure::Parallelogram:
            m << "parallelogram angle 90° + J2 - J3 = " << value << "° beyond its limit " << min
              << ".." << max << "°";
            break;
    }
    return m.str();
}

Pose forwardKinematics(const JointAngles& q, const ArmModel& arm) {
    const double h =
        arm.rearArm * std::sin(q.j2 * kDeg) + arm.foreArm * std::cos(q.j3 * kDeg) + arm.tool.x;
    const double c1 = std::cos(q.j1 * kDeg), s1 = std::sin(q.j1 * kDeg);
    Pose p;
    p.x = h * c1 - arm.tool.y * s1;
    p.y = h * s1 + arm.tool.y * c1;
    p.z = arm.rearArm * std::cos(q.j2 * kDeg) - arm.foreArm * std::sin(q.j3 * kDeg) - arm.tool.z;
    p.r = q.j1 + q.j4;
    return p;
}

Reach checkReach(const Pose& p, const ArmModel& arm) {
    Reach out;
    const double L1 = arm.rearArm, L2 = arm.foreArm;
    const double h2 = p.x * p.x + p.y * p.y - arm.tool.y * arm.tool.y;
    const double h = h2 > 0 ? std::sqrt(h2) : 0.0;
    const double dH = h - arm.tool.x;  // wrist's horizontal distance from the J1 axis
    const double dV = p.z + arm.tool.z;
    if (h2 <= 0 || dH <= 1e-6) {
        out.failure = ReachFailure::OnBaseAxis;
        out.value = dH;
        return out;
    }
    const double d = std::hypot(dH, dV);
    const double c = (L1 * L1 + d * d - L2 * L2) / (2 * L1 * d);
    if (!(std::abs(c) <= 1.0)) {
        out.failure = ReachFailure::OutOfReach;
        out.value = d;
        out.min = std::abs(L1 - L2);
        out.max = L1 + L2;
        return out;
    }
    const double theta1 = std::acos(c) + std::atan(dV / dH);
    JointAngles& q = out.joints;
    q.j1 = (std::atan2(p.y, p.x) - std::atan2(arm.tool.y, h)) / kDeg;
    q.j2 = 90.0 - theta1 / kDeg;
    q.j3 = std::atan2(L1 * std::sin(theta1) - dV, dH - L1 * std::cos(theta1)) / kDeg;
    q.j4 = p.r - q.j1;
    const double angles[4] = {q.j1, q.j2, q.j3, q.j4};
    for (int i = 0; i < 4; ++i) {
        if (angles[i] < arm.limits.min[i] || angles[i] > arm.limits.max[i]) {
            out.failure = ReachFailure::JointLimit;
            out.joint = i + 1;
            out.value = angles[i];
            out.min = arm.limits.min[i];
            out.max = arm.limits.max[i];
            return out;
        }
    }
    const double linkage = 90.0 + q.j2 - q.j3;
    if (linkage < arm.limits.parallelogramMin || linkage > arm.limits.parallelogramMax) {
        out.failure = ReachFailure::Parallelogram;
        out.value = linkage;
        out.min = arm.limits.parallelogramMin;
        out.max = arm.limits.parallelogramMax;
    }
    return out;
}

std::optional<JointAngles> inverseKinematics(const Pose& p, const ArmModel& arm) {
    const Reach r = checkReach(p, arm);
    if (!r.ok()) return std::nullopt;
    return r.joints;
}

SegmentReach checkSegment(const Pose& a, const Pose& b, const ArmModel& arm, double stepMm) {
    assert(stepMm > 0);
    const double len = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                                 (b.z - a.z) * (b.z - a.z));
    const int steps = std::max(1, static_cast<int>(std::ceil(len / stepMm)));
    SegmentReach out;
    for (int i = 0; i <= steps; ++i) {
        const double t = double(i) / steps;
        const Pose p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z),
                     a.r + t * (b.r - a.r)};
        out.reach = checkReach(p, arm);
        out.t = t;
        if (!out.reach.ok()) return out;
    }
    return out;
}

}  // namespace vp::robot
