// libFuzzer target: any text through the viewer's script reader (parse_script), then the
// script run on a session of the bundled arm playing a curl (data/arm_curl.xml), as `sinew view
// --script` runs it (the window's own steps, click and throw, through the same camera arithmetic). Whatever an
// accepted script does, the session keeps a valid state and a finite picture; a recording it
// saves is a valid clip of the rig. Nothing is written: save checks the take instead.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_check.hpp"
#include "session.hpp"
#include "sinew/core/clip.hpp"
#include "sinew/core/draw.hpp"
#include "sinew/io/xml.hpp"
#include "sinew/io/xml_write.hpp"

#ifndef SINEW_FUZZ_MODELS
#error "SINEW_FUZZ_MODELS: the folder of the bundled models"
#endif

namespace {

using namespace sinew;
using viewer::ScriptStep;
using viewer::Session;

constexpr double kFrame = 1.0 / 60.0;  // s a viewer frame
constexpr int kMaxFrames = 40;         // frames an input steps, in all (gaps are shortened)
constexpr double kWidth = 1280, kHeight = 720;

void check_session(const Session& s) {
  SINEW_FUZZ_CHECK(std::isfinite(s.time()));
  fuzz::check_state(s.rig(), s.skeleton().state());
  const DrawList& list = s.draw_list();
  for (const DrawMuscle& m : list.muscles) {
    SINEW_FUZZ_CHECK(fuzz::finite(m.shape.center) && fuzz::finite(m.shape.radii) && fuzz::unit(m.shape.rotation));
    SINEW_FUZZ_CHECK(m.activation >= 0.0 && m.activation <= 1.0);
  }
  for (const DrawSegment& b : list.bones) SINEW_FUZZ_CHECK(fuzz::finite(b.a) && fuzz::finite(b.b));
  for (const DrawSegment& t : list.tendons) SINEW_FUZZ_CHECK(fuzz::finite(t.a) && fuzz::finite(t.b));
  for (const Vec3& j : list.joints) SINEW_FUZZ_CHECK(fuzz::finite(j));
  SINEW_FUZZ_CHECK(list.bounds.empty() || (fuzz::finite(list.bounds.lo) && fuzz::finite(list.bounds.hi)));
  SINEW_FUZZ_CHECK(s.selected >= -1 && s.selected < s.rig().muscle_count());
  SINEW_FUZZ_CHECK(s.speed > 0.0 && std::isfinite(s.speed));
  if (const World* w = s.world()) {
    for (int c = 0; c < w->character_count(); ++c) {
      for (const BoneSegment& b : w->bones(c)) SINEW_FUZZ_CHECK(fuzz::finite(b.start) && fuzz::finite(b.end));
    }
    for (int p = 0; p < w->projectile_count(); ++p) {
      const World::ProjectileView v = w->projectile(p);
      SINEW_FUZZ_CHECK(fuzz::finite(v.position) && fuzz::finite(v.velocity));
    }
  }
}

// The ray through window pixel (x, y), as the viewer makes it for a 1280 x 720 window.
OrbitCamera::Ray pixel_ray(const Session& s, double x, double y) {
  const double aspect = kWidth / kHeight;
  const OrbitCamera camera = frame(s.draw_list().bounds, aspect);
  return camera.ray(2 * x / kWidth - 1, 1 - 2 * y / kHeight, aspect);
}

// Runs one step; false when the viewer would stop there (quit, or a step that fails).
bool run_step(Session& s, const ScriptStep& st) {
  using Action = ScriptStep::Action;
  switch (st.action) {
    case Action::click: s.selected = pick_muscle(s.draw_list(), pixel_ray(s, st.x, st.y)); return true;
    case Action::throw_ball: {
      const Status r = s.throw_ball(pixel_ray(s, st.x, st.y));
      if (!r) SINEW_FUZZ_CHECK(!r.errors().front().message.empty());
      return r.ok();
    }
    case Action::screenshot: return true;
    case Action::quit: return false;
    case Action::save: {  // what save_recording would write: a clip that reads back and binds
      if (!s.recorder.active()) return false;  // "nothing is being recorded": the viewer stops
      const ClipDesc take = s.recorder.take(s.rig(), "recording");
      const std::string xml = write_clip_xml(take);
      Result<ClipDesc> back = parse_clip_xml(xml, "take.xml");
      SINEW_FUZZ_CHECK_MSG(back.ok(), format(back.errors().front()) + "\n" + xml);
      Result<std::shared_ptr<const Clip>> clip = compile_clip(back.value(), s.rig());
      SINEW_FUZZ_CHECK_MSG(clip.ok(), format(clip.errors().front()) + "\n" + xml);
      s.recorder.stop();
      return true;
    }
    default: break;
  }
  const Status r = s.apply(st);
  if (!r) {  // an unknown muscle: reported at the step
    const Diagnostic& d = r.errors().front();
    SINEW_FUZZ_CHECK_MSG(!d.message.empty() && d.loc.line == st.loc.line && d.loc.line >= 1, format(d));
  }
  return r.ok();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  if (!fuzz::readable(text)) return 0;
  Result<std::vector<ScriptStep>> steps = viewer::parse_script(text, "fuzz.txt");
  if (!steps) {
    fuzz::check_errors(steps.errors(), "fuzz.txt");
    return 0;
  }
  const std::vector<ScriptStep>& list = steps.value();
  for (std::size_t i = 1; i < list.size(); ++i) SINEW_FUZZ_CHECK(list[i - 1].frame <= list[i].frame);
  Result<std::unique_ptr<Session>> opened =
      Session::open(std::string(SINEW_FUZZ_MODELS) + "/arm.xml", SINEW_FUZZ_DATA "/arm_curl.xml");
  SINEW_FUZZ_CHECK(opened.ok());
  Session& s = *opened.value();
  long long frame = 0;
  int budget = kMaxFrames;
  for (const ScriptStep& st : list) {
    SINEW_FUZZ_CHECK(st.frame >= 0);
    for (long long n = std::min<long long>(st.frame - frame, budget); n > 0; --n, --budget) {
      s.step(kFrame);
      check_session(s);
    }
    frame = st.frame;
    if (!run_step(s, st)) break;
    check_session(s);
  }
  return 0;
}
