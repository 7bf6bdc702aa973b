#include "margin_line.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "closed_bspline.h"
#include "mesh/errors.h"
#include "number_text.h"
#include "tooth_surface.h"

namespace vp {

namespace {

constexpr double kMaxPointDistanceMm = 1.0;
constexpr double kMinPointSpacingMm = 0.05;
// A failed plane walk is retried on the two halves of its stretch of curve, this deep at most.
constexpr int kMaxSubdivisions = 12;

std::string at(const Vec3& p) {
    return "(" + fixedText(p.x(), 3) + ", " + fixedText(p.y(), 3) + ", " + fixedText(p.z(), 3) +
           ")";
}

void validateMarginPoints(const ToothSurface& surface, const std::vector<Vec3>& points) {
    const int n = static_cast<int>(points.size());
    if (n < 3)
        throw InvalidInputError("the margin needs at least 3 points, got " + std::to_string(n));
    for (int i = 0; i < n; ++i) {
        if (!points[i].allFinite())
            throw InvalidInputError("margin point " + std::to_string(i + 1) + " is not finite");
        const double d = surface.closestPoints().closest(points[i]).distance;
        if (d > kMaxPointDistanceMm)
            throw InvalidInputError("margin point " + std::to_string(i + 1) + " " + at(points[i]) +
                                    " is " + fixedText(d, 3) + " mm from the surface (at most " +
                                    fixedText(kMaxPointDistanceMm, 3) + " mm)");
    }
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            const double d = (points[i] - points[j]).norm();
            if (d < kMinPointSpacingMm)
                throw InvalidInputError("margin points " + std::to_string(i + 1) + " and " +
                                        std::to_string(j + 1) + " are " + fixedText(d, 3) +
                                        " mm apart (at least " + fixedText(kMinPointSpacingMm, 3) +
                                        " mm)");
        }
}

// A sample's projection: where it lies, the face its closest point was found on (whose normal
// spans the construction plane) and its curve parameter.
struct Projection {
    SurfacePoint point;
    int face = -1;
    double parameter = 0.0;
};

class Tracer {
  public:
    Tracer(const ToothSurface& surface, const ClosedCubicBSpline& curve, int pointCount,
           double snap)
        : s_(surface),
          mesh_(surface.mesh()),
          adj_(surface.adjacency()),
          curve_(curve),
          pointCount_(pointCount),
          snap_(snap) {}

    Projection project(double parameter) const {
        const ClosestPoint cp = s_.closestPoints().closest(curve_.position(parameter));
        Projection p;
        p.face = cp.face;
        p.parameter = parameter;
        p.point = classify(cp, curve_.spanOf(parameter));
        return p;
    }

    // Appends the crossing points from p to q (both excluded); splits the stretch of curve
    // when the construction plane does not lead from one to the other.
    void join(const Projection& p, const Projection& q, int depth,
              std::vector<SurfacePoint>& out) const {
        bool hitBorder = false;
        if (walk(p, q, out, hitBorder)) return;
        if (depth >= kMaxSubdivisions) {
            const int i = p.point.span, j = (i + 1) % pointCount_;
            const std::string where = "between margin points " + std::to_string(i + 1) + " and " +
                                      std::to_string(j + 1) + " (near " + at(p.point.position) +
                                      ")";
            if (hitBorder)
                throw InvalidInputError("the margin crosses the open border of the scan " + where);
            throw InvalidInputError("the margin cannot be followed on the surface " + where);
        }
        double tq = q.parameter;
        if (tq <= p.parameter) tq += curve_.period();
        const Projection mid = project(0.5 * (p.parameter + tq));
        join(p, mid, depth + 1, out);
        out.push_back(mid.point);
        join(mid, q, depth + 1, out);
    }

  private:
    // Snap distance for an edge of this length: the user's tolerance, at most a tenth of the
    // edge, and at least a rounding-sized 1e-8 of it so that no point is left a hair off an
    // edge, where the cut could not tell which side of it the point is on.
    double tolerance(double length) const {
        return std::max(std::min(snap_, 0.1 * length), 1e-8 * length);
    }

    // The point at fraction w from vertex a along edge `edge`, moved onto an end vertex when
    // within the snap tolerance.
    SurfacePoint onEdge(int edge, int a, double w, int span) const {
        const MeshEdge& e = adj_.edges()[edge];
        const double t = e.v0 == a ? w : 1.0 - w;
        const Vec3 &p0 = mesh_.positions[e.v0], &p1 = mesh_.positions[e.v1];
        const double len = (p1 - p0).norm(), tol = tolerance(len);
        SurfacePoint sp;
        sp.span = span;
        if (t * len <= tol || (1.0 - t) * len <= tol) {
            sp.kind = SurfacePoint::Kind::Vertex;
            sp.index = t * len <= tol ? e.v0 : e.v1;
            sp.position = mesh_.positions[sp.index];
            return sp;
        }
        sp.kind = SurfacePoint::Kind::Edge;
        sp.index = edge;
        sp.t = t;
        sp.position = (1.0 - t) * p0 + t * p1;
        return sp;
    }

