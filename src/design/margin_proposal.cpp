#include "margin_proposal.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "margin_distance.h"
#include "mesh/errors.h"
#include "mesh/ray_cast.h"
#include "mesh/tooth_frame.h"
#include "tooth_surface.h"
#include "vertex_normals.h"

namespace vp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStepMm = 0.05;  // search step along the surface; bisection refines it
constexpr int kBisections = 30;
constexpr double kMinWindowMm = 2.0;  // smallest window height and width worth proposing
constexpr double kClickToleranceMm = 1.0;
// The labio-lingual axis is the smallest principal axis; when the two smaller variances are
// this close, the cross-section is too round for it to mean anything.
constexpr double kMinVarianceRatio = 1.05;
// Bulge difference (mm) below which the shape does not tell the convex labial face from the
// concave palatal one.
constexpr double kMinBulgeDifferenceMm = 0.1;

std::string mm(double value) {
    std::ostringstream out;
    out.precision(2);
    out << std::fixed << value << " mm";
    return out.str();
}

std::string point(const Vec3& p) {
    std::ostringstream out;
    out.precision(3);
    out << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return out.str();
}

// The crown frame: x across the tooth (proximal), y along the long axis (incisal), z out of the
// labial face; c the vertex centroid.
struct CrownFrame {
    Vec3 c, proximal, incisal, labial;
    Vec3 local(const Vec3& p) const {
        const Vec3 d = p - c;
        return {d.dot(proximal), d.dot(incisal), d.dot(labial)};
    }
};

// Points where the faces cross the plane {q : (q − c)·axis = level}: two per crossed face.
template <class Visit>
void planeSection(const TriangleMesh& mesh, const Vec3& c, const Vec3& axis, double level,
                  Visit visit) {
    for (int f = 0; f < mesh.faceCount(); ++f) {
        double s[3];
        for (int k = 0; k < 3; ++k) s[k] = (mesh.corner(f, k) - c).dot(axis) - level;
        for (int k = 0; k < 3; ++k) {
            const int j = (k + 1) % 3;
            if ((s[k] < 0.0) == (s[j] < 0.0)) continue;
            const double w = s[k] / (s[k] - s[j]);
            visit(mesh.corner(f, k) + w * (mesh.corner(f, j) - mesh.corner(f, k)));
        }
    }
}

double axisExtent(const TriangleMesh& mesh, const Vec3& c, const Vec3& axis, bool maximum) {
    double best = maximum ? -std::numeric_limits<double>::infinity()
                          : std::numeric_limits<double>::infinity();
    for (const Vec3& p : mesh.positions)
        best = maximum ? std::max(best, (p - c).dot(axis)) : std::min(best, (p - c).dot(axis));
    return best;
}

// Extent of the section at `level` along `across`, mm (0 when the plane misses the mesh).
double sectionWidth(const TriangleMesh& mesh, const Vec3& c, const Vec3& axis, double level,
                    const Vec3& across) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    planeSection(mesh, c, axis, level, [&](const Vec3& q) {
        lo = std::min(lo, (q - c).dot(across));
        hi = std::max(hi, (q - c).dot(across));
    });
    return hi > lo ? hi - lo : 0.0;
}

std::vector<Vec3> longestBorderLoop(const ToothSurface& surface) {
    std::vector<Vec3> best;
    for (const std::vector<int>& loop : surface.adjacency().boundaryLoops()) {
        if (loop.size() <= best.size()) continue;
        best.clear();
        for (int v : loop) best.push_back(surface.mesh().positions[v]);
    }
    if (!best.empty()) best.push_back(best.front());
    return best;
}

