#include "renderer_impl.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include "colour_ramp.h"
#include "mesh/errors.h"

namespace vp {

void Renderer::Impl::createShapeGeometry(Geometry& g, const ShapeMesh& shape,
                                         const ShapeMesh& moving) {
    // One buffer of each: the moving shape's vertices after the shape's, its indices after
    // the shape's and shifted by its vertex count.
    ShapeMesh both;
    if (!moving.indices.empty()) {
        both = shape;
        both.vertices.insert(both.vertices.end(), moving.vertices.begin(), moving.vertices.end());
        for (std::uint32_t i : moving.indices)
            both.indices.push_back(i + static_cast<std::uint32_t>(shape.vertexCount()));
    }
    const ShapeMesh& drawn = moving.indices.empty() ? shape : both;
    if (!g.vao) {
        gl.GenVertexArrays(1, &g.vao);
        gl.GenBuffers(1, &g.vertices);
        gl.GenBuffers(1, &g.indices);
    }
    gl.BindVertexArray(g.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vertices);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(drawn.vertices.size() * sizeof(float)),
                  drawn.vertices.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                           reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(drawn.indices.size() * sizeof(GLuint)),
                  drawn.indices.data(), GL_STATIC_DRAW);
    gl.BindVertexArray(0);
    g.count = static_cast<GLsizei>(shape.indices.size());
    g.movingCount = static_cast<GLsizei>(moving.indices.size());
}

void Renderer::Impl::createRibbonGeometry(Geometry& g) {
    gl.GenVertexArrays(1, &g.vao);
    gl.GenBuffers(1, &g.vertices);
    gl.BindVertexArray(g.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vertices);
    const GLsizei stride = kRibbonFloats * sizeof(float);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(6 * sizeof(float)));
    gl.EnableVertexAttribArray(3);
    gl.VertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(7 * sizeof(float)));
    gl.BindVertexArray(0);
}

// Per-instance placement (offset, scale) and colour: attributes 2 and 3, one per instance.
void Renderer::Impl::uploadInstances(Geometry& g, const std::vector<float>& data) {
    gl.BindVertexArray(g.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.instanceBuffer);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                  GL_DYNAMIC_DRAW);
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
    gl.VertexAttribDivisor(2, 1);
    gl.EnableVertexAttribArray(3);
    gl.VertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                           reinterpret_cast<const void*>(4 * sizeof(float)));
    gl.VertexAttribDivisor(3, 1);
    gl.BindVertexArray(0);
    g.instances = static_cast<GLsizei>(data.size() / 7);
    stats.overlayBytesUploaded += data.size() * sizeof(float);
}

void Renderer::Impl::uploadPoints() {
    std::vector<float> data;
    data.reserve(points.size() * 7);
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
        const Vec3 p = points[i] - origin;
        const Rgb& c = i == highlighted ? settings.highlightedPointColour : settings.pointColour;
        data.insert(data.end(), {float(p.x()), float(p.y()), float(p.z()),
                                 float(settings.pointRadiusMm), c.x(), c.y(), c.z()});
    }
    for (const Mark& m : marks) {
        const Vec3 p = m.position - origin;
        data.insert(data.end(), {float(p.x()), float(p.y()), float(p.z()), float(m.radiusMm),
                                 m.colour.x(), m.colour.y(), m.colour.z()});
    }
    uploadInstances(sphere, data);
}

void Renderer::Impl::uploadArrow() {
    uploadArrowShape(arrowGeometry, arrow, settings.feedAxisColour);
}

void Renderer::Impl::uploadFrameAxes() {
    for (int k = 0; k < 3; ++k)
        uploadArrowShape(frameGeometry[k],
                         frameAxes.empty() ? std::nullopt : std::optional<Arrow>(frameAxes[k]),
                         settings.frameAxisColours[k]);
}

