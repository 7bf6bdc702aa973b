#pragma once
// Sampled symmetric Hausdorff distance between two triangle meshes, in mm: how far the
// simplified tooth strays from the scan (docs/method.md §2, "report the achieved error").
//
// Each surface is sampled at its vertices and on a barycentric grid over every face whose
// longest edge exceeds the sample spacing; every sample's distance to the other surface is
// exact (closest point on the triangles, found through an AABB tree of CGAL kept inside
// hausdorff.cpp). The symmetric distance is the larger of the two one-sided maxima
// h(A, B) = max over a in A of min over b in B of |a − b|. Sampling can only miss a farther
// point, so the result is a lower bound of the true distance that tightens as spacing → 0.

#include <memory>
#include <vector>

#include "progress.h"
#include "triangle_mesh.h"

namespace vp {

struct HausdorffSampling {
    /// Largest distance between neighbouring face samples (mm); 0 chooses it per mesh so that
    /// about sampleBudget face samples cover the surface.
    double spacingMm = 0.0;
    int sampleBudget = 50000;
};

struct HausdorffDistance {
    double fromReferenceMm = 0.0;  ///< max over reference samples of the distance to the other
    double toReferenceMm = 0.0;    ///< max over the other mesh's samples of the distance back
    double symmetricMm() const {
        return fromReferenceMm > toReferenceMm ? fromReferenceMm : toReferenceMm;
    }
};

/// Measures many meshes against one reference mesh, sampling and indexing the reference once.
class HausdorffMeter {
  public:
    /// \pre validateMesh(reference) passes.
    /// \throw InvalidInputError when every face of the reference is degenerate.
    explicit HausdorffMeter(const TriangleMesh& reference, const HausdorffSampling& sampling = {});
    ~HausdorffMeter();
    HausdorffMeter(const HausdorffMeter&) = delete;
    HausdorffMeter& operator=(const HausdorffMeter&) = delete;

    /// \pre validateMesh(other) passes.
    /// \throw InvalidInputError when every face of `other` is degenerate.
    /// \throw CancelledError when progress returns false.
    HausdorffDistance measure(const TriangleMesh& other,
                              const ProgressCallback& progress = {}) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Symmetric sampled Hausdorff distance (mm) between a and b; see HausdorffMeter.
double sampledHausdorffDistance(const TriangleMesh& a, const TriangleMesh& b,
                                const HausdorffSampling& sampling = {});

/// The sample points of a surface: every vertex used by a face, then for every face whose
/// longest edge is longer than spacingMm the points of a barycentric grid of n = ⌈longest /
/// spacing⌉ steps other than its corners. spacingMm must be positive.
std::vector<Vec3> surfaceSamples(const TriangleMesh& mesh, double spacingMm);

}  // namespace vp
