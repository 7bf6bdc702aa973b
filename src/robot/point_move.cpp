#include "point_move.h"

#include <cmath>
#include <vector>

#include "errors.h"
#include "motion_model.h"

namespace vp::robot {

namespace {

// Queues the checked legs one by one at the transit speed, each waited for before the next.
// \throw the error `stopped` makes as soon as a stop is requested.
template <class Stopped>
void runLegs(Magician& robot, const Pose& start, const std::vector<Pose>& legs,
             const Stopped& stopped) {
    const double speed = robot.options().transitSpeedMmS;
    robot.queueCartesianSpeed(speed);
    Pose from = start;
    for (const Pose& p : legs) {
        if (robot.stopRequested()) throw stopped();
        // A bound on the leg's run time for the driver (used only when its reply is lost) and
        // a deadline for the wait: the arm's time by the motion model and a 2 s margin.
        const double seconds =
            straightMoveProfile(distanceMm(from, p), speed, robot.options().accelerationMmS2)
                .seconds() +
            2.0;
        const uint64_t index = robot.queueMove(p, seconds);
        robot.waitFor(index, 2 * seconds + 5.0, "the move");
        // A force-stopped leg counts as finished: the stop, not the index, ends the move.
        if (robot.stopRequested()) throw stopped();
        from = p;
    }
}

}  // namespace

void moveToPoint(Magician& robot, const Pose& target, double approachMm, const MoveLimits& limits) {
    robot.requireToolOf(limits.arm, "the move to " + pointText(target));
    if (!std::isfinite(approachMm))
        throw SafetyError("the move to " + pointText(target) +
                          " is refused: its approach height is not a finite number");
    std::vector<Pose> legs;
    std::vector<std::string> names;
    if (approachMm > 0) {
        legs.push_back({target.x, target.y, target.z + approachMm, target.r});
        names.push_back("the move to " + pointText(target) + ": its approach");
    }
    legs.push_back(target);
    names.push_back("the move");
    // Every leg is checked before the first is queued: a refused point leaves the arm where
    // it stands.
    const Pose start = robot.state().pose;
    Pose from = start;
    for (size_t k = 0; k < legs.size(); ++k) {
        checkMove(from, legs[k], limits, names[k]);
        from = legs[k];
    }
    // The driver refuses every queued command once a stop is requested (under the lock the stop
    // takes); asking first only names the move in the message.
    const auto stopped = [&] {
        return StoppedError("the move to " + pointText(target) +
                            " was stopped by the emergency stop");
    };
    if (robot.stopRequested()) throw stopped();
    runLegs(robot, start, legs, stopped);
}

bool liftOutOfCut(Magician& robot, double clearZ, const MoveLimits& limits) {
    robot.requireToolOf(limits.arm, "the lift out of the cut");
    if (!std::isfinite(clearZ))
        throw SafetyError("the lift out of the cut is refused: its height is not a finite number");
    const Pose start = robot.state().pose;
    if (start.z >= clearZ) return false;
    Pose top = start;
    top.z = clearZ;
    checkMove(start, top, limits, "the lift out of the cut");
    const auto stopped = [] {
        return StoppedError("the lift out of the cut was stopped by the emergency stop");
    };
    if (robot.stopRequested()) throw stopped();
    runLegs(robot, start, {top}, stopped);
    return true;
}

}  // namespace vp::robot
