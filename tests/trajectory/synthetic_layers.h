#pragma once
// Analytic preparation layers for the path planning tests: a spherical cap with a circular
// window cut to a depth, built ring by ring so every region border runs along mesh edges.

#include <cmath>
#include <vector>

#include "mesh/region_labels.h"
#include "mesh/triangle_mesh.h"

namespace vp::test {

struct CapLayer {
    TriangleMesh mesh;
    std::vector<int> labels;
    double sphereRadius = 10.0;  ///< original surface, centred at the origin
    double depth = 0.3;          ///< the floor is the sphere of radius sphereRadius − depth
    double marginAngle = 0.345;  ///< polar angle of the wall (window rim), rad
    double bandAngle = 0.0;      ///< polar angle where the finishing-line band begins
};

/// The tooth's labial face as a sphere of radius rho seen from +z (feed axis −z). Inside the
/// polar angle marginAngle the floor lies `depth` below; the finishing-line band is the outer
/// `bandWidth` mm of the floor; the wall joins floor and original surface along the normals
/// (radial: as the offset makes it) or, when verticalWall, straight up along +z. The
/// untouched surface reaches 3 mm past the wall.
inline CapLayer makeCapLayer(double rho = 10.0, double depth = 0.3, double marginAngle = 0.345,
                             double bandWidth = 0.45, bool verticalWall = false,
                             int sectors = 200) {
    CapLayer layer;
    layer.sphereRadius = rho;
    layer.depth = depth;
    layer.marginAngle = marginAngle;
    const double floorRadius = rho - depth;
    layer.bandAngle = marginAngle - bandWidth / floorRadius;
    struct Ring {
        double radius, theta;
        int label;  // of the faces between this ring and the previous one
        bool vertical = false;
    };
    std::vector<Ring> rings;
    const int axialRings = 30, bandRings = 5, outsideRings = 30;
    for (int i = 1; i <= axialRings; ++i)
        rings.push_back({floorRadius, layer.bandAngle * i / axialRings, 1});
    for (int i = 1; i <= bandRings; ++i)
        rings.push_back(
            {floorRadius, layer.bandAngle + (marginAngle - layer.bandAngle) * i / bandRings, 2});
    double outsideStart = marginAngle;
    if (verticalWall) {
        outsideStart = std::asin(floorRadius * std::sin(marginAngle) / rho);
        rings.push_back({rho, outsideStart, 3, true});
    } else {
        rings.push_back({rho, marginAngle, 3});
    }
    for (int i = 1; i <= outsideRings; ++i) rings.push_back({rho, outsideStart + 0.3 / rho * i, 0});

    TriangleMesh& m = layer.mesh;
    m.positions.push_back({0, 0, floorRadius});
    for (const Ring& r : rings)
        for (int j = 0; j < sectors; ++j) {
            const double phi = 2.0 * M_PI * j / sectors;
            m.positions.emplace_back(r.radius * std::sin(r.theta) * std::cos(phi),
                                     r.radius * std::sin(r.theta) * std::sin(phi),
                                     r.radius * std::cos(r.theta));
        }
    const auto at = [sectors](int ring, int j) { return 1 + ring * sectors + (j % sectors); };
    for (int j = 0; j < sectors; ++j) {
        m.triangles.push_back({0, at(0, j), at(0, j + 1)});
        layer.labels.push_back(rings[0].label);
    }
    for (size_t i = 1; i < rings.size(); ++i)
        for (int j = 0; j < sectors; ++j) {
            const int a0 = at(i - 1, j), a1 = at(i - 1, j + 1), b0 = at(i, j), b1 = at(i, j + 1);
            m.triangles.push_back({a0, b0, b1});
            m.triangles.push_back({a0, b1, a1});
            layer.labels.push_back(rings[i].label);
            layer.labels.push_back(rings[i].label);
        }
    return layer;
}

/// A labelled layer with an elliptic window on a shallow dome z = −0.02 (x² + y²) (feed −z):
/// rings of ellipses (4σ cos t, 3σ sin t); the axial area is σ ≤ 0.85, the finishing-line
/// band 0.85 < σ ≤ 1, the untouched surface 1 < σ ≤ 1.6 with its rings drifting 2 mm per unit
/// σ toward +x, so it lies mostly on the +x (cervical) side.
inline CapLayer makeEllipticWindow(int sectors = 360) {
    CapLayer layer;
    std::vector<std::pair<double, int>> rings;
    for (int i = 1; i <= 17; ++i) rings.emplace_back(0.05 * i, 1);
    for (int i = 1; i <= 3; ++i) rings.emplace_back(0.85 + 0.05 * i, 2);
    for (int i = 1; i <= 6; ++i) rings.emplace_back(1.0 + 0.1 * i, 0);
    TriangleMesh& m = layer.mesh;
    m.positions.push_back({0, 0, 0});
    for (const auto& [sigma, label] : rings)
        for (int j = 0; j < sectors; ++j) {
            const double t = 2.0 * M_PI * j / sectors;
            const double x = 4.0 * sigma * std::cos(t) + 2.0 * std::max(0.0, sigma - 1.0);
            const double y = 3.0 * sigma * std::sin(t);
            m.positions.emplace_back(x, y, -0.02 * (x * x + y * y));
        }
    const auto at = [sectors](int ring, int j) { return 1 + ring * sectors + (j % sectors); };
    for (int j = 0; j < sectors; ++j) {
        m.triangles.push_back({0, at(0, j), at(0, j + 1)});
        layer.labels.push_back(rings[0].second);
    }
    for (size_t i = 1; i < rings.size(); ++i)
        for (int j = 0; j < sectors; ++j) {
            m.triangles.push_back({at(i - 1, j), at(i, j), at(i, j + 1)});
            m.triangles.push_back({at(i - 1, j), at(i, j + 1), at(i - 1, j + 1)});
            layer.labels.push_back(rings[i].second);
            layer.labels.push_back(rings[i].second);
        }
    return layer;
}

}  // namespace vp::test
