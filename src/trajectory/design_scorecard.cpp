#include "design_scorecard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "design/closed_bspline.h"
#include "design/margin_distance.h"
#include "design/margin_proposal.h"
#include "design/tooth_surface.h"
#include "design/undercuts.h"
#include "mesh/errors.h"

namespace vp {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The margin curve is sampled as the study samples it (docs/method.md §6.3).
constexpr int kMarginSamples = 200;
// Tolerance of the distances to the crown's landmarks, mm: the proposal keeps its distances
// within it (docs/method.md §26).
constexpr double kLandmarkToleranceMm = 0.1;

std::string fixed(double value, int digits = 2) {
    std::ostringstream out;
    out.precision(digits);
    out << std::fixed << value;
    return out.str();
}

// Largest turn between consecutive chords of the margin curve at equal arc length, and the turn
// over one chord of a circle the ball can follow (radius R): a margin bending more has a corner
// the finishing line pass cannot trace.
ScorecardLine marginSmoothness(const std::vector<Vec3>& points, double burRadiusMm) {
    const ClosedCubicBSpline curve(points);
    std::vector<Vec3> s;
    for (double t : curve.arcLengthParameters(kMarginSamples)) s.push_back(curve.position(t));
    double worst = 0.0;
    for (int i = 0; i < kMarginSamples; ++i) {
        const Vec3 a = s[(i + 1) % kMarginSamples] - s[i];
        const Vec3 b = s[(i + 2) % kMarginSamples] - s[(i + 1) % kMarginSamples];
        worst = std::max(worst, std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / kPi);
    }
    const double spacing = curve.length() / kMarginSamples;
    const double limit = spacing / burRadiusMm * 180.0 / kPi;
    ScorecardLine line{"margin_smooth",
                       CheckStatus::Pass,
                       worst,
                       limit,
                       "°",
                       "closed margin; largest turn between " + std::to_string(kMarginSamples) +
                           " samples " + fixed(spacing, 3) +
                           " mm apart, against a circle of the bur's radius " + fixed(burRadiusMm) +
                           " mm"};
    if (worst > 2.0 * limit)
        line.status = CheckStatus::Fail;
    else if (worst > limit)
        line.status = CheckStatus::Warning;
    return line;
}

// The margin's closest approach to the incisal edge and to the cervical line.
void landmarkLines(const ScorecardInputs& in, const std::vector<Vec3>& margin,
                   std::vector<ScorecardLine>& lines) {
    const MarginProposalOptions defaults;
    ProposedMargin landmarks;
    try {
        landmarks = proposeMargin(*in.scan);
    } catch (const InvalidInputError& e) {
        for (const char* key : {"incisal_edge_distance", "cervical_line_distance"})
            lines.push_back({key, CheckStatus::Warning, 0.0, 0.0, "mm",
                             std::string("not measured: ") + e.what()});
        return;
    }
    double incisal = std::numeric_limits<double>::infinity();
    double cervical = incisal;
    for (const Vec3& p : margin) {
        if (const auto d = distanceBelowIncisalEdge(landmarks, p)) incisal = std::min(incisal, *d);
        cervical = std::min(cervical, distanceToPolyline(p, landmarks.cervicalLine));
    }
    // Below the cervical line: the margin's lowest point against the line's lowest.
    double lowestMargin = incisal, lowestLine = incisal;
    for (const Vec3& p : margin) lowestMargin = std::min(lowestMargin, p.dot(landmarks.incisal));
    for (const Vec3& p : landmarks.cervicalLine)
        lowestLine = std::min(lowestLine, p.dot(landmarks.incisal));
    const bool onRoot = lowestMargin < lowestLine;

    const auto status = [](double value, double wanted) {
        return value >= wanted - kLandmarkToleranceMm ? CheckStatus::Pass
               : value > 0.0                          ? CheckStatus::Warning
                                                      : CheckStatus::Fail;
    };
    lines.push_back({"incisal_edge_distance", status(incisal, defaults.incisalOffsetMm), incisal,
                     defaults.incisalOffsetMm, "mm",
                     "the margin's closest approach below the incisal edge, along the long axis"});
    ScorecardLine c{"cervical_line_distance",
                    status(cervical, defaults.cervicalOffsetMm),
                    cervical,
                    defaults.cervicalOffsetMm,
                    "mm",
                    std::string("the margin's closest approach to the cervical line (") +
                        (landmarks.cervicalSource == CervicalLineSource::ScanBorder
                             ? "the scan's border)"
                             : "estimated at the cervical constriction)")};
    if (onRoot) {
        c.status = CheckStatus::Fail;
        c.note += "; the margin runs below it, on the root";
    }
    lines.push_back(c);
}

// Designed depth of the deepest layer in the cervical, middle and incisal thirds of the window
// (along the long axis over the margin's extent), away from the wall, against the material.
void depthLines(const ScorecardInputs& in, const Vec3& incisal, std::vector<ScorecardLine>& lines) {
    const PreparationLayer& layer = in.layers->back();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int v : in.tooth->marginLoop) {
        lo = std::min(lo, in.tooth->mesh.positions[v].dot(incisal));
        hi = std::max(hi, in.tooth->mesh.positions[v].dot(incisal));
    }
    double least[3] = {std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity()};
    for (size_t i = 0; i < layer.offsetVertices.size(); ++i) {
        if (layer.marginDistanceMm[i] <= kDepthStatisticsMarginMm) continue;
        const double u = (layer.mesh.positions[layer.offsetVertices[i]].dot(incisal) - lo) /
                         std::max(hi - lo, 1e-9);
        const int zone = std::clamp(static_cast<int>(std::floor(3.0 * u)), 0, 2);
        least[zone] = std::min(least[zone], layer.targetDepthMm[i]);
    }
    const char* names[3] = {"depth_cervical", "depth_middle", "depth_incisal"};
    for (int z = 0; z < 3; ++z) {
        ScorecardLine line{names[z],
                           CheckStatus::Pass,
                           least[z],
                           in.material.minThicknessMm,
                           "mm",
                           "least designed depth of the " +
                               std::string(z == 0   ? "cervical"
                                           : z == 1 ? "middle"
                                                    : "incisal") +
                               " third, against the " + in.material.name + " minimum thickness"};
        if (!std::isfinite(least[z])) {
            line.status = CheckStatus::Warning;
            line.value = 0.0;
            line.note = "no floor in this third of the window";
        } else if (least[z] < in.material.minThicknessMm - 1e-9) {
            line.status = CheckStatus::Fail;
        }
        lines.push_back(line);
    }
}

