#include "simplification.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "edge_collapser.h"
#include "errors.h"
#include "hausdorff.h"

namespace vp {

namespace {

using collapse::Collapse;
using collapse::largestError;
using collapse::replayCollapses;

// A prefix of the collapse log and the mesh it gives.
struct Prefix {
    std::size_t count = 0;
    TriangleMesh mesh;
    double distanceMm = 0.0;
};

// The quadric error under-reads the Hausdorff distance, so the whole log may overshoot the
// bound: find a long prefix within it. On a smooth surface the distance falls about like a power
// of the face count (d ∝ faces⁻¹ for a fixed shape), so each trial fits d = C·facesᵝ through the
// two nearest measurements around the bound (β = −1 while only the one beyond it is known) and
// aims a little inside the bound. The search keeps the longest prefix measured within the bound;
// the empty prefix, the input itself, always is.
Prefix backOffToBound(const TriangleMesh& input, const std::vector<Collapse>& log, Prefix over,
                      double maxErrorMm, const HausdorffMeter& meter,
                      const ProgressCallback& progress) {
    constexpr int kMaxTrials = 6;
    constexpr double kAim = 0.95, kGoodEnough = 0.85;
    auto facesAt = [&](std::size_t count) {
        return count ? log[count - 1].facesAfter : input.faceCount();
    };
    Prefix good;
    good.mesh = replayCollapses(input, log, 0);
    const std::size_t closeEnough = std::max<std::size_t>(1, over.count / 200);
    for (int trial = 0; trial < kMaxTrials && over.count - good.count > closeEnough &&
                        good.distanceMm < kGoodEnough * maxErrorMm;
         ++trial) {
        if (progress && !progress(double(trial) / kMaxTrials)) throw CancelledError();
        const double overFaces = facesAt(over.count), goodFaces = facesAt(good.count);
        const double beta = good.distanceMm > 0.0 ? std::log(over.distanceMm / good.distanceMm) /
                                                        std::log(overFaces / goodFaces)
                                                  : -1.0;
        const double faces = overFaces * std::pow(kAim * maxErrorMm / over.distanceMm, 1.0 / beta);
        // The first prefix with at most that many faces (facesAfter falls along the log).
        std::size_t next =
            static_cast<std::size_t>(
                std::partition_point(log.begin() + good.count, log.begin() + over.count,
                                     [&](const Collapse& c) { return c.facesAfter > faces; }) -
                log.begin()) +
            1;
        if (!(next > good.count && next < over.count))
            next = good.count + (over.count - good.count) / 2;
        Prefix trialPrefix{next, replayCollapses(input, log, next), 0.0};
        trialPrefix.distanceMm = meter.measure(trialPrefix.mesh).symmetricMm();
        (trialPrefix.distanceMm <= maxErrorMm ? good : over) = std::move(trialPrefix);
    }
    return good;
}

void checkOptions(const SimplifyOptions& o) {
    auto fail = [](const std::string& what) { throw InvalidInputError("simplify: " + what); };
    if (o.targetFaces < 0)
        fail("target face count must not be negative, got " + std::to_string(o.targetFaces));
    if (!(o.maxErrorMm >= 0.0) || !std::isfinite(o.maxErrorMm))
        fail("maximum error must be a non-negative number of mm, got " +
             std::to_string(o.maxErrorMm));
    if (o.targetFaces == 0 && o.maxErrorMm == 0.0)
        fail("give a target face count or a maximum error in mm");
    if (!(o.maxNormalChangeDeg > 0.0 && o.maxNormalChangeDeg <= 180.0))
        fail("maximum normal change must be in (0, 180] degrees, got " +
             std::to_string(o.maxNormalChangeDeg));
    if (!(o.minTriangleQuality >= 0.0 && o.minTriangleQuality < 1.0))
        fail("minimum triangle quality must be in [0, 1), got " +
             std::to_string(o.minTriangleQuality));
    if (!(o.borderToleranceMm >= 0.0) || !std::isfinite(o.borderToleranceMm))
        fail("border tolerance must be a non-negative number of mm, got " +
             std::to_string(o.borderToleranceMm));
    if (!(o.boundaryWeight >= 0.0) || !std::isfinite(o.boundaryWeight))
        fail("border weight must be a non-negative number, got " +
             std::to_string(o.boundaryWeight));
}

// The input vertex of each result vertex when every result vertex is an input vertex at its
// exact position: replayCollapses keeps the input order, so the result's vertices are a
// subsequence of the input's, matched in one walk.
std::vector<int> inputVertices(const TriangleMesh& input, const TriangleMesh& result) {
    std::vector<int> index(result.positions.size());
    int i = 0;
    for (size_t j = 0; j < result.positions.size(); ++j) {
        while (input.positions[i] != result.positions[j]) ++i;
        index[j] = i++;
    }
    return index;
}

}  // namespace

SimplifyResult simplifyMesh(const TriangleMesh& mesh, const SimplifyOptions& options) {
    checkOptions(options);
    validateMesh(mesh);
    const bool bounded = options.maxErrorMm > 0.0;
    const bool measure = bounded || options.measureHausdorff;
    // Share of the progress bar for the collapses; measuring takes the rest.
    const double collapseShare = measure ? 0.5 : 1.0;

    collapse::EdgeCollapser collapser(mesh, options);
    collapser.run(options.targetFaces, options.progress, 0.0, collapseShare);
    const std::vector<Collapse>& log = collapser.log();

    SimplifyResult result;
    std::size_t count = log.size();
    result.mesh = replayCollapses(mesh, log, count);
    if (!measure) {
        result.collapses = static_cast<int>(count);
        result.quadricErrorMm = largestError(log, count);
        if (options.keepInputVertices) result.inputVertex = inputVertices(mesh, result.mesh);
        return result;
    }
    const HausdorffMeter meter(mesh);
    const double measureShare = bounded ? 0.1 : 1.0 - collapseShare;
    ProgressCallback measureProgress, backOffProgress;
    if (options.progress) {
        measureProgress = [&](double f) {
            return options.progress(collapseShare + measureShare * f);
        };
        backOffProgress = [&](double f) {
            return options.progress(collapseShare + measureShare +
                                    (1.0 - collapseShare - measureShare) * f);
        };
    }
    double distance = meter.measure(result.mesh, measureProgress).symmetricMm();
    if (bounded && distance > options.maxErrorMm) {
        Prefix within = backOffToBound(mesh, log, Prefix{count, std::move(result.mesh), distance},
                                       options.maxErrorMm, meter, backOffProgress);
        count = within.count;
        result.mesh = std::move(within.mesh);
        distance = within.distanceMm;
    }
    if (options.progress && !options.progress(1.0)) throw CancelledError();
    result.collapses = static_cast<int>(count);
    result.quadricErrorMm = largestError(log, count);
    result.hausdorffMm = distance;
    if (options.keepInputVertices) result.inputVertex = inputVertices(mesh, result.mesh);
    return result;
}

}  // namespace vp
