#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/CorrespondenceChecker.h>
#include <open3d/pipelines/registration/Feature.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>
#include <open3d/utility/Logging.h>
#include <open3d/utility/Random.h>

#include <chrono>

#include "compare_peers.h"

namespace vp::bench {

namespace {

namespace reg = open3d::pipelines::registration;
using open3d::geometry::KDTreeSearchParamHybrid;
using open3d::geometry::PointCloud;

PointCloud cloudOf(const OrientedPoints& in) {
    PointCloud cloud(in.points);
    cloud.normals_ = in.normals;
    return cloud;
}

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

Open3dResult open3dRegistration(const OrientedPoints& source, const OrientedPoints& target,
                                const Open3dOptions& options) {
    open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
    open3d::utility::random::Seed(options.seed);
    const PointCloud from = cloudOf(source), to = cloudOf(target);
    const double v = options.voxelMm;
    Open3dResult out;
    auto start = std::chrono::steady_clock::now();
    const auto thinned = [&](const PointCloud& cloud) {
        auto down = cloud.VoxelDownSample(v);
        down->EstimateNormals(KDTreeSearchParamHybrid(2.0 * v, 30));
        return down;
    };
    const auto fromDown = thinned(from), toDown = thinned(to);
    const auto fromFeatures =
        reg::ComputeFPFHFeature(*fromDown, KDTreeSearchParamHybrid(5 * v, 100));
    const auto toFeatures = reg::ComputeFPFHFeature(*toDown, KDTreeSearchParamHybrid(5 * v, 100));
    const reg::CorrespondenceCheckerBasedOnEdgeLength edges(0.9);
    const reg::CorrespondenceCheckerBasedOnDistance distance(1.5 * v);
    const reg::RegistrationResult global = reg::RegistrationRANSACBasedOnFeatureMatching(
        *fromDown, *toDown, *fromFeatures, *toFeatures, true, 1.5 * v,
        reg::TransformationEstimationPointToPoint(false), 3, {edges, distance},
        reg::RANSACConvergenceCriteria(options.ransacIterations, 0.999));
    out.globalSeconds = since(start);
    start = std::chrono::steady_clock::now();
    const reg::ICPConvergenceCriteria converged(1e-9, 1e-9, options.icpIterations);
    const reg::RegistrationResult coarse =
        reg::RegistrationICP(from, to, 1.5 * v, global.transformation_,
                             reg::TransformationEstimationPointToPlane(), converged);
    const reg::RegistrationResult fine =
        reg::RegistrationICP(from, to, options.icpDistanceMm, coarse.transformation_,
                             reg::TransformationEstimationPointToPlane(), converged);
    out.icpSeconds = since(start);
    out.rotation = fine.transformation_.topLeftCorner<3, 3>();
    out.translation = fine.transformation_.topRightCorner<3, 1>();
    out.inlierRmseMm = fine.inlier_rmse_;
    out.fitness = fine.fitness_;
    return out;
}

}  // namespace vp::bench
