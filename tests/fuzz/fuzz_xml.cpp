// libFuzzer target: any bytes through the skeleton and clip readers, compile, and an update.
// Whatever the input, the readers must return a value or diagnostics, never crash or hang.
#include <cmath>
#include <cstdint>
#include <string_view>

#include "sinew/core/clip.hpp"
#include "sinew/core/solver.hpp"
#include "sinew/io/xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (text.find('\0') != std::string_view::npos) return 0;  // read_text_file rejects these
  sinew::Diagnostics errors;
  std::optional<sinew::SkeletonDesc> desc = sinew::read_skeleton_xml(text, "fuzz.xml", errors);
  if (desc) {
    // Compiled even after reading errors, as validate does, to reach the broken-element paths.
    sinew::Result<std::shared_ptr<const sinew::Rig>> rig = sinew::compile(*desc);
    if (rig) {
      const sinew::Rig& r = *rig.value();
      sinew::State s = sinew::make_state(r);
      for (std::size_t m = 0; m < s.command.size(); ++m) s.command[m] = (m * 37 % 11) / 10.0;
      sinew::update(r, s, 0.05);
      for (const sinew::Vec3& p : s.end) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) __builtin_trap();
      }
      std::vector<sinew::Ellipsoid> muscles(r.muscle_count());
      sinew::muscle_ellipsoids(r, s, sinew::BodyTransform{}, muscles);
      for (const sinew::Ellipsoid& e : muscles) {
        if (!std::isfinite(e.radii.y) || !std::isfinite(e.rotation.w) || !std::isfinite(e.center.x)) __builtin_trap();
      }
    }
  }
  // The one-parse path of validate and info, with and without a rig to bind clips to.
  sinew::Result<sinew::CheckedXml> checked = sinew::check_xml(text, "fuzz.xml");
  if (checked && checked->rig) {
    static const std::string kClip =
        "<animation name=\"c\"><track muscle=\"m\"><key time=\"0\" value=\"1\"/></track></animation>";
    (void)sinew::check_xml(kClip, "clip.xml", checked->rig.get());
  }
  // A clip alone, read and checked (check_xml above reads and checks it too, in the same parse).
  (void)sinew::parse_clip_xml(text, "fuzz.xml");
  return 0;
}
