#include "scan_fixtures.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mesh/adjacency.h"
#include "mesh/mesh_io.h"

namespace vp::test {

namespace {

Vec3 toVec(const nlohmann::json& j) {
    return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection §5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

ToothAxes toothAxes(const std::string& key) {
    std::ifstream in(std::string(VP_DATA_DIR) + "/openfulljaw_p26_maxilla_teeth_axes.json");
    if (!in) throw std::runtime_error("cannot open the teeth axes file");
    const nlohmann::json j = nlohmann::json::parse(in).at(key);
    ToothAxes axes;
    axes.centre = toVec(j.at("c"));
    axes.distal = (toVec(j.at("x")) - axes.centre).normalized();
    axes.labial = (toVec(j.at("y")) - axes.centre).normalized();
    axes.incisal = (toVec(j.at("z")) - axes.centre).normalized();
    return axes;
}

TriangleMesh loadScan(const std::string& fileName) {
    std::ifstream probe(std::string(VP_DATA_DIR) + "/" + fileName);
    const std::string dir = probe ? VP_DATA_DIR : VP_SHARED_DATA_DIR;
    return readMesh(dir + "/" + fileName);
}

std::vector<int> labialWindow(const TriangleMesh& mesh, const ToothAxes& axes,
                              const WindowShape& shape) {
    double tip = -INFINITY;
    for (const Vec3& p : mesh.positions) tip = std::max(tip, (p - axes.centre).dot(axes.incisal));
    const double top = tip - shape.incisalInsetMm, bottom = tip - shape.cervicalEndMm;
    const double midLong = 0.5 * (top + bottom), halfLong = 0.5 * (top - bottom);
    const int nf = mesh.faceCount();
    std::vector<char> candidate(nf, 0);
    int seed = -1;
    double seedDistance = INFINITY;
    for (int f = 0; f < nf; ++f) {
        const Vec3 c =
            (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0 - axes.centre;
        const double x = c.dot(axes.distal) / shape.halfWidthMm;
        const double z = (c.dot(axes.incisal) - midLong) / halfLong;
        candidate[f] = faceNormal(mesh, f).dot(axes.labial) > 0.2 && x * x + z * z < 1.0;
        if (candidate[f] && x * x + z * z < seedDistance) seedDistance = x * x + z * z, seed = f;
    }
    if (seed < 0) throw std::runtime_error("labial window: no face inside the ellipse");
    const MeshAdjacency adjacency(mesh);
    // The connected part of the candidates around the centre.
    const auto flood = [&](int start, const std::vector<char>& allowed, std::vector<int>& label,
                           int value) {
        std::deque<int> queue{start};
        label[start] = value;
        while (!queue.empty()) {
            const int f = queue.front();
            queue.pop_front();
            for (int k = 0; k < 3; ++k) {
                const int g = adjacency.oppositeFace(f, k);
                if (g >= 0 && allowed[g] && label[g] < 0) label[g] = value, queue.push_back(g);
            }
        }
    };
    std::vector<int> component(nf, -1);
    flood(seed, candidate, component, 1);
    std::vector<int> labels(nf, 0);
    for (int f = 0; f < nf; ++f) labels[f] = component[f] == 1;
    for (;;) {
        // Fill holes: every part of the rest but the largest becomes preparation area.
        std::vector<char> rest(nf);
        for (int f = 0; f < nf; ++f) rest[f] = labels[f] == 0;
        std::vector<int> part(nf, -1);
        std::vector<int> sizes;
        for (int f = 0; f < nf; ++f)
            if (rest[f] && part[f] < 0)
                flood(f, rest, part, static_cast<int>(sizes.size())), sizes.push_back(0);
        for (int f = 0; f < nf; ++f)
            if (part[f] >= 0) ++sizes[part[f]];
        const int largest =
            static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
        for (int f = 0; f < nf; ++f)
            if (part[f] >= 0 && part[f] != largest) labels[f] = 1;
        // Fill pinches: a vertex with more than two margin edges takes all its faces.
        std::vector<int> marginEdges(mesh.vertexCount(), 0);
        for (const MeshEdge& e : adjacency.edges())
            if (e.faceCount == 2 && labels[e.face0] != labels[e.face1])
                ++marginEdges[e.v0], ++marginEdges[e.v1];
        bool changed = false;
        for (int f = 0; f < nf; ++f) {
            if (labels[f]) continue;
            for (int v : mesh.triangles[f])
                if (marginEdges[v] > 2) labels[f] = 1, changed = true;
        }
        if (!changed) return labels;
    }
}

double bruteForceDistance(const TriangleMesh& mesh, const Vec3& p) {
    double best = INFINITY;
    for (int f = 0; f < mesh.faceCount(); ++f)
        best = std::min(best, (p - closestOnTriangle(p, mesh.corner(f, 0), mesh.corner(f, 1),
                                                     mesh.corner(f, 2)))
                                  .squaredNorm());
    return std::sqrt(best);
}

double windingNumber(const TriangleMesh& mesh, const Vec3& p) {
    // Van Oosterom–Strackee solid angle of each triangle seen from p.
    double total = 0.0;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 a = mesh.corner(f, 0) - p, b = mesh.corner(f, 1) - p, c = mesh.corner(f, 2) - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double numerator = a.dot(b.cross(c));
        const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        total += 2.0 * std::atan2(numerator, denominator);
    }
    return total / (4.0 * M_PI);
}

}  // namespace vp::test
