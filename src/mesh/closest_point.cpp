#include "closest_point.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "segment_distance.h"

namespace vp {

namespace {

constexpr int kLeafSize = 4;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Ericson §5.1.5: classify q against the Voronoi regions of the corners, then of the edges,
// else it projects inside. Every branch sets the barycentric weights exactly (0 and 1 where a
// region says so), which the margin walk relies on to tell edges and corners from faces.
Vec3 closestOnTriangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& bary) {
    const Vec3 ab = b - a, ac = c - a, ap = q - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) {
        bary = {1.0, 0.0, 0.0};
        return a;
    }
    const Vec3 bp = q - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) {
        bary = {0.0, 1.0, 0.0};
        return b;
    }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        const double v = d1 / (d1 - d3);
        bary = {1.0 - v, v, 0.0};
        return a + v * ab;
    }
    const Vec3 cp = q - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) {
        bary = {0.0, 0.0, 1.0};
        return c;
    }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        const double w = d2 / (d2 - d6);
        bary = {1.0 - w, 0.0, w};
        return a + w * ac;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        bary = {0.0, 1.0 - w, w};
        return b + w * (c - b);
    }
    const double sum = va + vb + vc;
    if (!(sum > 0.0)) {
        // Collinear corners: no interior, so the answer is on the longest of the three edges.
        const Vec3* corner[3] = {&a, &b, &c};
        int i = 0;
        double longest = -1.0;
        for (int k = 0; k < 3; ++k) {
            const double len2 = (*corner[(k + 1) % 3] - *corner[k]).squaredNorm();
            if (len2 > longest) longest = len2, i = k;
        }
        const int j = (i + 1) % 3;
        const double t = closestSegmentParameter(q, *corner[i], *corner[j]);
        bary.setZero();
        bary[i] = 1.0 - t;
        bary[j] = t;
        return *corner[i] + t * (*corner[j] - *corner[i]);
    }
    const double v = vb / sum, w = vc / sum;
    bary = {1.0 - v - w, v, w};
    return a + v * ab + w * ac;
}

double boxDistance2(const double* lo, const double* hi, const Vec3& q) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double d = std::max({lo[k] - q[k], 0.0, q[k] - hi[k]});
        d2 += d * d;
    }
    return d2;
}

}  // namespace

ClosestPoint closestPointOnTriangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
    ClosestPoint r;
    r.point = closestOnTriangle(q, a, b, c, r.barycentric);
    r.distance = (r.point - q).norm();
    return r;
}

ClosestPoint closestPointBruteForce(const TriangleMesh& mesh, const Vec3& q) {
    ClosestPoint best;
    double best2 = kInf;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
        // Every face is examined; one whose bounding box is already no nearer than the best
        // cannot be strictly nearer, so the exact test is skipped for it.
        const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
        if (boxDistance2(lo.data(), hi.data(), q) >= best2) continue;
        Vec3 bary;
        const Vec3 p = closestOnTriangle(q, a, b, c, bary);
        const double d2 = (p - q).squaredNorm();
        if (d2 < best2) {
            best2 = d2;
            best.face = f;
            best.point = p;
            best.barycentric = bary;
        }
    }
    best.distance = std::sqrt(best2);
    return best;
}

// Top-down build splitting at the centroid median of the longest axis: a balanced tree
// (depth ⌈log2 n⌉), which suits the evenly sized triangles of a scan.
struct ClosestPointTree::Builder {
    const TriangleMesh& mesh;
    std::vector<Vec3> centroids;
    std::vector<int> order;
    std::vector<Node>& nodes;

    void box(int first, int last, double* lo, double* hi) const {
        for (int k = 0; k < 3; ++k) lo[k] = kInf, hi[k] = -kInf;
        for (int i = first; i < last; ++i)
            for (int j = 0; j < 3; ++j) {
                const Vec3& p = mesh.corner(order[i], j);
                for (int k = 0; k < 3; ++k)
                    lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
            }
    }

