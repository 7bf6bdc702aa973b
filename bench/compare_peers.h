#pragma once
// The peer of compare_bench in its own translation unit (Open3D's headers are slow to compile
// and are needed nowhere else): Open3D 0.16's global registration of point clouds.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp::bench {

/// Points with unit normals, mm.
struct OrientedPoints {
    std::vector<Vec3> points;
    std::vector<Vec3> normals;
};

struct Open3dOptions {
    double voxelMm = 0.4;           ///< the voxel both clouds are thinned to for the features
    double icpDistanceMm = 0.1;     ///< the final point-to-plane ICP's correspondence distance
    int icpIterations = 60;         ///< per ICP stage
    int ransacIterations = 100000;  ///< at most; RANSAC stops earlier at 0.999 confidence
    int seed = 1;                   ///< Open3D's global random seed
};

struct Open3dResult {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< source → target
    Vec3 translation = Vec3::Zero();
    double globalSeconds = 0.0;  ///< thinning, normals, FPFH and RANSAC
    double icpSeconds = 0.0;     ///< the two point-to-plane ICP stages
    double inlierRmseMm = 0.0;   ///< Open3D's own: over its last ICP's correspondences
    double fitness = 0.0;        ///< Open3D's own: share of source points corresponded
};

/// Open3D's pipeline as its tutorial gives it: both clouds thinned to a voxel, normals
/// re-estimated, FPFH features (radius 5 voxels), RANSAC on mutual feature matches
/// (3 points, edge-length and distance checkers, 1.5 voxels), then point-to-plane ICP on the
/// full clouds at 1.5 voxels and at icpDistanceMm.
Open3dResult open3dRegistration(const OrientedPoints& source, const OrientedPoints& target,
                                const Open3dOptions& options);

}  // namespace vp::bench
