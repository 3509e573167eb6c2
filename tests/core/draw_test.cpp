#include "sinew/core/draw.hpp"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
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

// The ray through a point's projection (glm's perspective and lookAt, as the renderer draws)
// passes through the point.
TEST(Camera, RayThroughAProjectedPointMeetsIt) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    OrbitCamera cam;
    cam.target = Vec3(u(rng), u(rng) + 1, u(rng));
    cam.yaw = 180 * u(rng);
    cam.pitch = 80 * u(rng);
    cam.distance = 2 + u(rng);
    cam.fov_y = 40 + 20 * u(rng);
    const double aspect = 1.5 + u(rng);
    const glm::dmat4 vp = glm::perspective(cam.fov_y * kDegToRad, aspect, 0.01, 100.0) *
                          glm::lookAt(cam.eye(), cam.target, Vec3(0, 1, 0));
    const Vec3 p = cam.target + 0.5 * Vec3(u(rng), u(rng), u(rng));
    const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
    const OrbitCamera::Ray ray = cam.ray(clip.x / clip.w, clip.y / clip.w, aspect);
    EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
    const Vec3 to = p - ray.origin;
    EXPECT_NEAR(glm::length(to - glm::dot(to, ray.direction) * ray.direction), 0.0, 1e-9);
    EXPECT_GT(glm::dot(to, ray.direction), 0.0);
  }
}

TEST(Pick, RayMeetsAnEllipsoidWhereItsSurfaceIs) {
  Ellipsoid e;
  e.center = Vec3(1, 2, 3);
  e.rotation = glm::angleAxis(0.7, glm::normalize(Vec3(1, 2, 0.5)));
  e.radii = Vec3(0.5, 0.1, 0.2);
  // Along each axis of the ellipsoid, from outside: the hit is one radius short of the centre.
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 local(0.0);
    local[axis] = 1.0;
    const Vec3 dir = e.rotation * local;
    const OrbitCamera::Ray ray{e.center - 4.0 * dir, dir};
    const std::optional<double> s = intersect(ray, e);
    ASSERT_TRUE(s) << axis;
    EXPECT_NEAR(*s, 4.0 - e.radii[axis], 1e-12) << axis;
    EXPECT_FALSE(intersect({e.center + 4.0 * dir, dir}, e)) << axis;  // pointing away
  }
  // Just past the thinnest radius misses; just inside hits.
  const Vec3 side = e.rotation * Vec3(0, 1, 0), along = e.rotation * Vec3(0, 0, 1);
  EXPECT_FALSE(intersect({e.center + 1.001 * e.radii.y * side - 3.0 * along, along}, e));
  EXPECT_TRUE(intersect({e.center + 0.999 * e.radii.y * side - 3.0 * along, along}, e));
  EXPECT_EQ(intersect({e.center, along}, e), 0.0);  // from inside
}

TEST(Pick, TheNearestMuscleAlongTheRayIsPicked) {
  const auto rig = test::load_or_fail(test::models_dir() + "/arm.xml");
  ASSERT_TRUE(rig);
  State s = make_state(*rig);
  update(*rig, s, 0.0);
  DrawList list;
  build_draw_list(*rig, s, BodyTransform{}, list);
  // The arm faces +z: the biceps sits in front (+z) of the upper arm, the triceps behind.
  const int biceps = rig->muscle_index.find("biceps"), triceps = rig->muscle_index.find("triceps");
  const Vec3 mid = 0.5 * (s.start[0] + s.end[0]);
  EXPECT_EQ(pick_muscle(list, {mid + Vec3(0, 0, 5), Vec3(0, 0, -1)}), biceps);
  EXPECT_EQ(pick_muscle(list, {mid - Vec3(0, 0, 5), Vec3(0, 0, 1)}), triceps);
  EXPECT_EQ(pick_muscle(list, {mid + Vec3(5, 0, 5), Vec3(0, 0, -1)}), -1);
}

}  // namespace
}  // namespace sinew
