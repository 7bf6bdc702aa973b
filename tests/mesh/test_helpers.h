#pragma once
// Small hand-built meshes and file helpers shared by the mesh tests.

#include <filesystem>
#include <fstream>
#include <string>

#include "mesh/triangle_mesh.h"

namespace vp::test {

/// Regular tetrahedron-like closed mesh, outward oriented.
inline TriangleMesh tetrahedron() {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    return m;
}

/// Unit square in z = 0 split along its diagonal, counter-clockwise seen from +z.
inline TriangleMesh square() {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

inline std::string dataPath(const std::string& name) {
    return std::string(VP_DATA_DIR) + "/" + name;
}

/// A fresh scratch directory per test binary under the system temp folder.
inline std::string scratchPath(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "veneerprep-tests";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

inline std::string writeScratch(const std::string& name, const std::string& bytes) {
    const std::string path = scratchPath(name);
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

}  // namespace vp::test