void Renderer::Impl::uploadStyledPaths() {
    for (int k = 0; k < kPathStyles; ++k) {
        std::vector<std::vector<Vec3>> lines;
        for (const StyledPath& path : styledPaths)
            if (static_cast<int>(path.style) == k) lines.push_back(path.points);
        uploadRibbon(styledPath[k], lines, false);
    }
}

// The ball, and a shank from the ball's top up its axis that narrows to the ball like a bur's
// neck (an arrow pointing at the ball).
void Renderer::Impl::uploadBur() {
    if (!bur) {
        burBall.instances = 0;
        burShank.count = 0;
        return;
    }
    const Rgb& c = settings.burColour;
    const Vec3 p = bur->ballCentre - origin;
    uploadInstances(burBall, {float(p.x()), float(p.y()), float(p.z()), float(bur->radiusMm), c.x(),
                              c.y(), c.z()});
    constexpr double kShankLengthMm = 12.0, kShankRadii = 0.3;
    const Vec3 top = bur->ballCentre + bur->radiusMm * bur->shankAxis;
    uploadArrowShape(burShank,
                     Arrow{top + kShankLengthMm * bur->shankAxis, top, kShankRadii * bur->radiusMm},
                     c);
}

void Renderer::Impl::uploadArrowShape(Geometry& g, const std::optional<Arrow>& a, const Rgb& c) {
    if (!a) {
        g.count = 0;
        return;
    }
    const ShapeMesh shape = arrowShape(a->tail, a->head, a->radiusMm, origin);
    createShapeGeometry(g, shape);
    uploadInstances(g, {0.0f, 0.0f, 0.0f, 1.0f, c.x(), c.y(), c.z()});
    stats.overlayBytesUploaded +=
        shape.vertices.size() * sizeof(float) + shape.indices.size() * sizeof(GLuint);
}

void Renderer::Impl::uploadRibbon(Geometry& g, const std::vector<std::vector<Vec3>>& polylines,
                                  bool closed) {
    std::vector<float> data;
    for (const auto& line : polylines) appendRibbon(data, line, closed, origin);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vertices);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                  GL_DYNAMIC_DRAW);
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    g.count = static_cast<GLsizei>(data.size() / kRibbonFloats);
    stats.overlayBytesUploaded += data.size() * sizeof(float);
}

std::vector<float> Renderer::Impl::vertexData(const TriangleMesh& m) const {
    // Area-weighted vertex normals: the sum of the unnormalised face normals around a vertex.
    std::vector<Vec3> normals(m.positions.size(), Vec3::Zero());
    for (int f = 0; f < m.faceCount(); ++f) {
        const Vec3 n = faceNormalScaled(m, f);
        for (int k = 0; k < 3; ++k) normals[m.triangles[f][k]] += n;
    }
    std::vector<float> vertices(6 * m.positions.size());
    for (size_t i = 0; i < m.positions.size(); ++i) {
        const Vec3 p = m.positions[i] - origin;
        const double length = normals[i].norm();
        const Vec3 n = length > 0.0 ? Vec3(normals[i] / length) : Vec3::UnitZ();
        for (int k = 0; k < 3; ++k) {
            vertices[6 * i + k] = float(p[k]);
            vertices[6 * i + 3 + k] = float(n[k]);
        }
    }
    return vertices;
}

