// libFuzzer target: any text through the clip reader, alone and bound to the bundled arm, human
// and dog rigs. A clip that is accepted samples to commands in [0, 1] at every time (before,
// inside and after its keys, looped or not), and a skeleton playing it keeps a valid state.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "fuzz_check.hpp"
#include "sinew/core/clip.hpp"
#include "sinew/core/skeleton.hpp"
#include "sinew/io/xml.hpp"

#ifndef SINEW_FUZZ_MODELS
#error "SINEW_FUZZ_MODELS: the folder of the bundled models"
#endif

namespace {

using namespace sinew;

const std::vector<std::shared_ptr<const Rig>>& rigs() {
  static const std::vector<std::shared_ptr<const Rig>> all = [] {
    std::vector<std::shared_ptr<const Rig>> r;
    for (const char* name : {"arm.xml", "human.xml", "dog.xml"}) {
      Result<std::shared_ptr<const Rig>> rig = load_rig(std::string(SINEW_FUZZ_MODELS) + "/" + name);
      if (!rig) fuzz::fail("a bundled model does not load", __FILE__, __LINE__, format(rig.errors().front()));
      r.push_back(rig.value());
    }
    return r;
  }();
  return all;
}

void check_clip_play(const Rig& rig, const std::shared_ptr<const Clip>& clip) {
  SINEW_FUZZ_CHECK(std::isfinite(clip->duration) && clip->duration >= 0.0);
  std::vector<double> commands(rig.muscle_count(), 0.5);
  const double d = clip->duration;
  for (double t : {0.0, 1e-9, 0.5 * d, d, d + 0.25, 3.7 * d + 0.1, 1e9}) {
    const double local = clip_time(*clip, t);
    SINEW_FUZZ_CHECK(std::isfinite(local) && local >= 0.0);
    if (clip->loop) SINEW_FUZZ_CHECK(local <= d);
    sample_clip(*clip, t, commands);
    for (double c : commands) SINEW_FUZZ_CHECK_MSG(c >= 0.0 && c <= 1.0, std::to_string(c));
  }
}

void play(const std::shared_ptr<const Rig>& rig, const std::shared_ptr<const Clip>& clip) {
  check_clip_play(*rig, clip);
  Skeleton skeleton(rig);
  const Status st = skeleton.play(clip);
  SINEW_FUZZ_CHECK_MSG(st.ok(), format(st.errors().front()));
  for (double dt : {0.0, 1.0 / 60.0, 0.3, 5.0}) {
    skeleton.update(dt);
    fuzz::check_state(*rig, skeleton.state());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  if (!fuzz::readable(text)) return 0;
  Result<ClipDesc> desc = parse_clip_xml(text, "fuzz.xml");
  if (!desc) {
    fuzz::check_errors(desc.errors(), "fuzz.xml");
    return 0;
  }
  fuzz::check_errors(check_clip(desc.value()), "fuzz.xml");
  for (const std::shared_ptr<const Rig>& rig : rigs()) {
    Result<std::shared_ptr<const Clip>> clip = compile_clip(desc.value(), *rig);
    if (clip) {
      play(rig, clip.value());
    } else {
      fuzz::check_errors(clip.errors(), "fuzz.xml");
    }
    // The one-parse path validate takes with a model given.
    Result<CheckedXml> checked = check_xml(text, "fuzz.xml", rig.get());
    if (!checked) fuzz::check_errors(checked.errors(), "fuzz.xml");
  }
  return 0;
}
