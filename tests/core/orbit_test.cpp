#include "core/model/orbit.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace shadelab {
namespace {

void expect_near(const Vec3& a, const Vec3& b) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << i;
}

TEST(Orbit, QuarterTurnsAboutY) {
    Camera c;  // eye (0,0,4), target origin, up +y
    expect_near(turntable_camera(c, 0, 4).eye, {0, 0, 4});
    expect_near(turntable_camera(c, 1, 4).eye, {4, 0, 0});   // right-hand rule about +y: +z goes to +x
    expect_near(turntable_camera(c, 2, 4).eye, {0, 0, -4});
    expect_near(turntable_camera(c, 3, 4).eye, {-4, 0, 0});
}

TEST(Orbit, KeepsDistanceHeightAndTarget) {
    Camera c;
    c.eye = {1, 2, 3};
    c.target = {1, -1, 0};
    c.up = {0, 2, 0};
    for (int f = 0; f < 7; ++f) {
        const Camera o = turntable_camera(c, f, 7);
        EXPECT_NEAR(glm::length(o.eye - o.target), glm::length(c.eye - c.target), 1e-12);
        EXPECT_NEAR(o.eye.y, c.eye.y, 1e-12);
        EXPECT_EQ(o.target, c.target);
        EXPECT_EQ(o.up, c.up);
    }
}

}  // namespace
}  // namespace shadelab
