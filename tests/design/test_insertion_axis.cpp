#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "design/insertion_axis.h"
#include "mesh/errors.h"

namespace vp {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angleDeg(const Vec3& a, const Vec3& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / kPi;
}

// A frame as a scan gives it: feed into the tooth along +y, incisal −z but leaning 10° toward
// the feed, mesial roughly −x.
InsertionFrame leaningFrame() {
    const double t = 10.0 * kPi / 180.0;
    return insertionFrame(Vec3(0, 1, 0), Vec3(0, std::sin(t), -std::cos(t)), Vec3(-1, 0.2, 0));
}

TEST(InsertionAxis, TheFrameIsOrthonormalAndKeepsItsSides) {
    const InsertionFrame f = leaningFrame();
    EXPECT_NEAR(f.feed.dot(f.mesial), 0.0, 1e-12);
    EXPECT_NEAR(f.feed.dot(f.incisal), 0.0, 1e-12);
    EXPECT_NEAR(f.mesial.dot(f.incisal), 0.0, 1e-12);
    EXPECT_NEAR(f.mesial.x(), -1.0, 1e-12);
    EXPECT_NEAR(f.incisal.z(), -1.0, 1e-12);
}

TEST(InsertionAxis, NoTiltIsTheFeedAndEachTiltIsTheAngleSeenInItsView) {
    const InsertionFrame f = leaningFrame();
    EXPECT_LT((insertionDirection(f, {}) - f.feed).norm(), 1e-15);
    // Tilted toward mesial by 45°: 45° from the feed, in the plane of feed and mesial, and the
    // veneer comes from the mesial side (its direction into the tooth points distally).
    const Vec3 mesial45 = insertionDirection(f, {45.0, 0.0});
    EXPECT_NEAR(angleDeg(mesial45, f.feed), 45.0, 1e-9);
    EXPECT_NEAR(mesial45.dot(f.incisal), 0.0, 1e-12);
    EXPECT_LT(mesial45.dot(f.mesial), 0.0);
    const Vec3 cervical20 = insertionDirection(f, {0.0, -20.0});
    EXPECT_NEAR(angleDeg(cervical20, f.feed), 20.0, 1e-9);
    EXPECT_GT(cervical20.dot(f.incisal), 0.0);
    // Both: each angle is the one seen in its view (the projection on its plane).
    const Vec3 both = insertionDirection(f, {30.0, 15.0});
    const Vec3 from = -both;
    EXPECT_NEAR(std::atan2(from.dot(f.mesial), -from.dot(f.feed)) * 180.0 / kPi, 30.0, 1e-9);
    EXPECT_NEAR(std::atan2(from.dot(f.incisal), -from.dot(f.feed)) * 180.0 / kPi, 15.0, 1e-9);
    EXPECT_NEAR(both.norm(), 1.0, 1e-12);
}

TEST(InsertionAxis, TiltsOfADirectionRoundTrip) {
    const InsertionFrame f = leaningFrame();
    for (const InsertionTilt t : {InsertionTilt{0, 0}, InsertionTilt{-35, 12},
                                  InsertionTilt{60, -60}, InsertionTilt{5.5, 44.25}}) {
        const InsertionTilt back = insertionTilt(f, 3.0 * insertionDirection(f, t));
        EXPECT_NEAR(back.mesialDeg, t.mesialDeg, 1e-9);
        EXPECT_NEAR(back.incisalDeg, t.incisalDeg, 1e-9);
    }
}

TEST(InsertionAxis, BadTiltsAndDirectionsAreRefused) {
    const InsertionFrame f = leaningFrame();
    EXPECT_THROW(insertionDirection(f, {90.0, 0.0}), InvalidInputError);
    EXPECT_THROW(insertionDirection(f, {0.0, NAN}), InvalidInputError);
    try {
        insertionTilt(f, -f.feed);
        FAIL() << "a direction out of the tooth has no tilt";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("does not point into the tooth"), std::string::npos);
    }
    EXPECT_THROW(insertionFrame(Vec3(0, 1, 0), Vec3(0, 2, 0), Vec3(1, 0, 0)), InvalidInputError);
    EXPECT_THROW(insertionFrame(Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0, 0, 1)), InvalidInputError);
    EXPECT_THROW(insertionFrame(Vec3::Zero(), Vec3(0, 0, 1), Vec3(1, 0, 0)), InvalidInputError);
}

}  // namespace
}  // namespace vp