// +incisal along the long axis: away from the open border of a crown scan, else toward the
// end whose section 1.5 mm from the tip is wider (the incisal edge is a blade, the apex a point).
Vec3 incisalDirection(const TriangleMesh& mesh, const ToothFrame& frame,
                      const std::vector<Vec3>& border) {
    const Vec3 axis = frame.axes.col(0);
    if (!border.empty()) {
        Vec3 mean = Vec3::Zero();
        for (const Vec3& p : border) mean += p;
        mean /= static_cast<double>(border.size());
        return (mean - frame.centroid).dot(axis) > 0.0 ? Vec3(-axis) : axis;
    }
    constexpr double kFromTipMm = 1.5;
    const Vec3& c = frame.centroid;
    const double hi = axisExtent(mesh, c, axis, true), lo = axisExtent(mesh, c, axis, false);
    const double wideHi = sectionWidth(mesh, c, axis, hi - kFromTipMm, frame.axes.col(1));
    const double wideLo = sectionWidth(mesh, c, axis, lo + kFromTipMm, frame.axes.col(1));
    return wideHi >= wideLo ? axis : Vec3(-axis);
}

// The cervical level of a whole tooth (height along +incisal from the centroid): the steepest
// narrowing of the labio-lingual thickness cervical of its maximum, where the crown's cervical
// bulge turns into the neck (docs/method.md §26).
double cervicalConstrictionLevel(const TriangleMesh& mesh, const Vec3& c, const Vec3& incisal,
                                 const Vec3& labioLingual) {
    constexpr double kStep = 0.25;
    const double top = axisExtent(mesh, c, incisal, true);
    const double length = top - axisExtent(mesh, c, incisal, false);
    std::vector<double> thickness;
    for (double s = kStep; s < 0.8 * length; s += kStep)
        thickness.push_back(sectionWidth(mesh, c, incisal, top - s, labioLingual));
    // Five-sample moving average: the scan's facets ripple the raw widths.
    const int n = static_cast<int>(thickness.size());
    std::vector<double> smooth(n, 0.0);
    for (int i = 0; i < n; ++i) {
        int count = 0;
        for (int j = std::max(0, i - 2); j <= std::min(n - 1, i + 2); ++j, ++count)
            smooth[i] += thickness[j];
        smooth[i] /= count;
    }
    const int peak =
        static_cast<int>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
    int steepest = -1;
    double steepestDrop = 0.0;
    for (int i = peak; i + 1 < n; ++i) {
        const double drop = smooth[i] - smooth[i + 1];
        if (drop > steepestDrop) {
            steepestDrop = drop;
            steepest = i;
        }
    }
    if (steepest < 0)
        throw InvalidInputError(
            "the tooth does not narrow cervically of its widest labio-lingual section, so no "
            "cervical line can be estimated; draw the margin by hand");
    return top - kStep * (steepest + 1.5);
}

// The outer surface seen from in front of the labial face: a ray from in front of the tooth at
// (x, y) toward it.
class LabialSurface {
  public:
    LabialSurface(const TriangleMesh& mesh, const RayCaster& caster,
                  const std::vector<Vec3>& normals, const CrownFrame& frame)
        : mesh_(mesh),
          caster_(caster),
          normals_(normals),
          frame_(frame),
          front_(axisExtent(mesh, frame.c, frame.labial, true) + 2.0) {}

    struct Sample {
        Vec3 point;
        /// Turn of the interpolated vertex normal from labial toward a proximal side.
        double turnDeg;
    };
    // The first surface the ray meets, when it faces labially.
    std::optional<Sample> at(double x, double y) const {
        const Vec3 origin =
            frame_.c + x * frame_.proximal + y * frame_.incisal + front_ * frame_.labial;
        const auto hit = caster_.firstHit(origin, -frame_.labial);
        if (!hit) return std::nullopt;
        const Triangle& t = mesh_.triangles[hit->face];
        const Vec3 n = hit->barycentric[0] * normals_[t[0]] + hit->barycentric[1] * normals_[t[1]] +
                       hit->barycentric[2] * normals_[t[2]];
        // The turn toward a proximal side, in the transverse section: the labial face also
        // tilts along the long axis, which is no line angle.
        const double labial = n.dot(frame_.labial);
        if (!(labial > 0.0)) return std::nullopt;
        return Sample{hit->point,
                      std::atan2(std::abs(n.dot(frame_.proximal)), labial) * 180.0 / kPi};
    }

