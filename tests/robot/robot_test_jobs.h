#pragma once
// Test trajectories in the robot frame: one layer over a curved 8 x 10 mm patch of a labial
// face standing at (230, 0, -40) mm, approached and left along the feed axis (-z).

#include <cmath>
#include <string>

#include "robot/job.h"

namespace vp::robot::test {

/// A layer of `axialPoints` zig-zag points plus a 20-point approach and a 20-point retract.
inline Job layerJob(int axialPoints, double speed = 12) {
    Job job;
    job.frame = "robot";
    job.burDiameterMm = 1.2;
    Layer layer;
    layer.depthMm = 0.3;
    Pass axial;
    axial.kind = PassKind::Axial;
    axial.speedMmS = speed;
    const int rows = 20, perRow = axialPoints / rows;
    for (int i = 0; i < rows; ++i) {
        const double y = -5 + 10.0 * i / (rows - 1);
        for (int k = 0; k < perRow; ++k) {
            const int kk = i % 2 ? perRow - 1 - k : k;
            const double x = 226 + 8.0 * kk / (perRow - 1);
            const double z = -40 + 0.02 * std::hypot(x - 230, y);
            axial.points.push_back({x, y, z});
        }
    }
    Pass approach, retract;
    approach.kind = PassKind::Approach;
    retract.kind = PassKind::Retract;
    approach.speedMmS = retract.speedMmS = 2 * speed;
    const auto first = axial.points.front(), last = axial.points.back();
    for (int k = 0; k < 20; ++k) {
        approach.points.push_back({first[0], first[1], first[2] + 10 - 10.0 * k / 20});
        retract.points.push_back({last[0], last[1], last[2] + 10.0 * (k + 1) / 20});
    }
    layer.passes = {approach, axial, retract};
    job.layers.push_back(layer);
    job.envelope.min = {225, -6, -41};
    job.envelope.max = {235, 6, -29};
    job.envelopeFromPlan = true;
    return job;
}

}  // namespace vp::robot::test
