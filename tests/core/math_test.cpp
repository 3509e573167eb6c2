#include "sinew/core/math.hpp"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtx/rotate_vector.hpp>
#include <gtest/gtest.h>

namespace sinew {
namespace {

TEST(LawOfCosines, RightTriangle) {
  EXPECT_NEAR(angle_by_sides(3, 4, 5), kPi / 2, 1e-15);
  EXPECT_NEAR(side_by_angle(3, 4, kPi / 2), 5.0, 1e-15);
}

TEST(LawOfCosines, Equilateral) {
  EXPECT_NEAR(angle_by_sides(2, 2, 2), kPi / 3, 1e-15);
  EXPECT_NEAR(side_by_angle(2, 2, kPi / 3), 2.0, 1e-15);
}

TEST(LawOfCosines, StraightAndFoldedAreExact) {
  // Where acos(x) loses half its digits, the half-angle form stays exact.
  EXPECT_EQ(angle_by_sides(0.25, 0.5, 0.75), kPi);
  EXPECT_EQ(angle_by_sides(0.75, 0.25, 0.5), 0.0);
  EXPECT_NEAR(angle_by_sides(1, 1, side_by_angle(1, 1, 1e-7)), 1e-7, 1e-15);
}

TEST(LawOfCosines, ImpossibleSidesClampToTheNearestLimit) {
  EXPECT_EQ(angle_by_sides(1, 1, 2.5), kPi);  // longer than a + b: straight
  EXPECT_EQ(angle_by_sides(1, 3, 1), 0.0);    // shorter than |a - b|: folded
  EXPECT_FALSE(std::isnan(angle_by_sides(1, 1, 1e300)));
}

TEST(LawOfCosines, MatchesTheTextbookFormulaInsideTheRange) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> len(0.01, 2.0), ang(0.05, kPi - 0.05);
  for (int i = 0; i < 10000; ++i) {
    const double a = len(rng), b = len(rng), theta = ang(rng);
    const double c = std::sqrt(a * a + b * b - 2 * a * b * std::cos(theta));
    EXPECT_NEAR(side_by_angle(a, b, theta), c, 1e-13);
    EXPECT_NEAR(angle_by_sides(a, b, c), std::acos((a * a + b * b - c * c) / (2 * a * b)), 1e-9);
  }
}

TEST(Rodrigues, PaperFormulaMatchesGlm) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-3, 3), ang(-2 * kPi, 2 * kPi);
  for (int i = 0; i < 10000; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const Vec3 axis(u(rng), u(rng), u(rng));
    if (glm::length(axis) < 1e-3) continue;
    const double t = ang(rng);
    const Vec3 expected = glm::rotate(p, t, glm::normalize(axis));
    const Vec3 got = rotate_about_axis(p, axis, t);  // axis not normalised: the formula divides
    EXPECT_NEAR(got.x, expected.x, 1e-12);
    EXPECT_NEAR(got.y, expected.y, 1e-12);
    EXPECT_NEAR(got.z, expected.z, 1e-12);
    const Vec3 by_quat = axis_angle(glm::normalize(axis), t) * p;
    EXPECT_NEAR(glm::length(by_quat - expected), 0.0, 1e-12);
  }
}

TEST(Rodrigues, QuarterTurnsAreRightHanded) {
  const Vec3 y = rotate_about_axis(Vec3(1, 0, 0), Vec3(0, 0, 1), kPi / 2);
  EXPECT_NEAR(glm::length(y - Vec3(0, 1, 0)), 0.0, 1e-15);
  const Vec3 x = rotate_about_axis(Vec3(0, 0, 1), Vec3(0, 2, 0), kPi / 2);
  EXPECT_NEAR(glm::length(x - Vec3(1, 0, 0)), 0.0, 1e-15);
}

TEST(ShortestArc, MapsFromOntoTo) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 10000; ++i) {
    const Vec3 a = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
    const Vec3 b = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
    const Quat q = shortest_arc(a, b);
    EXPECT_NEAR(glm::length(q * a - b), 0.0, 1e-12);
    // Shortest: the rotation axis is perpendicular to both, so the angle is the angle between.
    EXPECT_NEAR(2 * std::acos(std::min(1.0, std::abs(q.w))), std::acos(glm::dot(a, b)), 1e-6);
  }
}

TEST(ShortestArc, AntiparallelAndParallel) {
  for (const Vec3 a : {Vec3(1, 0, 0), Vec3(0, -1, 0), glm::normalize(Vec3(1, 2, 3))}) {
    EXPECT_NEAR(glm::length(shortest_arc(a, -a) * a + a), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(shortest_arc(a, a) * a - a), 0.0, 1e-15);
  }
}

TEST(AnyPerpendicular, IsUnitAndPerpendicular) {
  for (const Vec3 v : {Vec3(1, 0, 0), Vec3(0, 0, 5), Vec3(1, 1, 1), Vec3(-2, 0.1, 0)}) {
    const Vec3 p = any_perpendicular(v);
    EXPECT_NEAR(glm::length(p), 1.0, 1e-15);
    EXPECT_NEAR(glm::dot(p, v), 0.0, 1e-15);
  }
}

}  // namespace
}  // namespace sinew
