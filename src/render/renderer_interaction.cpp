#include "renderer_impl.h"

#include <algorithm>
#include <string>

#include "mesh/errors.h"

namespace vp {

namespace {

// Changed vertices closer than this are uploaded in one run: a call costs more than the bytes.
constexpr size_t kRunGapVertices = 256;

}  // namespace

void Renderer::setInteractionMesh(const std::vector<Triangle>& triangles,
                                  const std::vector<FaceRegion>& regions) {
    Impl& d = *impl_;
    for (size_t f = 0; f < triangles.size(); ++f)
        for (int k = 0; k < 3; ++k)
            if (triangles[f][k] < 0 || triangles[f][k] >= d.meshVertices)
                throw InvalidInputError("interaction mesh: triangle " + std::to_string(f + 1) +
                                        " refers to vertex " + std::to_string(triangles[f][k]) +
                                        " of a mesh of " + std::to_string(d.meshVertices) +
                                        " vertices");
    d.uploadRegions(d.interactionRegionBuffer, regions, static_cast<int>(triangles.size()),
                    "interaction regions");
    if (!d.interaction.vao) {
        d.gl.GenVertexArrays(1, &d.interaction.vao);
        d.gl.GenBuffers(1, &d.interaction.indices);
    }
    // The mesh's own vertex buffer, in the same layout (position, normal), and the copy's
    // triangles.
    d.gl.BindVertexArray(d.interaction.vao);
    d.gl.BindBuffer(GL_ARRAY_BUFFER, d.mesh.vertices);
    d.gl.EnableVertexAttribArray(0);
    d.gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    d.gl.EnableVertexAttribArray(1);
    d.gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                             reinterpret_cast<const void*>(3 * sizeof(float)));
    d.gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.interaction.indices);
    d.gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(triangles.size() * sizeof(Triangle)),
                    triangles.data(), GL_STATIC_DRAW);
    d.gl.BindVertexArray(0);
    d.gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    d.bindScalars(d.interaction.vao);
    d.interaction.count = static_cast<GLsizei>(3 * triangles.size());
    d.showInteractionRegions = !regions.empty();
    d.stats.meshBytesUploaded += triangles.size() * sizeof(Triangle);
    d.checkMemory("the interaction mesh");
}

void Renderer::setInteractionRegions(const std::vector<FaceRegion>& regions) {
    Impl& d = *impl_;
    d.uploadRegions(d.interactionRegionBuffer, regions, d.interaction.count / 3,
                    "interaction regions");
    d.showInteractionRegions = !regions.empty();
}

int Renderer::interactionFaces() const {
    return impl_->interaction.count / 3;
}

void Renderer::setMoving(bool moving) {
    impl_->moving = moving;
}

bool Renderer::moving() const {
    return impl_->moving;
}

bool Renderer::moveVertices(const TriangleMesh& m) {
    Impl& d = *impl_;
    d.stats.lastMovedBytes = 0;
    if (d.mesh.count == 0 || m.vertexCount() != d.meshVertices || m.triangles != d.meshTriangles)
        return false;
    // The origin stays: the moved mesh is drawn around the old one, a few mm away at most.
    std::vector<float> data = d.vertexData(m);
    const size_t n = static_cast<size_t>(d.meshVertices);
    auto differs = [&](size_t v) {
        return !std::equal(&data[6 * v], &data[6 * v] + 6, &d.meshVertexData[6 * v]);
    };
    d.gl.BindBuffer(GL_ARRAY_BUFFER, d.mesh.vertices);
    for (size_t v = 0; v < n;) {
        if (!differs(v)) {
            ++v;
            continue;
        }
        // A run from v to the last changed vertex before a gap of kRunGapVertices unchanged ones.
        size_t last = v, w = v + 1;
        for (; w < n && w - last <= kRunGapVertices; ++w)
            if (differs(w)) last = w;
        const GLsizeiptr offset = GLsizeiptr(6 * v * sizeof(float));
        const GLsizeiptr bytes = GLsizeiptr(6 * (last + 1 - v) * sizeof(float));
        d.gl.BufferSubData(GL_ARRAY_BUFFER, offset, bytes, &data[6 * v]);
        d.stats.lastMovedBytes += size_t(bytes);
        v = last + 1;
    }
    d.gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    d.stats.meshBytesUploaded += d.stats.lastMovedBytes;
    d.meshVertexData = std::move(data);
    d.meshBox = boundingBox(m);
    ++d.meshGeneration;  // the picking pass saw the vertices where they were
    return true;
}

}  // namespace vp