  private:
    const TriangleMesh& mesh_;
    const RayCaster& caster_;
    const std::vector<Vec3>& normals_;
    CrownFrame frame_;
    double front_;
};

// Walks from `start` by `step` until `crossed(value)` holds for the function `f` (unset where
// the surface is missing), then bisects; nullopt when the surface ends or `limit` steps pass.
std::optional<double> findCrossing(const std::function<std::optional<double>(double)>& f,
                                   double start, double step, int limit) {
    std::optional<double> previous = f(start);
    if (!previous || *previous >= 0.0) return std::nullopt;
    double a = start;
    for (int i = 1; i <= limit; ++i) {
        const double b = start + i * step;
        const std::optional<double> value = f(b);
        if (!value) return std::nullopt;
        if (*value >= 0.0) {
            double lo = a, hi = b;
            for (int k = 0; k < kBisections; ++k) {
                const double mid = 0.5 * (lo + hi);
                const std::optional<double> v = f(mid);
                if (v && *v < 0.0)
                    lo = mid;
                else
                    hi = mid;
            }
            return hi;
        }
        a = b;
    }
    return std::nullopt;
}

// Bulge of the outer surface seen from `side` over the middle of the crown: mean height of
// the inner 3 × 3 of a 7 × 7 grid minus the mean of its outer ring (convex: positive).
double bulge(const LabialSurface& outer, const CrownFrame& frame, double x0, double halfWidth,
             double yLo, double yHi) {
    double inner = 0.0, ring = 0.0;
    int innerCount = 0, ringCount = 0;
    for (int i = 0; i < 7; ++i) {
        for (int j = 0; j < 7; ++j) {
            const double x = x0 + halfWidth * (i - 3) / 3.0, y = yLo + (yHi - yLo) * j / 6.0;
            const auto s = outer.at(x, y);
            if (!s) continue;
            const double h = frame.local(s->point).z();
            if (i >= 2 && i <= 4 && j >= 2 && j <= 4) {
                inner += h;
                ++innerCount;
            } else if (i == 0 || i == 6 || j == 0 || j == 6) {
                ring += h;
                ++ringCount;
            }
        }
    }
    if (innerCount == 0 || ringCount == 0) return -std::numeric_limits<double>::infinity();
    return inner / innerCount - ring / ringCount;
}

void checkOptions(const MarginProposalOptions& o) {
    if (!(o.cervicalOffsetMm >= 0.1 && o.cervicalOffsetMm <= 5.0))
        throw InvalidInputError("propose margin: the cervical offset must be 0.1–5 mm, not " +
                                mm(o.cervicalOffsetMm));
    if (!(o.incisalOffsetMm > 0.0 && o.incisalOffsetMm <= 5.0))
        throw InvalidInputError(
            "propose margin: the incisal offset must be above 0 and at most "
            "5 mm, not " +
            mm(o.incisalOffsetMm));
    if (!(o.proximalTurnDeg >= 10.0 && o.proximalTurnDeg <= 80.0))
        throw InvalidInputError("propose margin: the proximal turn must be 10°–80°, not " +
                                std::to_string(o.proximalTurnDeg) + "°");
    if (o.click && !o.click->allFinite())
        throw InvalidInputError("propose margin: the click point is not a finite point");
}

// Height (q·incisal) of the incisal edge at the mesio-distal position x (q·proximal), linear
// between its columns; nullopt beyond its ends.
std::optional<double> edgeHeightAt(const ProposedMargin& m, double x) {
    const std::vector<Vec3>& e = m.incisalEdge;
    for (size_t i = 1; i < e.size(); ++i) {
        const double x0 = e[i - 1].dot(m.proximal), x1 = e[i].dot(m.proximal);
        if ((x - x0) * (x - x1) > 0.0) continue;
        const double w = x1 == x0 ? 0.0 : (x - x0) / (x1 - x0);
        return (1.0 - w) * e[i - 1].dot(m.incisal) + w * e[i].dot(m.incisal);
    }
    return std::nullopt;
}

}  // namespace

