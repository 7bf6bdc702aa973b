#include "accuracy.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <map>

#include "mesh/errors.h"

namespace vp {

double studentTQuantile(double probability, int degreesOfFreedom) {
    if (!(probability > 0.0 && probability < 1.0))
        throw InvalidInputError("confidence " + std::to_string(probability) +
                                " is not inside (0, 1)");
    if (degreesOfFreedom < 1)
        throw InvalidInputError("Student-t quantile needs at least 1 degree of freedom");
    const boost::math::students_t distribution(static_cast<double>(degreesOfFreedom));
    return boost::math::quantile(distribution, probability);
}

namespace {

AxisStatistics axisStatistics(const std::vector<double>& values, double theoretical, double k1) {
    const double n = static_cast<double>(values.size());
    AxisStatistics a;
    for (const double v : values) a.mean += v;
    a.mean /= n;
    double squares = 0.0;
    for (const double v : values) squares += (v - a.mean) * (v - a.mean);
    a.s = std::sqrt(squares / (n - 1.0));
    a.epsilon = std::abs(a.mean - theoretical);
    if (a.mean != 0.0) a.rsdPercent = a.s / std::abs(a.mean) * 100.0;
    a.ciLow = a.mean - k1 * a.s;
    a.ciHigh = a.mean + k1 * a.s;
    return a;
}

void widen(ValueRange& r, double v, bool first) {
    if (first) {
        r.min = r.max = v;
    } else {
        r.min = std::min(r.min, v);
        r.max = std::max(r.max, v);
    }
}

}  // namespace

AccuracyReport analyseAccuracy(const std::vector<NamedPoint>& theoretical,
                               const std::vector<NamedPoint>& measured, double confidence) {
    studentTQuantile(confidence, 1);  // validates the confidence
    std::map<std::string, size_t> index;
    for (size_t i = 0; i < theoretical.size(); ++i)
        if (!index.emplace(theoretical[i].name, i).second)
            throw InvalidInputError("theoretical point '" + theoretical[i].name +
                                    "' appears twice");
    std::vector<std::vector<Vec3>> samples(theoretical.size());
    for (const NamedPoint& m : measured) {
        const auto it = index.find(m.name);
        if (it == index.end())
            throw InvalidInputError("measured point '" + m.name + "'" +
                                    (m.line ? " (line " + std::to_string(m.line) + ")" : "") +
                                    " has no theoretical position");
        samples[it->second].push_back(m.position);
    }
    AccuracyReport report;
    report.confidence = confidence;
    for (size_t i = 0; i < theoretical.size(); ++i) {
        const std::vector<Vec3>& s = samples[i];
        if (s.empty()) continue;
        if (s.size() < 2)
            throw InvalidInputError("point '" + theoretical[i].name +
                                    "' has 1 measurement; the standard deviation needs 2");
        PointStatistics p;
        p.point = theoretical[i].name;
        p.n = static_cast<int>(s.size());
        p.k1 = studentTQuantile(confidence, p.n - 1);
        for (int axis = 0; axis < 3; ++axis) {
            std::vector<double> values(s.size());
            for (size_t k = 0; k < s.size(); ++k) values[k] = s[k][axis];
            p.axes[axis] = axisStatistics(values, theoretical[i].position[axis], p.k1);
        }
        report.points.push_back(p);
    }
    if (report.points.empty()) throw InvalidInputError("no theoretical point was measured");
    bool sameN = true;
    for (const PointStatistics& p : report.points) sameN = sameN && p.n == report.points[0].n;
    if (sameN) report.k1 = report.points[0].k1;
    for (int axis = 0; axis < 3; ++axis) {
        AxisRanges& r = report.ranges[axis];
        for (size_t i = 0; i < report.points.size(); ++i) {
            const PointStatistics& p = report.points[i];
            const AxisStatistics& a = p.axes[axis];
            widen(r.epsilon, a.epsilon, i == 0);
            widen(r.ciWidth, a.ciHigh - a.ciLow, i == 0);
            if (a.rsdPercent) {
                if (!r.rsdPercent) r.rsdPercent = ValueRange{*a.rsdPercent, *a.rsdPercent};
                widen(*r.rsdPercent, *a.rsdPercent, false);
            }
        }
    }
    return report;
}

}  // namespace vp
