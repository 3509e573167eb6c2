// libFuzzer target: any text through the scene reader (its models and clips from the bundled
// files), then a few steps of the world with each solver. A scene that is accepted steps with
// every body finite, or stops with a runaway report that names a place; nothing non-finite is
// ever returned with success.
//
// The reader opens the files its model= and clip= attributes name, so an input may only name
// bundled files (read_text_file would read a device or a pipe until its 64 MiB cap, or wait on
// it): a pre-parse with the reader's own pugixml options skips any other input.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <pugixml.hpp>

#include "fuzz_check.hpp"
#include "sinew/io/scene.hpp"

#ifndef SINEW_FUZZ_MODELS
#error "SINEW_FUZZ_MODELS: the folder of the bundled models"
#endif

namespace {

using namespace sinew;

// Paths as the bundled scenes write them, from models/scenes, and one that is not there (the
// error for a file that cannot be opened, at the attribute that names it).
constexpr const char* kFiles[] = {
    "../human.xml", "../arm.xml", "../dog.xml", "../centipede.xml",
    "../clips/bicep_curl.xml", "../clips/dog_walk.xml", "../clips/kick.xml",
    "../clips/march.xml", "../clips/squat.xml", "../clips/wave.xml", "no_such_file.xml",
};

bool names_only_bundled_files(std::string_view text) {
  pugi::xml_document doc;
  if (!doc.load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_fragment,
                       pugi::encoding_utf8)) {
    return true;  // the reader stops at the same syntax error, before any file
  }
  bool ok = true;
  struct Walker : pugi::xml_tree_walker {
    bool* ok;
    bool for_each(pugi::xml_node& node) override {
      for (const pugi::xml_attribute a : node.attributes()) {
        if (std::strcmp(a.name(), "model") != 0 && std::strcmp(a.name(), "clip") != 0) continue;
        const std::string_view v = a.value();
        if (v.empty()) continue;
        if (std::none_of(std::begin(kFiles), std::end(kFiles), [&](const char* f) { return v == f; })) {
          *ok = false;
        }
      }
      return *ok;
    }
  } walker;
  walker.ok = &ok;
  doc.traverse(walker);
  return ok;
}

void check_world(const Scene& scene) {
  const World& w = scene.world;
  SINEW_FUZZ_CHECK(std::isfinite(w.time()));
  for (int c = 0; c < w.character_count(); ++c) {
    for (const BoneSegment& b : w.bones(c)) {
      SINEW_FUZZ_CHECK_MSG(fuzz::finite(b.start) && fuzz::finite(b.end), scene.character_id[c]);
    }
    const BodyTransform body = w.character_body(c);
    SINEW_FUZZ_CHECK(fuzz::finite(body.translation) && fuzz::unit(body.rotation));
    SINEW_FUZZ_CHECK(std::isfinite(body.scale) && body.scale > 0.0);
    const int bones = static_cast<int>(w.bones(c).size());
    for (int b = 0; b < bones; ++b) {
      SINEW_FUZZ_CHECK(fuzz::finite(w.bone_velocity(c, b)) && fuzz::finite(w.bone_angular_velocity(c, b)));
      SINEW_FUZZ_CHECK(fuzz::unit(w.bone_rotation(c, b)));
    }
    // The articulated solver's joints are exact by construction: every bone keeps its length.
    if (w.settings().solver == Solver::articulated) {
      const Rig& rig = w.skeleton(c).rig();
      const std::span<const BoneSegment> segs = w.bones(c);
      for (int b = 0; b < bones; ++b) {
        const double len = glm::length(segs[b].end - segs[b].start), rest = rig.bone_length[b] * body.scale;
        SINEW_FUZZ_CHECK_MSG(std::abs(len - rest) <= 1e-6 * rest + 1e-9 * glm::length(segs[b].start),
                             scene.character_id[c] + " " + rig.bone_id[b] + ": " + std::to_string(len) +
                                 " m against " + std::to_string(rest));
      }
    }
    const double tone = w.tone(c);
    SINEW_FUZZ_CHECK(tone >= 0.0 && tone <= 1.0);
  }
  for (int p = 0; p < w.projectile_count(); ++p) {
    const World::ProjectileView v = w.projectile(p);
    SINEW_FUZZ_CHECK_MSG(fuzz::finite(v.position) && fuzz::finite(v.velocity) &&
                             fuzz::finite(v.angular_velocity) && fuzz::unit(v.rotation),
                         scene.projectile_id[p]);
  }
}

// Bodies times passes a step: the fuzzer steps scenes up to this much work (an input that asks
// for 1000 substeps of 100 passes is read, and not stepped).
constexpr double kMaxWork = 20000.0;

void run(std::string_view text, Solver solver) {
  Result<std::unique_ptr<Scene>> r =
      parse_scene(text, "fuzz.xml", std::string(SINEW_FUZZ_MODELS) + "/scenes", 0.0, solver);
  if (!r) {
    fuzz::note_errors(r.errors());
    fuzz::check_errors(r.errors(), "");
    return;
  }
  Scene& scene = *r.value();
  check_world(scene);
  const PhysicsSettings& set = scene.world.settings();
  double bodies = scene.world.projectile_count();
  for (int c = 0; c < scene.world.character_count(); ++c) bodies += static_cast<double>(scene.world.bones(c).size());
  if (bodies * set.substeps * set.iterations > kMaxWork) {
    fuzz::note("read; not stepped: over the work bound");
    return;
  }
  for (int i = 1; i <= 3; ++i) {
    const Status st = advance_scene(scene, i * set.step);
    if (!st) {  // a runaway: reported, with a message, and the run stops there
      fuzz::note_errors(st.errors());
      for (const Diagnostic& d : st.errors()) SINEW_FUZZ_CHECK(!d.message.empty());
      return;
    }
    check_world(scene);
  }
  fuzz::note("read and stepped 3 times, finite");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  if (!fuzz::readable(text) || !names_only_bundled_files(text)) return 0;
  run(text, Solver::articulated);
  run(text, Solver::xpbd);
  return 0;
}