std::optional<double> distanceBelowIncisalEdge(const ProposedMargin& margin, const Vec3& p) {
    const auto edge = edgeHeightAt(margin, p.dot(margin.proximal));
    if (!edge) return std::nullopt;
    return *edge - p.dot(margin.incisal);
}

const char* marginPartName(MarginPart part) {
    switch (part) {
        case MarginPart::Incisal:
            return "incisal";
        case MarginPart::Proximal:
            return "proximal";
        case MarginPart::Cervical:
            return "cervical";
    }
    return "?";
}

Crown findCrown(const ToothSurface& surface) {
    const TriangleMesh& mesh = surface.mesh();
    const ToothFrame tf = computeToothFrame(mesh);
    if (tf.eigenvalues[1] < kMinVarianceRatio * tf.eigenvalues[2])
        throw InvalidInputError(
            "the tooth's cross-section is too round to tell its labio-lingual axis; draw the "
            "margin by hand");
    const std::vector<Vec3> border = longestBorderLoop(surface);
    Crown crown;
    crown.incisal = incisalDirection(mesh, tf, border);
    const Vec3& c = tf.centroid;
    crown.incisalHeightMm = axisExtent(mesh, c, crown.incisal, true) + c.dot(crown.incisal);
    if (!border.empty()) {
        crown.source = CervicalLineSource::ScanBorder;
        double sum = 0.0;
        for (const Vec3& p : border) sum += p.dot(crown.incisal);
        crown.cervicalHeightMm = sum / static_cast<double>(border.size());
    } else {
        crown.source = CervicalLineSource::CervicalConstriction;
        crown.cervicalHeightMm = cervicalConstrictionLevel(mesh, c, crown.incisal, tf.axes.col(2)) +
                                 c.dot(crown.incisal);
    }
    return crown;
}

namespace {

// The crown as the proposal searches it: its frame with the labial side decided, heights along
// +incisal from the centroid, and the mesio-distal middle and half-width of the crown.
struct ProposalFrame {
    CrownFrame frame;
    double cervicalLevel = 0.0;
    double xMid = 0.0;
    double halfWidth = 0.0;
};

InvalidInputError tooShort(double crownLengthMm, const MarginProposalOptions& o, double windowMm) {
    return InvalidInputError(
        "propose margin: the crown is too short for the distances: " + mm(crownLengthMm) +
        " from the cervical line to the incisal edge leaves " + mm(std::max(0.0, windowMm)) +
        " between a cervical part " + mm(o.cervicalOffsetMm) +
        " above the cervical line and an incisal part " + mm(o.incisalOffsetMm) +
        " below the incisal edge, less than " + mm(kMinWindowMm));
}

// Extent of the crown (cervical of nothing below the cervical level) along `across`.
std::pair<double, double> crownExtent(const TriangleMesh& mesh, const CrownFrame& frame,
                                      double cervicalLevel, const Vec3& across) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& p : mesh.positions) {
        if ((p - frame.c).dot(frame.incisal) < cervicalLevel) continue;
        lo = std::min(lo, (p - frame.c).dot(across));
        hi = std::max(hi, (p - frame.c).dot(across));
    }
    return {lo, hi};
}

