#include <gtest/gtest.h>

#include <cmath>

#include "mesh/errors.h"
#include "mesh/tooth_frame.h"

namespace vp {
namespace {

// Points on an axis-aligned box lattice with distinct extents rotated by a known rotation:
// PCA must return the rotated box axes, sorted by extent.
TEST(ToothFrame, RecoversTheAxesOfARotatedBox) {
    const Eigen::Matrix3d rotation =
        (Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized())).toRotationMatrix();
    const Vec3 centre(50, 5, 70);
    TriangleMesh m;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j)
            for (int k = -4; k <= 4; ++k)
                m.positions.push_back(centre + rotation * Vec3(3.0 * i, 1.0 * j, 0.5 * k));
    const ToothFrame frame = computeToothFrame(m);
    EXPECT_LT((frame.centroid - centre).norm(), 1e-9);
    for (int axis = 0; axis < 3; ++axis)
        EXPECT_NEAR(std::abs(frame.axes.col(axis).dot(rotation.col(axis))), 1.0, 1e-9) << axis;
    // Variance of a uniform lattice −4..4 with spacing a is a² · 60 / 9.
    EXPECT_NEAR(frame.eigenvalues[0], 9.0 * 60 / 9, 1e-9);
    EXPECT_NEAR(frame.eigenvalues[2], 0.25 * 60 / 9, 1e-9);
    EXPECT_TRUE(frame.feedAxis().isApprox(frame.axes.col(2)));
    EXPECT_NEAR(frame.axes.determinant(), 1.0, 1e-12);
}

TEST(ToothFrame, NeedsThreeVertices) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}};
    EXPECT_THROW(computeToothFrame(m), InvalidInputError);
}

}  // namespace
}  // namespace vp
