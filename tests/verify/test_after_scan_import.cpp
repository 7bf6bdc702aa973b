// Reading the scan of the cut tooth (docs/method.md §37): a scanner's faults are reported, and
// the scan is registered all the same.

#include "verify/after_scan_import.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

#include "after_cut_scans.h"

namespace vp {
namespace {

using namespace vp::test;

TEST(AfterScanImport, CleanCrownHasNoFaults) {
    const AfterScan scan = readAfterScan(std::string(VP_DATA_DIR) +
                                         "/incisor_crown_opensurface_openfulljaw_p26_fdi11.stl");
    EXPECT_EQ(scan.mesh.faceCount(), 16168);
    EXPECT_EQ(scan.faults.nonManifoldEdges, 0);
    EXPECT_EQ(scan.faults.degenerateFaces, 0);
    EXPECT_EQ(scan.faults.boundaryLoops, 1);
    EXPECT_EQ(scan.faults.selfIntersectingFaces, 0);
}

// A crown with a sliver piercing its surface, written as PLY and read back: two faces
// self-intersect; with a fin on one of its edges as well the edge is non-manifold and the
// self-intersection test is skipped (−1). Both still register.
TEST(AfterScanImport, FaultyScansAreReportedAndStillRegistered) {
    const Design& d = fdi11Design();
    TriangleMesh crown = crownOf(d.layer.mesh);
    const Vec3 a = crown.corner(100, 0), b = crown.corner(100, 1), c = crown.corner(100, 2);
    const Vec3 n = faceNormal(crown, 100), centre = (a + b + c) / 3.0;
    const int base = crown.vertexCount();
    crown.positions.push_back(centre + 0.05 * n);
    crown.positions.push_back(centre - 0.05 * n + 0.01 * (b - a).normalized());
    crown.positions.push_back(centre - 0.05 * n - 0.01 * (b - a).normalized());
    crown.triangles.push_back({base, base + 1, base + 2});
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("veneerprep-after-scan-" + std::to_string(getpid()) + ".ply"))
                                 .string();
    writePly(path, crown);
    const AfterScan pierced = readAfterScan(path);
    EXPECT_EQ(pierced.faults.selfIntersectingFaces, 2);
    EXPECT_EQ(pierced.faults.nonManifoldEdges, 0);
    EXPECT_NO_THROW(registerAfterScan(pierced.mesh, d.target()));

    crown.positions.push_back(a + 0.2 * n);
    crown.triangles.push_back({crown.triangles[100][0], crown.triangles[100][1], base + 3});
    writePly(path, crown);
    const AfterScan finned = readAfterScan(path);
    std::filesystem::remove(path);
    EXPECT_EQ(finned.faults.nonManifoldEdges, 1);
    EXPECT_EQ(finned.faults.selfIntersectingFaces, -1);
    EXPECT_NO_THROW(registerAfterScan(finned.mesh, d.target()));
}

}  // namespace
}  // namespace vp