void undercutLine(const ScorecardInputs& in, std::vector<ScorecardLine>& lines) {
    const PreparationLayer& layer = in.layers->back();
    const UndercutMap map = undercutMap(layer.mesh, layer.regions, in.insertion);
    lines.push_back({"undercuts", map.undercutVertices == 0 ? CheckStatus::Pass : CheckStatus::Fail,
                     map.undercutMaxMm, 0.0, "mm",
                     "largest block-out along the insertion axis; " +
                         std::to_string(map.undercutVertices) + " vertices, " +
                         fixed(map.undercutAreaMm2) + " mm² undercut"});
}

void enamelLine(const ScorecardInputs& in, std::vector<ScorecardLine>& lines) {
    try {
        const Crown crown = findCrown(*in.scan);
        const EnamelReport r = enamelReserve(in.layers->back(), in.scan->closestPoints(), crown,
                                             in.enamel, in.enamelReserveMm);
        const CheckStatus status = r.exposedAreaMm2 > 0.0   ? CheckStatus::Fail
                                   : r.warningAreaMm2 > 0.0 ? CheckStatus::Warning
                                                            : CheckStatus::Pass;
        lines.push_back({"enamel", status, r.minRemainingMm, in.enamelReserveMm, "mm",
                         "least enamel left; dentin exposed over " + fixed(r.exposedAreaMm2) +
                             " mm², under the reserve over " + fixed(r.warningAreaMm2) + " mm²"});
    } catch (const InvalidInputError& e) {
        lines.push_back({"enamel", CheckStatus::Warning, 0.0, in.enamelReserveMm, "mm",
                         std::string("not assessed: ") + e.what()});
    }
}

