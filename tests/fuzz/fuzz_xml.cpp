// libFuzzer target: any bytes through the skeleton and clip readers, compile, and an update.
// Whatever the input, the readers must return a value or diagnostics, never crash or hang.
#include <cmath>
#include <cstdint>
#include <string_view>

#include "sinew/clip.hpp"
#include "sinew/solver.hpp"
#include "sinew/xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (text.find('\0') != std::string_view::npos) return 0;  // read_text_file rejects these
  sinew::Result<sinew::SkeletonDesc> desc = sinew::parse_skeleton_xml(text, "fuzz.xml");
  if (desc) {
    sinew::Result<std::shared_ptr<const sinew::Rig>> rig = sinew::compile(desc.value());
    if (rig) {
      const sinew::Rig& r = *rig.value();
      sinew::State s = sinew::make_state(r);
      for (std::size_t m = 0; m < s.command.size(); ++m) s.command[m] = (m * 37 % 11) / 10.0;
      sinew::update(r, s, 0.05);
      for (const sinew::Vec3& p : s.end) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) __builtin_trap();
      }
    }
  }
  sinew::Result<sinew::ClipDesc> clip = sinew::parse_clip_xml(text, "fuzz.xml");
  if (clip) (void)sinew::check_clip(clip.value());
  return 0;
}
