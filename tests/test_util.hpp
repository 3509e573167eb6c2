// Helpers shared by the tests: inline rigs and the bundled models.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sinew/core/clip.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/solver.hpp"
#include "sinew/io/xml.hpp"

namespace sinew::test {

// Compiles XML text or fails the test with the diagnostics.
inline std::shared_ptr<const Rig> rig_from(const std::string& xml) {
  Result<std::shared_ptr<const Rig>> rig = compile_skeleton_xml(xml, "test.xml");
  if (!rig) {
    ADD_FAILURE() << format(rig.errors().front());
    return nullptr;
  }
  return rig.value();
}

// All diagnostics of parsing and compiling XML text (empty when it is valid).
inline Diagnostics errors_of(const std::string& xml) {
  Result<std::shared_ptr<const Rig>> rig = compile_skeleton_xml(xml, "test.xml");
  return rig ? Diagnostics{} : rig.errors();
}

// Joints of two and three degrees of freedom: a 3-dof shoulder at a bent rest pose (bend,
// swing, twist, cone), an elbow whose forearm twists, a 2-dof wrist at a straight joint (two
// bends, axes given) and a neck that only twists.
inline const char* kBallXml = R"(<skeleton name="ball" version="1">
  <bone id="chest" start="0 1.2 0" end="0 1.4 0"/>
  <bone id="clavicle" parent="chest" end="0.2 1.4 0"/>
  <bone id="arm" parent="clavicle" end="0.2 1.1 0"/>
  <bone id="fore" parent="arm" end="0.2 0.9 0.15"/>
  <bone id="hand" parent="fore" end="0.2 0.84 0.195"/>
  <bone id="thumb" parent="hand" end="0.23 0.82 0.21"/>
  <bone id="neck" parent="chest" end="0 1.5 0.01"/>
  <tendon id="abduction" start="clavicle" end="arm" min_angle="20" max_angle="180" cone="110"/>
  <tendon id="flexion" start="clavicle" end="arm" kind="swing" axis="1 0 0" min_angle="-50" max_angle="170"/>
  <tendon id="rotation" start="clavicle" end="arm" kind="twist" min_angle="-80" max_angle="70"/>
  <tendon id="elbow" start="arm" end="fore" min_angle="30" origin="0.2" insertion="0.3"/>
  <tendon id="pronation" start="arm" end="fore" kind="twist" min_angle="-85" max_angle="80"/>
  <tendon id="wrist_flex" start="fore" end="hand" axis="1 0 0" min_angle="100"/>
  <tendon id="wrist_dev" start="fore" end="hand" axis="0 0.6 0.8" min_angle="140" cone="60"/>
  <tendon id="neck_turn" start="chest" end="neck" kind="twist" min_angle="-75" max_angle="75"/>
  <muscle id="adductor" bone="clavicle" tendon="abduction"/>
  <muscle id="deltoid" bone="arm" tendon="abduction" action="extend"/>
  <muscle id="front" bone="arm" tendon="flexion" activation_time="0.05"/>
  <muscle id="back" bone="arm" tendon="flexion" action="extend"/>
  <muscle id="inward" bone="arm" tendon="rotation"/>
  <muscle id="outward" bone="arm" tendon="rotation" action="extend"/>
  <muscle id="biceps" bone="arm" tendon="elbow"/>
  <muscle id="triceps" bone="arm" tendon="elbow" action="extend"/>
  <muscle id="pronator" bone="fore" tendon="pronation"/>
  <muscle id="supinator" bone="fore" tendon="pronation" action="extend"/>
  <muscle id="wrist_flexor" bone="fore" tendon="wrist_flex"/>
  <muscle id="wrist_extensor" bone="fore" tendon="wrist_flex" action="extend"/>
  <muscle id="radial" bone="hand" tendon="wrist_dev"/>
  <muscle id="ulnar" bone="hand" tendon="wrist_dev" action="extend"/>
  <muscle id="turn_left" bone="neck" tendon="neck_turn"/>
  <muscle id="turn_right" bone="neck" tendon="neck_turn" action="extend"/>
</skeleton>)";

// Poses a state from activations directly (no activation dynamics): tendons, then bones.
inline void set_activations(const Rig& rig, State& s, const std::vector<double>& a) {
  s.activation = a;
  solve_tendons(rig, s);
  update_bones(rig, s);
}

// Random activations in [0, 1]: 15% exactly 0 and 15% exactly 1, to reach the limits, straight
// and folded; the rest uniform.
inline std::vector<double> random_activations(const Rig& rig, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> a(rig.muscle_count());
  for (double& x : a) {
    const double r = u(rng);
    x = r < 0.15 ? 0.0 : r < 0.3 ? 1.0 : u(rng);
  }
  return a;
}

inline std::string models_dir() { return SINEW_MODELS_DIR; }

// A fresh, empty folder under the test's temporary directory, removed with everything in it.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) : path(std::filesystem::path(::testing::TempDir()) / name) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // Writes text to the file name in it; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // How many files and folders it holds.
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(path), {}));
  }
};

// Every bundled skeleton (models/*.xml).
inline std::vector<std::string> bundled_models() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(models_dir())) {
    if (e.path().extension() == ".xml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every bundled clip (models/clips/*.xml).
inline std::vector<std::string> bundled_clips() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(models_dir() + "/clips")) {
    if (e.path().extension() == ".xml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline std::shared_ptr<const Rig> load_or_fail(const std::string& path) {
  Result<std::shared_ptr<const Rig>> rig = load_rig(path);
  if (!rig) {
    ADD_FAILURE() << format(rig.errors().front());
    return nullptr;
  }
  return rig.value();
}

// The paper's arm: upper arm hanging straight down, forearm in line, elbow hinge about -x.
inline const char* kArmXml = R"(<skeleton name="arm" version="1">
  <bone id="upper" start="0 1.5 0" end="0 1.2 0"/>
  <bone id="fore" parent="upper" end="0 0.9 0"/>
  <tendon id="elbow" start="upper" end="fore" axis="-1 0 0" min_angle="30" max_angle="180"/>
  <muscle id="biceps" bone="upper" tendon="elbow" radius="0.04"/>
  <muscle id="triceps" bone="upper" tendon="elbow" action="extend"/>
</skeleton>)";

// A bent three-bone chain with two hinges and a branch, to exercise carried axes.
inline const char* kChainXml = R"(<skeleton name="chain" version="1">
  <bone id="a" start="0 0 0" end="0 1 0"/>
  <bone id="b" parent="a" end="0.6 1.8 0"/>
  <bone id="c" parent="b" end="0.6 2.6 0.5"/>
  <bone id="d" parent="b" end="1.4 1.8 0"/>
  <tendon id="ab" start="a" end="b" min_angle="20" max_angle="180"/>
  <tendon id="bc" start="b" end="c" min_angle="5" max_angle="175"/>
  <tendon id="bd" start="b" end="d" min_angle="10" max_angle="170" origin="0.2" insertion="0.9"/>
  <muscle id="ab_f" bone="a" tendon="ab"/>
  <muscle id="ab_e" bone="b" tendon="ab" action="extend"/>
  <muscle id="bc_f" bone="b" tendon="bc" activation_time="0.1" deactivation_time="0.3"/>
  <muscle id="bc_e" bone="c" tendon="bc" action="extend"/>
  <muscle id="bd_f" bone="d" tendon="bd" bulge="2"/>
</skeleton>)";

}  // namespace sinew::test