    // Reads the feature off the exact barycentric weights (Ericson's regions give exact zeros)
    // and snaps to an edge or corner within the tolerance.
    SurfacePoint classify(const ClosestPoint& cp, int span) const {
        const Triangle& tri = mesh_.triangles[cp.face];
        const double twiceArea = s_.faceNormal(cp.face).dot(faceNormalScaled(mesh_, cp.face));
        bool near[3];
        int nearCount = 0;
        for (int i = 0; i < 3; ++i) {
            const double len =
                (mesh_.positions[tri[(i + 2) % 3]] - mesh_.positions[tri[(i + 1) % 3]]).norm();
            const double height = len > 0.0 ? twiceArea / len : 0.0;
            near[i] = cp.barycentric[i] * height <= tolerance(len);
            nearCount += near[i];
        }
        SurfacePoint sp;
        sp.span = span;
        if (nearCount >= 2) {
            int corner = 0;
            cp.barycentric.maxCoeff(&corner);
            sp.kind = SurfacePoint::Kind::Vertex;
            sp.index = tri[corner];
            sp.position = mesh_.positions[sp.index];
            return sp;
        }
        if (nearCount == 1) {
            const int i = near[0] ? 0 : near[1] ? 1 : 2;
            const int a = tri[(i + 1) % 3], b = tri[(i + 2) % 3];
            const double wa = cp.barycentric[(i + 1) % 3], wb = cp.barycentric[(i + 2) % 3];
            return onEdge(adj_.findEdge(a, b), a, wb / (wa + wb), span);
        }
        sp.kind = SurfacePoint::Kind::Face;
        sp.index = cp.face;
        sp.position = cp.point;
        return sp;
    }

    // Whether face f holds point p (on its closure).
    bool holds(int f, const SurfacePoint& p) const {
        switch (p.kind) {
            case SurfacePoint::Kind::Face:
                return f == p.index;
            case SurfacePoint::Kind::Edge: {
                const MeshEdge& e = adj_.edges()[p.index];
                return f == e.face0 || f == e.face1;
            }
            case SurfacePoint::Kind::Vertex: {
                const Triangle& t = mesh_.triangles[f];
                return t[0] == p.index || t[1] == p.index || t[2] == p.index;
            }
        }
        return false;
    }

    template <class Visit>
    void forEachFaceHolding(const SurfacePoint& p, Visit visit) const {
        if (p.kind == SurfacePoint::Kind::Face) {
            visit(p.index);
        } else if (p.kind == SurfacePoint::Kind::Edge) {
            const MeshEdge& e = adj_.edges()[p.index];
            visit(e.face0);
            if (e.face1 >= 0) visit(e.face1);
        } else {
            for (int f : adj_.vertexFaces(p.index)) visit(f);
        }
    }

    bool shareFace(const SurfacePoint& p, const SurfacePoint& q) const {
        bool shared = false;
        forEachFaceHolding(p, [&](int f) { shared = shared || holds(f, q); });
        return shared;
    }

    // docs/method.md §6: follow the plane through p and q that contains the normal of p's face,
    // face by face through the edges it crosses, until a face holding q is reached. A vertex on the
    // plane counts as lying on its positive side, so every crossed face has exactly two
    // crossed edges and the walk is well defined even through vertices.
    bool walk(const Projection& p, const Projection& q, std::vector<SurfacePoint>& out,
              bool& hitBorder) const {
        if (shareFace(p.point, q.point)) return true;
        const Vec3 origin = p.point.position, d = q.point.position - origin;
        Vec3 m = d.cross(s_.faceNormal(p.face));
        const double mLength = m.norm();
        if (!(mLength > 1e-9 * d.norm())) return false;
        m /= mLength;
        auto height = [&](int v) { return m.dot(mesh_.positions[v] - origin); };
        // Crossing of slot k (edge from corner k to k + 1) of face f, if the plane cuts it.
        auto crossing = [&](int f, int k, double& w, Vec3& x) {
            const int a = mesh_.triangles[f][k], b = mesh_.triangles[f][(k + 1) % 3];
            const double ha = height(a), hb = height(b);
            if ((ha >= 0.0) == (hb >= 0.0)) return false;
            w = ha / (ha - hb);
            x = mesh_.positions[a] + w * (mesh_.positions[b] - mesh_.positions[a]);
            return true;
        };
        // Leave p through the crossed edge of a face holding p that goes farthest towards q.
        int face = -1, slot = -1;
        double w = 0.0, bestProgress = 0.0;
        Vec3 x = origin;
        forEachFaceHolding(p.point, [&](int f) {
            for (int k = 0; k < 3; ++k) {
                double wk;
                Vec3 xk;
                if (!crossing(f, k, wk, xk)) continue;
                const double progress = (xk - origin).dot(d);
                if (progress > bestProgress)
                    bestProgress = progress, face = f, slot = k, w = wk, x = xk;
            }
        });
        if (face < 0) return false;
        const size_t mark = out.size();
        const double limit = 2.0 * d.norm() + 4.0 * s_.meanEdgeLength();
        double walked = (x - origin).norm();
        for (;;) {
            const int edge = adj_.faceEdge(face, slot);
            out.push_back(onEdge(edge, mesh_.triangles[face][slot], w, p.point.span));
            const int next = s_.faceNeighbour(face, slot);
            if (next < 0) {
                hitBorder = true;
                out.resize(mark);
                return false;
            }
            if (holds(next, q.point)) return true;
            int entry = 0;
            while (adj_.faceEdge(next, entry) != edge) ++entry;
            int exit = -1;
            double wn = 0.0;
            Vec3 xn = x;
            for (int k = 0; k < 3 && exit < 0; ++k)
                if (k != entry && crossing(next, k, wn, xn)) exit = k;
            if (exit >= 0) walked += (xn - x).norm();
            if (exit < 0 || walked > limit) {
                out.resize(mark);
                return false;
            }
            face = next, slot = exit, w = wn, x = xn;
        }
    }