// Labial side: the side whose surface bulges (the labial face is convex, the palatal one holds
// the concave fossa); the click decides when the shape does not. Turns `pf` to face labially;
// true when the click decided.
bool faceLabially(const ToothSurface& surface, const RayCaster& caster,
                  const std::vector<Vec3>& normals, double crownLengthMm,
                  const MarginProposalOptions& options, ProposalFrame& pf) {
    const TriangleMesh& mesh = surface.mesh();
    const CrownFrame& frame = pf.frame;
    const double yLo = pf.cervicalLevel + 0.3 * crownLengthMm;
    const double yHi = pf.cervicalLevel + 0.85 * crownLengthMm;
    const CrownFrame other{frame.c, -frame.proximal, frame.incisal, -frame.labial};
    const double w = 0.6 * pf.halfWidth;
    const double plus =
        bulge(LabialSurface(mesh, caster, normals, frame), frame, pf.xMid, w, yLo, yHi);
    const double minus =
        bulge(LabialSurface(mesh, caster, normals, other), other, -pf.xMid, w, yLo, yHi);
    const bool shapeTells = std::abs(plus - minus) >= kMinBulgeDifferenceMm;
    bool flip = minus > plus;
    bool fromClick = false;
    if (options.click) {
        const double off = surface.closestPoints().closest(*options.click).distance;
        if (off > kClickToleranceMm)
            throw InvalidInputError("propose margin: the click " + point(*options.click) + " is " +
                                    mm(off) + " from the scan, more than " + mm(kClickToleranceMm));
        const bool clickFlip = (*options.click - frame.c).dot(frame.labial) < 0.0;
        if (shapeTells && clickFlip != flip)
            throw InvalidInputError("propose margin: the click " + point(*options.click) +
                                    " lies on the palatal side (the concave one); click on the "
                                    "labial face");
        flip = clickFlip;
        fromClick = !shapeTells;
    } else if (!shapeTells) {
        throw InvalidInputError(
            "propose margin: the shape does not tell the labial face from the palatal one; "
            "click on the labial face");
    }
    if (flip) {
        pf.frame = other;
        pf.xMid = -pf.xMid;
    }
    return fromClick;
}

// The incisal edge (the tip of the section at each column across the crown) and the cervical
// line (the scan's border, or the labial surface at the constriction level).
void traceLandmarks(const TriangleMesh& mesh, const LabialSurface& labial, const ProposalFrame& pf,
                    const std::vector<Vec3>& border, ProposedMargin& out) {
    const CrownFrame& frame = pf.frame;
    const double from = std::ceil((pf.xMid - pf.halfWidth) / 0.1) * 0.1;
    for (double x = from; x <= pf.xMid + pf.halfWidth; x += 0.1) {
        std::optional<Vec3> top;
        planeSection(mesh, frame.c, frame.proximal, x, [&](const Vec3& q) {
            if (!top || (q - frame.c).dot(frame.incisal) > (*top - frame.c).dot(frame.incisal))
                top = q;
        });
        if (top) out.incisalEdge.push_back(*top);
    }
    if (!border.empty()) {
        out.cervicalLine = border;
    } else {
        for (double x = pf.xMid - pf.halfWidth; x <= pf.xMid + pf.halfWidth; x += 0.1)
            if (const auto s = labial.at(x, pf.cervicalLevel)) out.cervicalLine.push_back(s->point);
    }
    if (out.incisalEdge.size() < 2 || out.cervicalLine.size() < 2)
        throw InvalidInputError("propose margin: no labial face found across the crown");
}

// Where each part of the margin lies on the labial surface, column by column (x across the
// crown) or height by height (y along the long axis), in the crown frame.
class WindowSearch {
  public:
    WindowSearch(const LabialSurface& labial, const ProposalFrame& pf, const ProposedMargin& out,
                 const MarginProposalOptions& options)
        : labial_(labial),
          pf_(pf),
          out_(out),
          options_(options),
          limit_(static_cast<int>(out.crownLengthMm / kStepMm) + 1) {}

    // Incisal part at column x: the offset below the edge along the long axis. The edge is a
    // rounded ridge whose highest point wanders across its thickness, so the height is what is
    // measured, not the distance to that point (docs/method.md §26).
    std::optional<Vec3> incisalAt(double x) const {
        const CrownFrame& f = pf_.frame;
        const auto edge = edgeHeightAt(out_, x + f.c.dot(f.proximal));
        if (!edge) return std::nullopt;
        const auto s = labial_.at(x, *edge - f.c.dot(f.incisal) - options_.incisalOffsetMm);
        if (!s) return std::nullopt;
        return s->point;
    }

