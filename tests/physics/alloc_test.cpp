// A step allocates nothing once the world is built (after its first steps have sized the
// contact list): counted by replacing the global operator new, in a test binary of its own.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "sinew/physics/world.hpp"
#include "solver_util.hpp"
#include "test_util.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// malloc and free behind new and delete, consistently (gcc cannot see that they pair).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting) ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (g_counting) ++g_allocations;
  const std::size_t align = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(align, (n + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace sinew {
namespace {

TEST(PhysicsAllocation, StepsAllocateNothing) {
  World w{test::physics_settings()};
  w.add_box({Vec3(0, 0.5, 1.0), Quat(1, 0, 0, 0), Vec3(1, 0.5, 0.2), 0.8});
  CharacterDef def;
  def.tone = 0.5;
  def.body.translation = Vec3(0, 0.03, 0);
  def.velocity = Vec3(0, 0, 1);
  const int c = w.add_character(test::load_or_fail(test::models_dir() + "/human.xml"), def).value();
  BodyDef ball;
  ball.position = Vec3(0, 1.3, -1);
  ball.velocity = Vec3(0, 0, 5);
  ASSERT_TRUE(w.add_body(ball).ok());
  ASSERT_TRUE(w.skeleton(c).contract("biceps_l", 1.0).ok());
  for (int k = 0; k < 240; ++k) ASSERT_TRUE(w.step().ok());  // the contact list finds its size
  g_allocations = 0;
  g_counting = true;
  bool ok = true;
  for (int k = 0; k < 240; ++k) {
    ok = ok && w.step().ok();
    if (k == 100) w.set_mode(c, Mode::kinematic);
    if (k == 140) w.set_mode(c, Mode::physics);
  }
  g_counting = false;
  EXPECT_TRUE(ok);
  EXPECT_EQ(g_allocations.load(), 0);
}

// A body lying across another (with the articulated solver, the pair's contacts run through the
// lower one's articulation), kept awake. Both hold their pose loosely (tone 0.3), so that the pair
// comes to rest within about 7 s; limp, the lower one's head and the upper one's arms creep on
// against the joints' damping at 5-15 mm/s for many seconds, reaching new contacts.
TEST(PhysicsAllocation, StepsOfTwoCharactersTouchingAllocateNothing) {
  PhysicsSettings set = test::physics_settings();
  set.sleep_speed = 0.0;
  World w{set};
  const auto human = test::load_or_fail(test::models_dir() + "/human.xml");
  CharacterDef lower;
  lower.tone = 0.3;
  lower.body.translation = Vec3(0, 0.3, 0);
  lower.body.rotation = Quat(std::sqrt(0.5), std::sqrt(0.5), 0, 0);  // lying along z, face down
  ASSERT_TRUE(w.add_character(human, lower).ok());
  CharacterDef upper = lower;  // along x, across the lower one's back
  upper.body.translation = Vec3(-1.0, 0.7, 1.2);
  upper.body.rotation = glm::angleAxis(kPi / 2, Vec3(0, 1, 0)) * lower.body.rotation;
  ASSERT_TRUE(w.add_character(human, upper).ok());
  // The lists find their sizes once the pair has settled.
  for (int k = 0; k < 240 * 8; ++k) ASSERT_TRUE(w.step().ok());
  g_allocations = 0;
  g_counting = true;
  bool ok = true;
  for (int k = 0; k < 240; ++k) ok = ok && w.step().ok();
  g_counting = false;
  EXPECT_TRUE(ok);
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(w.bone_center(1, 0).y, 0.3);  // the upper one's pelvis on the lower one's back
}

}  // namespace
}  // namespace sinew
