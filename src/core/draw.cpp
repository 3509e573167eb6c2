#include "sinew/draw.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/gtc/quaternion.hpp>

namespace sinew {

void Bounds::add(const Vec3& p) {
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

void Bounds::add(const Bounds& b) {
  if (b.empty()) return;
  add(b.lo);
  add(b.hi);
}

double Bounds::radius() const { return empty() ? 0.0 : 0.5 * glm::length(hi - lo); }

Bounds ellipsoid_bounds(const Ellipsoid& e) {
  // The support of an ellipsoid R·diag(r)·unit sphere along axis i is |row i of R·diag(r)|.
  const glm::dmat3 m = glm::mat3_cast(e.rotation);  // columns are the rotated local axes
  Vec3 half;
  for (int i = 0; i < 3; ++i) {
    const Vec3 row(m[0][i] * e.radii.x, m[1][i] * e.radii.y, m[2][i] * e.radii.z);
    half[i] = glm::length(row);
  }
  return Bounds{e.center - half, e.center + half};
}

void build_draw_list(const Rig& rig, const State& state, const BodyTransform& body, DrawList& out) {
  out.muscles.resize(rig.muscle_count());
  out.bones.resize(rig.bone_count());
  out.joints.clear();
  out.tendons.resize(rig.tendon_count());
  out.bounds = Bounds{};
  for (int b = 0; b < rig.bone_count(); ++b) {
    out.bones[b] = {body.point(state.start[b]), body.point(state.end[b]), b};
    out.bounds.add(out.bones[b].a);
    out.bounds.add(out.bones[b].b);
    if (rig.bone_parent[b] >= 0) out.joints.push_back(out.bones[b].a);
  }
  for (int t = 0; t < rig.tendon_count(); ++t) {
    const TendonPoints p = tendon_attachments(rig, state, t);
    out.tendons[t] = {body.point(p.origin), body.point(p.insertion), t};
  }
  for (int m = 0; m < rig.muscle_count(); ++m) {
    DrawMuscle& d = out.muscles[m];
    d.shape = muscle_ellipsoid(rig, state, body, m);
    d.activation = state.activation[m];
    d.muscle = m;
    out.bounds.add(ellipsoid_bounds(d.shape));
  }
}

Vec3 OrbitCamera::eye() const {
  const double y = yaw * kDegToRad, p = pitch * kDegToRad;
  return target + distance * Vec3(std::sin(y) * std::cos(p), std::sin(p), std::cos(y) * std::cos(p));
}

OrbitCamera frame(const Bounds& bounds, double aspect, double yaw, double pitch, double fov_y) {
  OrbitCamera cam;
  cam.yaw = yaw;
  cam.pitch = pitch;
  cam.fov_y = fov_y;
  cam.target = bounds.empty() ? Vec3(0.0) : bounds.center();
  const double half_y = 0.5 * fov_y * kDegToRad;
  const double half_x = std::atan(std::tan(half_y) * aspect);
  const double r = std::max(bounds.radius(), 1e-6);
  cam.distance = r / std::sin(std::min(half_x, half_y));  // the sphere touches the narrower edge
  return cam;
}

}  // namespace sinew
