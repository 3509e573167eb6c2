// libFuzzer target: any text through the skeleton reader, compile, updates and the crowd path.
// A skeleton the reader and compile() accept keeps every derived number finite: states from a
// few updates (check_state), muscle ellipsoids and world segments under a body transform, and
// the batch kernel's pose (float) near the double one.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "fuzz_check.hpp"
#include "sinew/core/batch.hpp"
#include "sinew/core/solver.hpp"
#include "sinew/io/xml.hpp"

namespace {

using namespace sinew;

// The batch kernel's one-character pose against the double path's state, for rigs small
// enough to be read in floats.
void check_batch(const Rig& rig, const State& s, double extent) {
  const BatchRig br = make_batch_rig(rig);
  const BatchStep step = make_batch_step(br, 0.0);  // activations given: the state's
  const int B = rig.bone_count(), M = rig.muscle_count();
  std::vector<float> act(M), end(3 * B), rot(4 * B), start(3 * B), center(3 * M), radius(M);
  for (int m = 0; m < M; ++m) act[m] = static_cast<float>(s.activation[m]);
  const OneInput in{{}, act, BodyTransform{}};
  const OnePose out{start, end, rot, center, {}, radius};
  batch_update_one(br, step, in, out);
  const double tol = 1e-3 * extent;
  for (int b = 0; b < B; ++b) {
    for (int c = 0; c < 3; ++c) {
      SINEW_FUZZ_CHECK(std::isfinite(end[3 * b + c]) && std::isfinite(start[3 * b + c]));
      SINEW_FUZZ_CHECK_MSG(std::abs(end[3 * b + c] - s.end[b][c]) <= tol,
                           rig.bone_id[b] + ": batch " + std::to_string(end[3 * b + c]) +
                               ", update " + std::to_string(s.end[b][c]));
    }
  }
  for (int m = 0; m < M; ++m) SINEW_FUZZ_CHECK(std::isfinite(radius[m]) && radius[m] >= 0.0f);
}

void exercise(const Rig& rig) {
  State s = make_state(rig);
  // Commands a fixed pattern over the muscles, then updates of several lengths (0 included).
  for (std::size_t m = 0; m < s.command.size(); ++m) s.command[m] = static_cast<double>(m * 37 % 11) / 10.0;
  for (double dt : {0.0, 1.0 / 60.0, 0.25, 10.0}) {
    update(rig, s, dt);
    fuzz::check_state(rig, s);
  }
  const BodyTransform body{Vec3{1.5, -2.0, 0.25}, glm::normalize(Quat{0.9, 0.1, -0.3, 0.2}), 1.7};
  std::vector<Ellipsoid> muscles(rig.muscle_count());
  muscle_ellipsoids(rig, s, body, muscles);
  for (const Ellipsoid& e : muscles) {
    SINEW_FUZZ_CHECK(fuzz::finite(e.center) && fuzz::finite(e.radii) && fuzz::unit(e.rotation));
    SINEW_FUZZ_CHECK(e.radii.x >= 0.0 && e.radii.y >= 0.0 && e.radii.z >= 0.0);
  }
  std::vector<BoneSegment> segments(rig.bone_count());
  bone_segments(rig, s, body, segments);
  double extent = 1.0;
  for (int b = 0; b < rig.bone_count(); ++b) {
    SINEW_FUZZ_CHECK(fuzz::finite(segments[b].start) && fuzz::finite(segments[b].end));
    extent = std::max({extent, glm::length(s.start[b]), glm::length(s.end[b])});
  }
  // Floats hold about 7 digits and 3e38: the crowd path is for models of ordinary size.
  if (extent < 1e6) check_batch(rig, s, extent);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  if (!fuzz::readable(text)) return 0;
  Diagnostics errors;
  std::optional<SkeletonDesc> desc = read_skeleton_xml(text, "fuzz.xml", errors);
  fuzz::check_errors(errors, "fuzz.xml");
  if (desc) {
    // Compiled even after reading errors, as validate does, to reach the broken-element paths.
    Result<std::shared_ptr<const Rig>> rig = compile(*desc);
    if (rig) {
      if (errors.empty()) exercise(*rig.value());
    } else {
      fuzz::check_errors(rig.errors(), "fuzz.xml");
    }
  }
  // The one-parse path of validate and info.
  Result<CheckedXml> checked = check_xml(text, "fuzz.xml");
  if (!checked) fuzz::check_errors(checked.errors(), "fuzz.xml");
  return 0;
}