void planLines(const ScorecardInputs& in, std::vector<ScorecardLine>& lines) {
    if (!in.plan) {
        lines.push_back({"plan", CheckStatus::Fail, 0.0, 0.0, "", "not planned: " + in.planError});
        return;
    }
    double gouge = 0.0, overcut = 0.0, fit = 0.0;
    int uncovered = 0;
    for (const LayerPath& layer : in.plan->layers) {
        gouge = std::max(gouge, layer.report.maxGougeMm);
        overcut = std::max(overcut, layer.report.maxOvercutMm);
        fit = std::max(fit, layer.report.maxFitErrorMm);
        uncovered += layer.report.uncoveredVertices;
    }
    const PlanOptions& o = in.planOptions;
    const double overcutLimit = o.bur.diameterMm / 3.0 + o.gougeToleranceMm;
    const auto within = [](double v, double limit) {
        return v <= limit ? CheckStatus::Pass : CheckStatus::Fail;
    };
    lines.push_back({"plan_gouge", within(gouge, o.gougeToleranceMm), gouge, o.gougeToleranceMm,
                     "mm", "deepest reach of the bur below the floor, every layer"});
    lines.push_back({"plan_overcut", within(overcut, overcutLimit), overcut, overcutLimit, "mm",
                     "reach of the bur past the margin wall, a third of its diameter allowed"});
    lines.push_back({"plan_fit", within(fit, o.maxFitErrorMm), fit, o.maxFitErrorMm, "mm",
                     "fitted axial surface against the scanned floor"});
    lines.push_back({"plan_coverage", uncovered == 0 ? CheckStatus::Pass : CheckStatus::Warning,
                     static_cast<double>(uncovered), 0.0, "vertices",
                     "floor vertices no pass reaches"});
}

}  // namespace

const char* checkStatusName(CheckStatus status) {
    switch (status) {
        case CheckStatus::Pass:
            return "pass";
        case CheckStatus::Warning:
            return "warning";
        case CheckStatus::Fail:
            return "fail";
    }
    return "?";
}

CheckStatus Scorecard::overall() const {
    CheckStatus worst = CheckStatus::Pass;
    for (const ScorecardLine& line : lines)
        worst = static_cast<int>(line.status) > static_cast<int>(worst) ? line.status : worst;
    return worst;
}

const std::vector<MaterialPreset>& materialPresets() {
    static const std::vector<MaterialPreset> presets{
        {"feldspathic", 0.3,
         "clinical convention for hand-layered or milled feldspathic porcelain veneers on enamel; "
         "check the ceramic's instructions for use"},
        {"lithium-disilicate", 0.5,
         "clinical convention for pressed or milled lithium disilicate veneers; check the "
         "ceramic's instructions for use"},
    };
    return presets;
}

const MaterialPreset& materialPreset(const std::string& name) {
    std::string names;
    for (const MaterialPreset& m : materialPresets()) {
        if (m.name == name) return m;
        names += (names.empty() ? "" : ", ") + m.name;
    }
    throw InvalidInputError("no material preset of that name; the presets are " + names);
}

Scorecard designScorecard(const ScorecardInputs& in) {
    if (!in.insertion.allFinite() || std::abs(in.insertion.norm() - 1.0) > 1e-6)
        throw InvalidInputError("scorecard: the insertion direction must be a unit vector");
    Scorecard card;
    card.lines.push_back(marginSmoothness(in.marginPoints, in.planOptions.bur.radius()));
    std::vector<Vec3> margin;
    for (int v : in.tooth->marginLoop) margin.push_back(in.tooth->mesh.positions[v]);
    landmarkLines(in, margin, card.lines);
    // The zones are the depth profile's (docs/method.md §16.1), along the designer's axis.
    depthLines(in, PreparationDesigner(*in.tooth).incisalAxis(), card.lines);
    undercutLine(in, card.lines);
    enamelLine(in, card.lines);
    planLines(in, card.lines);
    if (const auto& s = in.simulatedCut)
        card.lines.push_back({"simulated_cut", s->passed ? CheckStatus::Pass : CheckStatus::Fail,
                              s->valueMm, s->limitMm, "mm", s->note});
    return card;
}

}  // namespace vp
