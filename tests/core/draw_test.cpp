#include "sinew/draw.hpp"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "test_util.hpp"

namespace sinew {
namespace {

TEST(EllipsoidBounds, SphereAndAxisAligned) {
  Ellipsoid sphere{Vec3(1, 2, 3), axis_angle(glm::normalize(Vec3(1, 1, 0)), 0.7), Vec3(0.5)};
  const Bounds s = ellipsoid_bounds(sphere);
  EXPECT_NEAR(glm::length(s.lo - Vec3(0.5, 1.5, 2.5)), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(s.hi - Vec3(1.5, 2.5, 3.5)), 0.0, 1e-15);
  Ellipsoid box{Vec3(0.0), axis_angle(Vec3(0, 0, 1), kPi / 2), Vec3(3, 1, 2)};  // x turned onto y
  const Bounds b = ellipsoid_bounds(box);
  EXPECT_NEAR(glm::length(b.hi - Vec3(1, 3, 2)), 0.0, 1e-15);
}

TEST(EllipsoidBounds, TightAroundSurfacePoints) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1), r(0.1, 2);
  for (int trial = 0; trial < 100; ++trial) {
    const Ellipsoid e{Vec3(u(rng), u(rng), u(rng)),
                      axis_angle(glm::normalize(Vec3(u(rng), u(rng), u(rng))), 3 * u(rng)),
                      Vec3(r(rng), r(rng), r(rng))};
    const Bounds b = ellipsoid_bounds(e);
    Vec3 reach_lo(1e9), reach_hi(-1e9);
    for (int k = 0; k < 20000; ++k) {
      const Vec3 dir = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
      const Vec3 p = e.center + e.rotation * (e.radii * dir);
      for (int i = 0; i < 3; ++i) {
        ASSERT_GE(p[i], b.lo[i] - 1e-12);
        ASSERT_LE(p[i], b.hi[i] + 1e-12);
      }
      reach_lo = glm::min(reach_lo, p);
      reach_hi = glm::max(reach_hi, p);
    }
    // Sampled points come close to every face: the box is no larger than it must be.
    EXPECT_LT(glm::length(reach_lo - b.lo), 0.05 * glm::length(e.radii));
    EXPECT_LT(glm::length(reach_hi - b.hi), 0.05 * glm::length(e.radii));
  }
}

TEST(DrawList, MatchesTheSolverOutputs) {
  const auto rig = test::rig_from(test::kChainXml);
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  s.command = {0.5, 0.0, 1.0, 0.0, 0.7};
  update(*rig, s, 1.0);
  BodyTransform body;
  body.translation = Vec3(0, 0, 2);
  body.scale = 2.0;
  DrawList list;
  build_draw_list(*rig, s, body, list);
  ASSERT_EQ(list.bones.size(), 4u);
  ASSERT_EQ(list.joints.size(), 3u);  // every bone but the root joins a parent
  ASSERT_EQ(list.tendons.size(), 3u);
  ASSERT_EQ(list.muscles.size(), 5u);
  std::vector<Ellipsoid> e(rig->muscle_count());
  muscle_ellipsoids(*rig, s, body, e);
  for (int m = 0; m < rig->muscle_count(); ++m) {
    EXPECT_EQ(list.muscles[m].shape.center, e[m].center);
    EXPECT_EQ(list.muscles[m].activation, s.activation[m]);
    const Bounds mb = ellipsoid_bounds(e[m]);
    for (int i = 0; i < 3; ++i) EXPECT_LE(list.bounds.lo[i], mb.lo[i]);
    for (int i = 0; i < 3; ++i) EXPECT_GE(list.bounds.hi[i], mb.hi[i]);
  }
  for (int t = 0; t < rig->tendon_count(); ++t) {
    // Drawn tendons are as long as the solver's tendons, times the body scale.
    EXPECT_NEAR(glm::length(list.tendons[t].b - list.tendons[t].a), 2.0 * tendon_length(*rig, s, t), 1e-12);
  }
  EXPECT_EQ(list.joints[0], list.bones[1].a);
  // A second build reuses the storage.
  const void* before = list.muscles.data();
  build_draw_list(*rig, s, body, list);
  EXPECT_EQ(list.muscles.data(), before);
}

TEST(Camera, FrameFitsTheBoundsInView) {
  const auto rig = test::load_or_fail(test::models_dir() + "/human.xml");
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  update(*rig, s, 0.0);
  DrawList list;
  build_draw_list(*rig, s, BodyTransform{}, list);
  for (const double aspect : {16.0 / 9.0, 1.0, 0.5}) {
    const OrbitCamera cam = frame(list.bounds, aspect, 35, 15, 40);
    const Vec3 eye = cam.eye();
    EXPECT_NEAR(glm::length(eye - cam.target), cam.distance, 1e-12);
    const Vec3 fwd = glm::normalize(cam.target - eye);
    const Vec3 right = glm::normalize(glm::cross(fwd, Vec3(0, 1, 0)));
    const Vec3 up = glm::cross(right, fwd);
    const double tan_y = std::tan(20 * kDegToRad), tan_x = tan_y * aspect;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p((corner & 1) ? list.bounds.hi.x : list.bounds.lo.x,
                   (corner & 2) ? list.bounds.hi.y : list.bounds.lo.y,
                   (corner & 4) ? list.bounds.hi.z : list.bounds.lo.z);
      const Vec3 d = p - eye;
      const double z = glm::dot(d, fwd);
      ASSERT_GT(z, 0.0);
      EXPECT_LE(std::abs(glm::dot(d, right)) / z, tan_x + 1e-12) << aspect;
      EXPECT_LE(std::abs(glm::dot(d, up)) / z, tan_y + 1e-12) << aspect;
    }
  }
}

}  // namespace
}  // namespace sinew