    // Cervical part at column x: down from the middle of the crown until the distance to the
    // cervical line falls to the offset.
    std::optional<Vec3> cervicalAt(double x) const {
        const auto f = [&](double y) -> std::optional<double> {
            const auto s = labial_.at(x, y);
            if (!s) return std::nullopt;
            return options_.cervicalOffsetMm - distanceToPolyline(s->point, out_.cervicalLine);
        };
        const double start = pf_.cervicalLevel + 0.5 * out_.crownLengthMm;
        const auto yHit = findCrossing(f, start, -kStepMm, limit_);
        if (!yHit) return std::nullopt;
        return labial_.at(x, *yHit)->point;
    }

    // The proximal limits at height y: where the turn of the normal from labial reaches the set
    // angle on either side (along −, + frame.proximal).
    std::pair<double, double> limits(double y, const char* where) const {
        const auto left = proximalAt(y, -1.0), right = proximalAt(y, 1.0);
        if (!left || !right || *right - *left < kMinWindowMm)
            throw InvalidInputError(std::string("propose margin: no labial face found at the ") +
                                    where + ": the surface does not turn " +
                                    std::to_string(static_cast<int>(options_.proximalTurnDeg)) +
                                    "° from labial on both sides at least " + mm(kMinWindowMm) +
                                    " apart");
        return {*left, *right};
    }

    const LabialSurface& labial() const { return labial_; }

  private:
    std::optional<double> proximalAt(double y, double side) const {
        const auto f = [&](double x) -> std::optional<double> {
            const auto s = labial_.at(x, y);
            if (!s) return std::nullopt;
            return s->turnDeg - options_.proximalTurnDeg;
        };
        return findCrossing(f, pf_.xMid, side * kStepMm,
                            static_cast<int>(pf_.halfWidth / kStepMm) + 1);
    }

    const LabialSurface& labial_;
    const ProposalFrame& pf_;
    const ProposedMargin& out_;
    const MarginProposalOptions& options_;
    int limit_;
};

// The 14 control points round the window between the heights yCer and yInc of its cervical and
// incisal parts: 6 incisal from corner to corner, 2 proximal, 4 cervical, 2 proximal.
void placePoints(const WindowSearch& search, double yInc, double yCer, ProposedMargin& out) {
    const auto [incL, incR] = search.limits(yInc, "incisal part");
    const auto [cerL, cerR] = search.limits(yCer, "cervical part");
    const double fractions[4] = {0.2, 0.4, 0.6, 0.8};
    // The incisal part runs from corner to corner: the incisal angles are rounded, and a curve
    // through inner points only would bulge toward the edge there.
    const double incisalFractions[6] = {0.04, 0.22, 0.41, 0.59, 0.78, 0.96};
    const auto add = [&](const Vec3& p, MarginPart part, double value) {
        out.points.push_back(p);
        out.parts.push_back(part);
        out.measured.push_back(value);
    };
    for (double f : incisalFractions) {
        const auto p = search.incisalAt(incL + f * (incR - incL));
        if (!p)
            throw InvalidInputError("propose margin: no labial face found along the incisal part");
        add(*p, MarginPart::Incisal, distanceBelowIncisalEdge(out, *p).value_or(0.0));
    }
    const double heights[2] = {yCer + 2.0 * (yInc - yCer) / 3.0, yCer + (yInc - yCer) / 3.0};
    std::pair<double, double> proximalLimits[2];
    for (int k = 0; k < 2; ++k) {
        proximalLimits[k] = search.limits(heights[k], "proximal parts");
        const auto s = search.labial().at(proximalLimits[k].second, heights[k]);
        add(s->point, MarginPart::Proximal, s->turnDeg);
    }
    for (int k = 3; k >= 0; --k) {
        const auto p = search.cervicalAt(cerL + fractions[k] * (cerR - cerL));
        if (!p)
            throw InvalidInputError("propose margin: no labial face found along the cervical part");
        add(*p, MarginPart::Cervical, distanceToPolyline(*p, out.cervicalLine));
    }
    for (int k = 1; k >= 0; --k) {
        const auto s = search.labial().at(proximalLimits[k].first, heights[k]);
        add(s->point, MarginPart::Proximal, s->turnDeg);
    }
}

