// Scale: a world's setup and step cost at most n log n in bones (docs/physics.md, "Costs"). A
// 100,000-bone chain is added to a world and steps, with each solver, in bounded memory: the old
// bones x bones table of pairs that never collide alone took 10 GB.
#include <sys/resource.h>

#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "sinew/physics/world.hpp"
#include "solver_util.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

// kB: the process's peak resident set so far (Linux reports ru_maxrss in kB).
long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// (With self-collision too: its candidate pairs come from a sweep and prune, not bones x bones.)

// A chain of n bones, 1 cm each, along +x at a height (no tendons: rigid joints, so that the
// articulated solver's tree has the root's 6 degrees of freedom).
std::string chain_xml(int n) {
  std::ostringstream x;
  x << "<skeleton name=\"chain\" version=\"1\">\n";
  for (int b = 0; b < n; ++b) {
    x << "<bone id=\"b" << b << "\"";
    x << (b > 0 ? " parent=\"b" + std::to_string(b - 1) + "\"" : std::string(" start=\"0 0 0\""));
    x << " end=\"" << 0.01 * (b + 1) << " 0 0\" radius=\"0.004\"";
    x << "/>\n";
  }
  x << "</skeleton>\n";
  return x.str();
}

TEST(PhysicsScale, AHundredThousandBoneChainStepsInBoundedMemory) {
  constexpr int kBones = 100000;
  const std::shared_ptr<const Rig> rig = test::rig_from(chain_xml(kBones));
  ASSERT_EQ(rig->bone_count(), kBones);
  const long before = peak_rss_kb();
  for (const bool self_collision : {false, true}) {
    PhysicsSettings set = test::physics_settings();
    set.self_collision = self_collision;  // (its pairs by a broad phase too, not bones x bones)
    // One substep of one pass: the memory is the point here, and the step's cost stays a few
    // seconds under the sanitizers.
    set.substeps = set.iterations = set.min_iterations = 1;
    World w(set);
    CharacterDef def;
    def.body.translation = Vec3(0.0, 10.0, 0.0);  // clear of the ground
    ASSERT_TRUE(w.add_character(rig, def).ok());
    const Status s = w.step();
    ASSERT_TRUE(s.ok()) << s.errors()[0].message;
    // It fell for one step, as one piece.
    EXPECT_LT(w.bone_center(0, kBones - 1).y, 10.0);
    EXPECT_TRUE(std::isfinite(w.bone_center(0, kBones - 1).x));
  }
  // The growth of the peak: the world's bodies and driver take a few hundred bytes a bone; the
  // old n^2 table alone took 1e10 bytes.
  const long grown_kb = peak_rss_kb() - before;
  EXPECT_LT(grown_kb, 1024L * 1024L) << "peak RSS grew by " << grown_kb << " kB";
}

}  // namespace
}  // namespace sinew