void Renderer::setMesh(const TriangleMesh& m) {
    Impl& d = *impl_;
    d.meshBox = boundingBox(m);
    d.origin = 0.5 * (d.meshBox.min + d.meshBox.max);
    d.meshVertexData = d.vertexData(m);
    d.meshTriangles = m.triangles;
    d.interaction.count = 0;  // the copy was of the mesh before
    ShapeMesh shape;
    shape.vertices = d.meshVertexData;
    shape.indices.resize(3 * m.triangles.size());
    for (size_t f = 0; f < m.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) shape.indices[3 * f + k] = std::uint32_t(m.triangles[f][k]);
    d.createShapeGeometry(d.mesh, shape);
    d.gl.BindVertexArray(d.mesh.vao);
    d.gl.DisableVertexAttribArray(2);  // no colour map for the new mesh yet
    d.gl.BindVertexArray(0);
    d.showScalars = false;
    d.checkMemory("the mesh");
    d.meshFaces = m.faceCount();
    d.meshVertices = m.vertexCount();
    ++d.meshGeneration;
    d.stats.meshBytesUploaded +=
        shape.vertices.size() * sizeof(float) + shape.indices.size() * sizeof(GLuint);
    setFaceRegions({});
    // Overlays are stored around the origin: place them around the new one.
    d.uploadPoints();
    d.uploadArrow();
    d.uploadFrameAxes();
    d.uploadRibbon(d.margin, {d.marginPoints}, d.marginClosed);
    d.uploadRibbon(d.burPath, d.burPolylines, false);
    d.uploadRibbon(d.markLines, d.markPolylines, false);
    d.uploadStyledPaths();
    d.uploadBur();
}

void Renderer::Impl::uploadRegions(GLuint buffer, const std::vector<FaceRegion>& regions, int faces,
                                   const char* what) {
    if (!regions.empty() && static_cast<int>(regions.size()) != faces)
        throw InvalidInputError(std::string(what) + ": " + std::to_string(regions.size()) +
                                " regions for a mesh of " + std::to_string(faces) + " faces");
    for (size_t f = 0; f < regions.size(); ++f)
        if (static_cast<int>(regions[f]) > static_cast<int>(FaceRegion::NonPreparation))
            throw InvalidInputError(std::string(what) + ": face " + std::to_string(f + 1) +
                                    " has unknown region " +
                                    std::to_string(static_cast<int>(regions[f])));
    if (regions.empty()) return;
    gl.BindBuffer(GL_TEXTURE_BUFFER, buffer);
    gl.BufferData(GL_TEXTURE_BUFFER, GLsizeiptr(regions.size()), regions.data(), GL_DYNAMIC_DRAW);
    gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
    stats.meshBytesUploaded += regions.size();
}

void Renderer::setFaceRegions(const std::vector<FaceRegion>& regions) {
    Impl& d = *impl_;
    d.uploadRegions(d.regionBuffer, regions, d.meshFaces, "face regions");
    d.showRegions = !regions.empty();
}

void Renderer::setVertexScalars(const std::vector<float>& values, float low, float high,
                                ColourRampKind kind) {
    Impl& d = *impl_;
    const int vertices = d.mesh.count > 0 ? d.meshVertices : 0;
    if (!values.empty() && static_cast<int>(values.size()) != vertices)
        throw InvalidInputError("colour map: " + std::to_string(values.size()) +
                                " values for a mesh of " + std::to_string(vertices) + " vertices");
    if (!values.empty() && !(low < high))
        throw InvalidInputError("colour map: the range " + std::to_string(low) + " – " +
                                std::to_string(high) + " is empty");
    d.showScalars = !values.empty();
    if (d.showScalars) {
        d.scalarRange = Eigen::Vector2f(low, high);
        d.scalarRamp = kind;
        d.gl.BindBuffer(GL_ARRAY_BUFFER, d.scalarBuffer);
        d.gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(float)), values.data(),
                        GL_DYNAMIC_DRAW);
        d.gl.BindBuffer(GL_ARRAY_BUFFER, 0);
        d.stats.meshBytesUploaded += values.size() * sizeof(float);
    }
    d.bindScalars(d.mesh.vao);
    if (d.interaction.vao) d.bindScalars(d.interaction.vao);
}

// Attribute 2 of `vao`: the colour map's values when one is shown, else the constant 0.
void Renderer::Impl::bindScalars(GLuint vao) {
    gl.BindVertexArray(vao);
    if (showScalars) {
        gl.BindBuffer(GL_ARRAY_BUFFER, scalarBuffer);
        gl.EnableVertexAttribArray(2);
        gl.VertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    } else {
        gl.DisableVertexAttribArray(2);
    }
    gl.BindVertexArray(0);
}

}  // namespace vp
