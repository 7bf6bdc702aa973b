#include "triangle_mesh.h"

#include <cmath>
#include <string>

#include "errors.h"

namespace vp {

Vec3 faceNormalScaled(const TriangleMesh& mesh, int face) {
    const Vec3& a = mesh.corner(face, 0);
    return (mesh.corner(face, 1) - a).cross(mesh.corner(face, 2) - a);
}

Vec3 faceNormal(const TriangleMesh& mesh, int face) {
    const Vec3 n = faceNormalScaled(mesh, face);
    const double len = n.norm();
    return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

double faceArea(const TriangleMesh& mesh, int face) {
    return 0.5 * faceNormalScaled(mesh, face).norm();
}

double surfaceArea(const TriangleMesh& mesh) {
    double area = 0.0;
    for (int f = 0; f < mesh.faceCount(); ++f) area += faceArea(mesh, f);
    return area;
}

double signedVolume(const TriangleMesh& mesh) {
    // Translate to the first vertex so large absolute coordinates do not cost precision.
    const Vec3 origin = mesh.positions.empty() ? Vec3::Zero() : mesh.positions[0];
    double sixVolume = 0.0;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 a = mesh.corner(f, 0) - origin;
        const Vec3 b = mesh.corner(f, 1) - origin;
        const Vec3 c = mesh.corner(f, 2) - origin;
        sixVolume += a.dot(b.cross(c));
    }
    return sixVolume / 6.0;
}

BoundingBox boundingBox(const TriangleMesh& mesh) {
    BoundingBox box{mesh.positions.at(0), mesh.positions.at(0)};
    for (const Vec3& p : mesh.positions) {
        box.min = box.min.cwiseMin(p);
        box.max = box.max.cwiseMax(p);
    }
    return box;
}

int degenerateFaceCount(const TriangleMesh& mesh, double areaEpsilon) {
    int count = 0;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        if (faceArea(mesh, f) <= areaEpsilon) ++count;
    }
    return count;
}

void validateMesh(const TriangleMesh& mesh) {
    if (mesh.triangles.empty()) throw InvalidInputError("mesh has no triangles");
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        if (!mesh.positions[v].allFinite()) {
            throw InvalidInputError("vertex " + std::to_string(v) + " has a non-finite coordinate");
        }
    }
    for (int f = 0; f < mesh.faceCount(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const auto i = mesh.triangles[f][k];
            if (i < 0 || i >= mesh.vertexCount()) {
                throw InvalidInputError("face " + std::to_string(f) + " refers to vertex " +
                                        std::to_string(i) + ", but the mesh has " +
                                        std::to_string(mesh.vertexCount()) + " vertices");
            }
        }
    }
}

}  // namespace vp
