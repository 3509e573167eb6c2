// The README's example: contract the arm's biceps, then play the wave clip on the human.
// Run from the repository's root, or give the models folder as the argument.
#include <cstdio>
#include <string>

#include "sinew/io.hpp"  // the XML readers, and through sinew/core.hpp the Skeleton

int main(int argc, char** argv) {
  const std::string models = argc > 1 ? argv[1] : "models";

  sinew::Result<sinew::Skeleton> arm = sinew::load_skeleton(models + "/arm.xml");
  if (!arm) {  // every error in the file, each as FILE:LINE:COL: error: MESSAGE
    for (const sinew::Diagnostic& d : arm.errors()) std::fprintf(stderr, "%s\n", sinew::format(d).c_str());
    return 2;
  }
  if (!arm->contract("biceps", 1.0)) return 2;  // by ID; an unknown ID or a bad value is refused
  arm->update(1.0 / 60);  // the paper's order: activations, tendons, bones, muscles
  std::printf("elbow at %.1f degrees, the biceps bulging to a radius of %.3f m\n",
              arm->joint_angle(0) * sinew::kRadToDeg, arm->muscles()[0].radii.y);

  sinew::Result<sinew::Skeleton> human = sinew::load_skeleton(models + "/human.xml");
  if (!human) return 2;
  auto wave = sinew::load_clip(models + "/clips/wave.xml", human->rig());  // bound to this rig
  if (!wave || !human->play(wave.value())) return 2;
  for (int frame = 0; frame < 60; ++frame) human->update(1.0 / 60);  // one second at 60 Hz
  const int hand = human->rig().bone_index.find("hand_l");  // a name to an index, once
  std::printf("after 1 s of '%s' the left hand is at height %.2f m\n", wave.value()->name.c_str(),
              human->bones()[hand].end.y);
  return 0;
}