    int build(int first, int last) {
        const int index = static_cast<int>(nodes.size());
        nodes.emplace_back();
        const int n = last - first;
        int mid = last;
        if (n > 1) {
            Vec3 lo = centroids[order[first]], hi = lo;
            for (int i = first; i < last; ++i)
                lo = lo.cwiseMin(centroids[order[i]]), hi = hi.cwiseMax(centroids[order[i]]);
            int axis = 0;
            (hi - lo).maxCoeff(&axis);
            mid = first + n / 2;
            std::nth_element(order.begin() + first, order.begin() + mid, order.begin() + last,
                             [&](int f, int g) { return centroids[f][axis] < centroids[g][axis]; });
        }
        const int ranges[2][2] = {{first, mid}, {mid, last}};
        for (int side = 0; side < 2; ++side) {
            const int a = ranges[side][0], b = ranges[side][1];
            Node& node = nodes[index];
            box(a, b, node.lo[side], node.hi[side]);
            if (b - a <= kLeafSize) {
                nodes[index].child[side] = ~(a << 3 | (b - a));
            } else {
                const int child = build(a, b);
                nodes[index].child[side] = child;
            }
        }
        return index;
    }
};

ClosestPointTree::ClosestPointTree(const TriangleMesh& mesh) {
    const int nf = mesh.faceCount();
    assert(nf > 0 && nf < (1 << 27));
    Builder builder{mesh, {}, {}, nodes_};
    builder.centroids.resize(nf);
    builder.order.resize(nf);
    for (int f = 0; f < nf; ++f) {
        builder.centroids[f] = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
        builder.order[f] = f;
    }
    nodes_.reserve(2 * (nf / kLeafSize + 1));
    builder.build(0, nf);
    faces_ = builder.order;
    corners_.resize(3 * static_cast<size_t>(nf));
    for (int i = 0; i < nf; ++i)
        for (int k = 0; k < 3; ++k) corners_[3 * i + k] = mesh.corner(faces_[i], k);
}

ClosestPoint ClosestPointTree::closest(const Vec3& q) const {
    return search(q, kInf);
}

ClosestPoint ClosestPointTree::closestWithin(const Vec3& q, double maxDistance) const {
    return search(q, maxDistance * maxDistance);
}

// Nearest-box-first search that prunes every box at or beyond best2 from the start.
ClosestPoint ClosestPointTree::search(const Vec3& q, double best2) const {
    int bestTriangle = -1;
    Vec3 bestPoint = Vec3::Zero(), bestBary = Vec3::Zero();
    struct Entry {
        int node;
        double distance2;
    };
    Entry stack[64];
    int top = 0;
    int node = 0;
    for (;;) {
        const Node& n = nodes_[node];
        double d[2] = {boxDistance2(n.lo[0], n.hi[0], q), boxDistance2(n.lo[1], n.hi[1], q)};
        int c[2] = {n.child[0], n.child[1]};
        if (d[1] < d[0]) std::swap(d[0], d[1]), std::swap(c[0], c[1]);
        int descend[2], descendCount = 0;
        for (int side = 0; side < 2; ++side) {
            if (d[side] >= best2) break;
            if (c[side] >= 0) {
                descend[descendCount++] = side;
                continue;
            }
            const int code = ~c[side], first = code >> 3, last = first + (code & 7);
            for (int i = first; i < last; ++i) {
                Vec3 bary;
                const Vec3 p = closestOnTriangle(q, corners_[3 * i], corners_[3 * i + 1],
                                                 corners_[3 * i + 2], bary);
                const double d2 = (p - q).squaredNorm();
                if (d2 < best2) best2 = d2, bestTriangle = i, bestPoint = p, bestBary = bary;
            }
        }
        // Visit the nearer inner child next and keep the farther one for later.
        if (descendCount == 2) stack[top++] = {c[descend[1]], d[descend[1]]};
        if (descendCount > 0 && d[descend[0]] < best2) {
            node = c[descend[0]];
            continue;
        }
        while (top > 0 && stack[top - 1].distance2 >= best2) --top;
        if (top == 0) break;
        node = stack[--top].node;
    }
    ClosestPoint r;
    if (bestTriangle < 0) {
        r.distance = kInf;
        return r;
    }
    r.face = faces_[bestTriangle];
    r.point = bestPoint;
    r.barycentric = bestBary;
    r.distance = std::sqrt(best2);
    return r;
}

double valueAtClosest(const TriangleMesh& mesh, const ClosestPoint& at,
                      const std::vector<double>& perVertex) {
    assert(at.face >= 0 && size_t(at.face) < mesh.triangles.size());
    assert(perVertex.size() == mesh.positions.size());
    const Triangle& t = mesh.triangles[size_t(at.face)];
    return at.barycentric[0] * perVertex[size_t(t[0])] +
           at.barycentric[1] * perVertex[size_t(t[1])] +
           at.barycentric[2] * perVertex[size_t(t[2])];
}

}  // namespace vp
