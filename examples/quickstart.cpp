// The README's example: load the bundled arm, contract the biceps, play a clip on the human.
#include <cstdio>

#include "sinew/core/skeleton.hpp"
#include "sinew/io/xml.hpp"

int main(int argc, char** argv) {
  const std::string models = argc > 1 ? argv[1] : "models";

  sinew::Result<sinew::Skeleton> arm = sinew::load_skeleton(models + "/arm.xml");
  if (!arm) {
    for (const sinew::Diagnostic& d : arm.errors()) std::fprintf(stderr, "%s\n", sinew::format(d).c_str());
    return 2;
  }
  (void)arm->contract("biceps", 1.0);  // fully contracted: the elbow goes to its flexion limit
  arm->update(1.0 / 60);
  std::printf("elbow at %.1f degrees, forearm ends at (%.3f, %.3f, %.3f)\n",
              arm->joint_angle(0) * sinew::kRadToDeg, arm->bones()[1].end.x, arm->bones()[1].end.y,
              arm->bones()[1].end.z);

  sinew::Result<sinew::Skeleton> human = sinew::load_skeleton(models + "/human.xml");
  if (!human) return 2;
  auto wave = sinew::load_clip(models + "/clips/wave.xml", human->rig());
  if (!wave) return 2;
  (void)human->play(wave.value());
  for (int frame = 0; frame < 60; ++frame) human->update(1.0 / 60);  // one second at 60 Hz
  const int hand = human->rig().bone_index.find("hand_l");
  std::printf("after 1 s of '%s' the left hand is at height %.2f m\n", wave.value()->name.c_str(),
              human->bones()[hand].end.y);
  return 0;
}