// The click must lie inside the proposed window; the message says by how much it does not.
void checkClickInside(const WindowSearch& search, const CrownFrame& frame, const Vec3& click,
                      double yInc, double yCer) {
    const Vec3 q = frame.local(click);
    const auto [left, right] = search.limits(std::clamp(q.y(), yCer, yInc), "click's height");
    std::string where;
    if (q.y() > yInc)
        where = mm(q.y() - yInc) + " incisal of its incisal part";
    else if (q.y() < yCer)
        where = mm(yCer - q.y()) + " cervical of its cervical part";
    else if (q.x() < left)
        where = mm(left - q.x()) + " beyond one proximal part";
    else if (q.x() > right)
        where = mm(q.x() - right) + " beyond the other proximal part";
    if (!where.empty())
        throw InvalidInputError("propose margin: the click " + point(click) +
                                " lies outside the proposed window, " + where +
                                "; click inside the labial face or change the distances");
}

}  // namespace

ProposedMargin proposeMargin(const ToothSurface& surface, const MarginProposalOptions& options) {
    checkOptions(options);
    const TriangleMesh& mesh = surface.mesh();
    Crown crown;
    try {
        crown = findCrown(surface);
    } catch (const InvalidInputError& e) {
        throw InvalidInputError(std::string("propose margin: ") + e.what());
    }
    const ToothFrame tf = computeToothFrame(mesh);
    ProposedMargin out;
    out.cervicalSource = crown.source;
    ProposalFrame pf;
    pf.frame = CrownFrame{tf.centroid, Vec3::Zero(), crown.incisal, tf.axes.col(2)};
    pf.frame.proximal = pf.frame.labial.cross(pf.frame.incisal);
    pf.cervicalLevel = crown.cervicalHeightMm - tf.centroid.dot(crown.incisal);
    // As heights from the centroid, the search's own (the same figure up to rounding).
    out.crownLengthMm = crown.incisalHeightMm - tf.centroid.dot(crown.incisal) - pf.cervicalLevel;
    const double window = out.crownLengthMm - options.cervicalOffsetMm - options.incisalOffsetMm;
    if (window < kMinWindowMm) throw tooShort(out.crownLengthMm, options, window);
    const Vec3 across = tf.axes.col(1);
    const auto [lo, hi] = crownExtent(mesh, pf.frame, pf.cervicalLevel, across);
    pf.halfWidth = 0.5 * (hi - lo);
    pf.xMid = (pf.frame.proximal.dot(across) > 0.0 ? 1.0 : -1.0) * 0.5 * (lo + hi);

    const RayCaster caster(mesh);
    const std::vector<Vec3> normals = angleAreaWeightedNormals(mesh);
    out.labialFromClick = faceLabially(surface, caster, normals, out.crownLengthMm, options, pf);
    out.labial = pf.frame.labial;
    out.incisal = pf.frame.incisal;
    out.proximal = pf.frame.proximal;
    const LabialSurface labial(mesh, caster, normals, pf.frame);
    if (!labial.at(pf.xMid, pf.cervicalLevel + 0.5 * out.crownLengthMm))
        throw InvalidInputError(
            "propose margin: no labial face found in front of the crown's "
            "middle");
    traceLandmarks(mesh, labial, pf, longestBorderLoop(surface), out);

    const WindowSearch search(labial, pf, out, options);
    const auto incisalMid = search.incisalAt(pf.xMid);
    const auto cervicalMid = search.cervicalAt(pf.xMid);
    if (!incisalMid || !cervicalMid)
        throw InvalidInputError(
            "propose margin: no labial face found between the cervical line "
            "and the incisal edge");
    const double yInc = pf.frame.local(*incisalMid).y(), yCer = pf.frame.local(*cervicalMid).y();
    if (yInc - yCer < kMinWindowMm) throw tooShort(out.crownLengthMm, options, yInc - yCer);
    placePoints(search, yInc, yCer, out);
    if (options.click) checkClickInside(search, pf.frame, *options.click, yInc, yCer);
    return out;
}

}  // namespace vp
