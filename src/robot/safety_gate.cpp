#include "safety_gate.h"

#include <cassert>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "errors.h"

namespace vp::robot {

namespace {

std::string where(int layer, const CheckedMove& m) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "layer " << layer + 1 << ", pass " << m.pass + 1
      << " (" << passKindName(m.kind) << "), point " << m.point + 1 << " (" << m.target.x << ", "
      << m.target.y << ", " << m.target.z << ") mm";
    return s.str();
}

std::string boxText(const Envelope& e) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "(" << e.min[0] << ", " << e.min[1] << ", "
      << e.min[2] << ")..(" << e.max[0] << ", " << e.max[1] << ", " << e.max[2] << ") mm";
    return s.str();
}

// A speed above the cap is refused, not lowered: the path was checked at the speed it names,
// and a file that asks for more was not planned so.
void checkSpeed(int layer, int pass, const Pass& p, double maxSpeedMmS) {
    const bool positive = p.speedMmS > 0 && std::isfinite(p.speedMmS);
    if (positive && p.speedMmS <= maxSpeedMmS) return;
    std::ostringstream s;
    s << "layer " << layer + 1 << ", pass " << pass + 1 << " (" << passKindName(p.kind)
      << "): speed " << p.speedMmS << " mm/s ";
    if (positive)
        s << "is above the cap of " << maxSpeedMmS << " mm/s";
    else
        s << "is not positive";
    throw SafetyError(s.str());
}

}  // namespace

size_t CheckedJob::points() const {
    size_t n = 0;
    for (const CheckedLayer& l : layers) n += l.moves.size();
    return n;
}

CheckedJob checkJob(const Job& job, const SafetyLimits& limits, std::optional<int> onlyLayer) {
    if (job.frame != "robot" && !limits.allowModelFrame)
        throw SafetyError("the trajectory is in the \"" + job.frame +
                          "\" frame, not the robot's: calibrate it first (plan --calibration) "
                          "or pass the explicit option to send it anyway");
    if (!(limits.maxSpeedMmS > 0)) throw SafetyError("the speed cap must be positive");
    if (onlyLayer && (*onlyLayer < 0 || *onlyLayer >= int(job.layers.size())))
        throw SafetyError("layer " + std::to_string(*onlyLayer + 1) +
                          " does not exist (the job has " + std::to_string(job.layers.size()) +
                          ")");
    CheckedJob out;
    out.envelope = job.envelope;
    out.arm = limits.arm;
    out.pathCheckStepMm = limits.pathCheckStepMm;
    for (int l = 0; l < int(job.layers.size()); ++l) {
        if (onlyLayer && l != *onlyLayer) continue;
        CheckedLayer layer;
        layer.layer = l;
        layer.depthMm = job.layers[l].depthMm;
        const auto& passes = job.layers[l].passes;
        for (int p = 0; p < int(passes.size()); ++p) {
            const Pass& pass = passes[p];
            checkSpeed(l, p, pass, limits.maxSpeedMmS);
            for (int k = 0; k < int(pass.points.size()); ++k) {
                const auto& q = pass.points[k];
                CheckedMove m;
                m.target = Pose{q[0], q[1], q[2], limits.toolR};
                m.speedMmS = pass.speedMmS;
                m.kind = pass.kind;
                m.pass = p;
                m.point = k;
                if (!job.envelope.contains(q))
                    throw SafetyError(where(l, m) + " lies outside the allowed envelope " +
                                      boxText(job.envelope));
                const Reach r = checkReach(m.target, limits.arm);
                if (!r.ok()) throw SafetyError(where(l, m) + " is unreachable: " + r.reason());
                if (!layer.moves.empty()) {
                    const SegmentReach s = checkSegment(layer.moves.back().target, m.target,
                                                        limits.arm, limits.pathCheckStepMm);
                    if (!s.reach.ok())
                        throw SafetyError("the straight move to " + where(l, m) +
                                          " leaves the workspace: " + s.reach.reason());
                }
                layer.moves.push_back(m);
            }
        }
        out.layers.push_back(std::move(layer));
    }
    return out;
}

MoveLimits moveLimits(const CheckedJob& job, bool inEnvelope) {
    MoveLimits limits;
    limits.arm = job.arm;
    limits.pathCheckStepMm = job.pathCheckStepMm;
    if (inEnvelope) limits.envelope = job.envelope;
    return limits;
}

void checkMove(const Pose& from, const Pose& to, const MoveLimits& limits,
               const std::string& what) {
    assert(limits.pathCheckStepMm > 0);
    std::ostringstream t;
    t << what << " to " << pointText(to);
    if (!std::isfinite(to.x) || !std::isfinite(to.y) || !std::isfinite(to.z) ||
        !std::isfinite(to.r))
        throw SafetyError(t.str() + " is refused: a coordinate is not a finite number");
    if (limits.envelope && !limits.envelope->contains({to.x, to.y, to.z}))
        throw SafetyError(t.str() + " would leave the allowed envelope " +
                          boxText(*limits.envelope));
    const SegmentReach s = checkSegment(from, to, limits.arm, limits.pathCheckStepMm);
    if (!s.reach.ok()) {
        const Pose at{from.x + s.t * (to.x - from.x), from.y + s.t * (to.y - from.y),
                      from.z + s.t * (to.z - from.z), to.r};
        t << " leaves the workspace at " << std::fixed << std::setprecision(1) << 100 * s.t
          << " % of the way, at " << pointText(at) << ": " << s.reach.reason();
        throw SafetyError(t.str());
    }
}

}  // namespace vp::robot