    const ToothSurface& s_;
    const TriangleMesh& mesh_;
    const MeshAdjacency& adj_;
    const ClosedCubicBSpline& curve_;
    int pointCount_;
    double snap_;
};

// Drops repeated consecutive locations and there-and-back spikes (a, b, a → a) that snapping
// can leave; both keep every two consecutive points on a common face.
void removeRepeats(std::vector<SurfacePoint>& points) {
    for (bool changed = true; changed && points.size() >= 3;) {
        changed = false;
        std::vector<SurfacePoint> kept;
        kept.reserve(points.size());
        for (const SurfacePoint& p : points) {
            if (!kept.empty() && sameLocation(kept.back(), p)) {
                changed = true;
            } else if (kept.size() >= 2 && sameLocation(kept[kept.size() - 2], p)) {
                kept.pop_back();
                changed = true;
            } else {
                kept.push_back(p);
            }
        }
        while (kept.size() > 1 && sameLocation(kept.back(), kept.front())) {
            kept.pop_back();
            changed = true;
        }
        const size_t n = kept.size();
        if (n >= 3 && sameLocation(kept[n - 1], kept[1])) {
            kept.erase(kept.begin(), kept.begin() + 2);
            changed = true;
        } else if (n >= 3 && sameLocation(kept[n - 2], kept[0])) {
            kept.resize(n - 2);
            changed = true;
        }
        points.swap(kept);
    }
}

}  // namespace

bool sameLocation(const SurfacePoint& a, const SurfacePoint& b) {
    if (a.kind != b.kind || a.index != b.index) return false;
    switch (a.kind) {
        case SurfacePoint::Kind::Vertex:
            return true;
        case SurfacePoint::Kind::Edge:
            return a.t == b.t;
        case SurfacePoint::Kind::Face:
            return a.position == b.position;
    }
    return false;
}

MarginLine traceMarginLine(const ToothSurface& surface, const std::vector<Vec3>& marginPoints,
                           int samples, double snapToleranceMm) {
    validateMarginPoints(surface, marginPoints);
    const ClosedCubicBSpline curve(marginPoints);
    const int n = static_cast<int>(marginPoints.size());
    const Tracer tracer(surface, curve, n, snapToleranceMm);

    auto checkBorder = [&](const SurfacePoint& p) {
        const bool border =
            (p.kind == SurfacePoint::Kind::Vertex && surface.isBorderVertex(p.index)) ||
            (p.kind == SurfacePoint::Kind::Edge && surface.isBorderEdge(p.index));
        if (border)
            throw InvalidInputError(
                "the margin crosses the open border of the scan between margin points " +
                std::to_string(p.span + 1) + " and " + std::to_string((p.span + 1) % n + 1) +
                " (at " + at(p.position) + ")");
    };

    // Project the samples; of consecutive projections on one face keep the first (docs/method.md
    // §6).
    std::vector<Projection> projections;
    projections.reserve(samples);
    for (const double t : curve.arcLengthParameters(samples)) {
        const Projection p = tracer.project(t);
        checkBorder(p.point);
        if (!projections.empty() &&
            (projections.back().face == p.face || sameLocation(projections.back().point, p.point)))
            continue;
        projections.push_back(p);
    }
    while (projections.size() > 1 &&
           (projections.back().face == projections.front().face ||
            sameLocation(projections.back().point, projections.front().point)))
        projections.pop_back();
    if (projections.size() < 3)
        throw InvalidInputError("the margin is too small to split the mesh: its " +
                                std::to_string(samples) + " samples fall on only " +
                                std::to_string(projections.size()) + " face(s)");

    MarginLine line;
    line.marginPointCount = n;
    for (size_t i = 0; i < projections.size(); ++i) {
        line.points.push_back(projections[i].point);
        tracer.join(projections[i], projections[(i + 1) % projections.size()], 0, line.points);
    }
    removeRepeats(line.points);
    for (const SurfacePoint& p : line.points) checkBorder(p);
    if (line.points.size() < 3)
        throw InvalidInputError("the margin is too small to split the mesh: it runs through only " +
                                std::to_string(line.points.size()) + " point(s) of the surface");
    return line;
}

}  // namespace vp
