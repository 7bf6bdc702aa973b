// veneerprep-cli accuracy --theoretical FEATURES.csv --measured MEAS.csv [--confidence P]
// [--json]: the accuracy statistics of measured feature points (docs/method.md §15).

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "args.h"
#include "commands.h"
#include "trajectory/accuracy.h"
#include "trajectory/point_table.h"

namespace vp::cli {

namespace {

const char* const kAxisNames[3] = {"x", "y", "z"};

nlohmann::json optionalNumber(const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json toJson(const AccuracyReport& r) {
    nlohmann::json j;
    j["k1"] = optionalNumber(r.k1);
    j["points"] = nlohmann::json::array();
    for (const PointStatistics& p : r.points) {
        nlohmann::json point = {{"point", p.point}, {"n", p.n}};
        if (!r.k1) point["k1"] = p.k1;  // the points differ in n, so each has its own k1
        for (int axis = 0; axis < 3; ++axis) {
            const AxisStatistics& a = p.axes[axis];
            point[kAxisNames[axis]] = {
                {"mean", a.mean},       {"s", a.s},
                {"epsilon", a.epsilon}, {"rsd_percent", optionalNumber(a.rsdPercent)},
                {"ci_low", a.ciLow},    {"ci_high", a.ciHigh}};
        }
        j["points"].push_back(point);
    }
    for (int axis = 0; axis < 3; ++axis) {
        const AxisRanges& g = r.ranges[axis];
        j["ranges"][kAxisNames[axis]] = {
            {"epsilon", {g.epsilon.min, g.epsilon.max}},
            {"rsd_percent", g.rsdPercent ? nlohmann::json({g.rsdPercent->min, g.rsdPercent->max})
                                         : nlohmann::json(nullptr)},
            {"ci_width", {g.ciWidth.min, g.ciWidth.max}}};
    }
    return j;
}

void printTable(const AccuracyReport& r) {
    if (r.k1)
        std::printf("k1 = t(%.3f; %d) = %.4f (one-sided Student-t)\n", r.confidence,
                    r.points[0].n - 1, *r.k1);
    std::printf("%-6s %3s %4s %12s %10s %10s %9s %27s\n", "point", "n", "axis", "mean mm", "s mm",
                "eps mm", "RSD %", "interval mm");
    for (const PointStatistics& p : r.points)
        for (int axis = 0; axis < 3; ++axis) {
            const AxisStatistics& a = p.axes[axis];
            char rsd[32] = "-";
            if (a.rsdPercent) std::snprintf(rsd, sizeof rsd, "%.4f", *a.rsdPercent);
            std::printf("%-6s %3d %4s %12.4f %10.4f %10.4f %9s   [%11.4f, %11.4f]\n",
                        axis == 0 ? p.point.c_str() : "", p.n, kAxisNames[axis], a.mean, a.s,
                        a.epsilon, rsd, a.ciLow, a.ciHigh);
        }
    std::printf("ranges over %zu points:\n", r.points.size());
    for (int axis = 0; axis < 3; ++axis) {
        const AxisRanges& g = r.ranges[axis];
        char rsd[64] = "-";
        if (g.rsdPercent)
            std::snprintf(rsd, sizeof rsd, "%.4f – %.4f", g.rsdPercent->min, g.rsdPercent->max);
        std::printf("  %s  eps %.4f – %.4f mm   RSD %s %%   interval width %.4f – %.4f mm\n",
                    kAxisNames[axis], g.epsilon.min, g.epsilon.max, rsd, g.ciWidth.min,
                    g.ciWidth.max);
    }
}

}  // namespace

int runAccuracy(const CommandArgs& argv) {
    const Args args(argv, {"--theoretical", "--measured", "--confidence"}, {"--json"});
    if (!args.positionals().empty())
        throw UsageError("unexpected argument '" + args.positionals()[0] + "'");
    const std::vector<NamedPoint> theoretical = readPointTable(args.required("--theoretical"));
    const std::vector<NamedPoint> measured = readPointTable(args.required("--measured"));
    const double confidence = args.number("--confidence", 0.95);
    if (!(confidence > 0.0 && confidence < 1.0))
        throw UsageError("--confidence must be inside (0, 1), e.g. 0.95");
    const AccuracyReport report = analyseAccuracy(theoretical, measured, confidence);
    if (args.flag("--json"))
        std::cout << toJson(report).dump() << "\n";
    else
        printTable(report);
    return 0;
}

}  // namespace vp::cli
