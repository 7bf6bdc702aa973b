#pragma once
// Accuracy analysis of the feature points (docs/method.md §15): per point and axis, from n repeated
// measurements, the mean x̄, the sample standard deviation s (n − 1 in the denominator), the
// fixed-point error ε = |x̄ − x_theoretical|, the relative standard deviation
// RSD = s / |x̄| × 100 % and the interval [x̄ − k1·s, x̄ + k1·s], with k1 the one-sided
// Student-t quantile t(confidence; n − 1) as the study used it (95 %, n = 5: k1 = 2.132);
// plus the ranges of ε, RSD and interval width 2·k1·s over all points.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "point_table.h"

namespace vp {

/// The one-sided Student-t quantile t(probability; degreesOfFreedom) (Boost.Math).
/// \throw InvalidInputError unless 0 < probability < 1 and degreesOfFreedom ≥ 1.
double studentTQuantile(double probability, int degreesOfFreedom);

struct AxisStatistics {
    double mean = 0.0;
    double s = 0.0;                    ///< sample standard deviation, mm
    double epsilon = 0.0;              ///< |mean − theoretical|, mm
    std::optional<double> rsdPercent;  ///< none when the mean is 0
    double ciLow = 0.0;
    double ciHigh = 0.0;
};

struct PointStatistics {
    std::string point;
    int n = 0;
    double k1 = 0.0;
    std::array<AxisStatistics, 3> axes;  ///< x, y, z
};

struct ValueRange {
    double min = 0.0;
    double max = 0.0;
};

struct AxisRanges {
    ValueRange epsilon;
    std::optional<ValueRange> rsdPercent;  ///< over the points whose RSD is defined
    ValueRange ciWidth;                    ///< 2·k1·s
};

struct AccuracyReport {
    double confidence = 0.95;
    std::optional<double> k1;             ///< shared by all points when they have the same n
    std::vector<PointStatistics> points;  ///< in the theoretical table's order
    std::array<AxisRanges, 3> ranges;
};

/// Statistics of every theoretical point that was measured (theoretical points without
/// measurements are left out).
/// \throw InvalidInputError when a theoretical name repeats, a measured point has no
/// theoretical position, a point has fewer than 2 measurements, nothing was measured, or
/// the confidence is not inside (0, 1).
AccuracyReport analyseAccuracy(const std::vector<NamedPoint>& theoretical,
                               const std::vector<NamedPoint>& measured, double confidence = 0.95);

}  // namespace vp
