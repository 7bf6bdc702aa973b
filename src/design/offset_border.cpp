#include "offset_border.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace vp {

namespace {

// How far along the loop from a corrected foldback the Laplacian smoothing reaches.
constexpr int kSmoothingReach = 2;

int wrap(int i, int n) {
    return i < 0 ? i + n : (i >= n ? i - n : i);
}

bool turnsBack(const Vec3& pre, const Vec3& cur, const Vec3& next) {
    return (cur - pre).dot(next - cur) < 0.0;
}

// The margin turns by less than 45° at cur: there a border turning back is the offset's fold.
bool smoothAt(const Vec3& pre, const Vec3& cur, const Vec3& next) {
    const Vec3 a = cur - pre, b = next - cur;
    return a.dot(b) >= std::sqrt(0.5) * a.norm() * b.norm();
}

// Puts border vertices a+1 … z−1 (cyclic; z == a means the whole loop) back on the corrected
// polyline border[a..z] at the normalised arc-length parameters they had on `reference` (the
// border before the correction) over the same run.
void reparameteriseRun(const std::vector<Vec3>& reference, std::vector<Vec3>& border, int a, int z,
                       std::vector<Vec3>& run, std::vector<double>& along) {
    const int n = static_cast<int>(reference.size());
    const int count = (z - a + n - 1) % n + 2;  // run length including both ends
    run.clear();
    along.clear();
    double referenceLength = 0.0, runLength = 0.0;
    along.push_back(0.0);
    run.push_back(border[a]);
    for (int k = 1; k < count; ++k) {
        const int i = wrap(a + k, n), prev = wrap(a + k - 1, n);
        referenceLength += (reference[i] - reference[prev]).norm();
        along.push_back(referenceLength);
        run.push_back(border[i]);
        runLength += (run[k] - run[k - 1]).norm();
    }
    if (referenceLength <= 0.0 || runLength <= 0.0) return;
    // Walk the corrected polyline once; targets increase with k.
    int segment = 1;
    double segmentStart = 0.0;
    for (int k = 1; k + 1 < count; ++k) {
        const double target = along[k] / referenceLength * runLength;
        double segmentLength = (run[segment] - run[segment - 1]).norm();
        while (segment + 1 < count && segmentStart + segmentLength < target) {
            segmentStart += segmentLength;
            ++segment;
            segmentLength = (run[segment] - run[segment - 1]).norm();
        }
        const double t = segmentLength > 0.0
                             ? std::clamp((target - segmentStart) / segmentLength, 0.0, 1.0)
                             : 0.0;
        border[wrap(a + k, n)] = run[segment - 1] + t * (run[segment] - run[segment - 1]);
    }
}

}  // namespace

std::vector<int> offsetFoldbacks(const std::vector<Vec3>& margin, const std::vector<Vec3>& border) {
    assert(margin.size() == border.size() && margin.size() >= 3);
    const int n = static_cast<int>(border.size());
    std::vector<int> folds;
    for (int i = 0; i < n; ++i) {
        const int pre = wrap(i - 1, n), next = wrap(i + 1, n);
        if (turnsBack(border[pre], border[i], border[next]) &&
            smoothAt(margin[pre], margin[i], margin[next]))
            folds.push_back(i);
    }
    return folds;
}

BorderRepairResult repairOffsetBorder(const std::vector<Vec3>& margin, std::vector<Vec3>& border,
                                      const std::vector<double>& wallHeights,
                                      const BorderRepairOptions& options) {
    const int n = static_cast<int>(border.size());
    assert(static_cast<int>(margin.size()) == n && static_cast<int>(wallHeights.size()) == n);
    std::vector<char> anchored(n, 0);
    std::vector<int> anchors;
    for (int i = 0; i < n; ++i) {
        if (wallHeights[i] < options.anchorHeightMm) {
            anchored[i] = 1;
            border[i] = margin[i];
        }
        // The arc-length parameter needs an origin: vertex 0 unless a true anchor exists.
        if (anchored[i] || (i == 0)) anchors.push_back(i);
    }
    if (anchors.size() > 1 && !anchored[0]) anchors.erase(anchors.begin());

    BorderRepairResult result;
    std::vector<Vec3> moved, run;
    std::vector<double> along;
    // Vertices near a corrected foldback; only there are cusps left to smooth.
    std::vector<char> nearFold(n, 0);
    const std::vector<Vec3> reference = border;
    for (int round = 0; round < options.maxRounds; ++round) {
        std::vector<int> folds = offsetFoldbacks(margin, border);
        folds.erase(std::remove_if(folds.begin(), folds.end(), [&](int i) { return anchored[i]; }),
                    folds.end());
        if (folds.empty()) break;
        moved.clear();
        for (int i : folds)
            moved.push_back(0.5 * (border[wrap(i - 1, n)] + border[wrap(i + 1, n)]));
        for (size_t k = 0; k < folds.size(); ++k) {
            border[folds[k]] = moved[k];
            for (int j = -kSmoothingReach; j <= kSmoothingReach; ++j)
                nearFold[wrap(folds[k] + j, n)] = 1;
        }
        result.foldbacksMoved += static_cast<int>(folds.size());
        ++result.rounds;
        for (size_t k = 0; k < anchors.size(); ++k)
            reparameteriseRun(reference, border, anchors[k], anchors[(k + 1) % anchors.size()], run,
                              along);
    }

    if (result.rounds == 0) return result;  // nothing folded: the border stays as offset

    // (c) Laplacian smoothing of the offset vectors around the corrections, then every
    // border vertex back to its wall height (the re-parameterisation slid them all).
    std::vector<Vec3> offset(n), smoothed(n);
    for (int i = 0; i < n; ++i) offset[i] = border[i] - margin[i];
    for (int it = 0; it < options.smoothingIterations; ++it) {
        for (int i = 0; i < n; ++i) {
            const Vec3 average = 0.5 * (offset[wrap(i - 1, n)] + offset[wrap(i + 1, n)]);
            smoothed[i] = anchored[i] || !nearFold[i]
                              ? offset[i]
                              : Vec3(offset[i] + options.smoothingWeight * (average - offset[i]));
        }
        offset.swap(smoothed);
    }
    for (int i = 0; i < n; ++i) {
        if (anchored[i]) continue;
        const double len = offset[i].norm();
        if (len > 0.0) border[i] = margin[i] + offset[i] * (wallHeights[i] / len);
    }
    const std::vector<int> left = offsetFoldbacks(margin, border);
    result.remaining = static_cast<int>(
        std::count_if(left.begin(), left.end(), [&](int i) { return !anchored[i]; }));
    return result;
}

}  // namespace vp
