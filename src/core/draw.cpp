#include "sinew/core/draw.hpp"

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

OrbitCamera::Ray OrbitCamera::ray(double x, double y, double aspect) const {
  const Vec3 from = eye();
  const Vec3 forward = glm::normalize(target - from);
  const Vec3 right = glm::normalize(glm::cross(forward, Vec3(0, 1, 0)));
  const Vec3 up = glm::cross(right, forward);
  const double t = std::tan(0.5 * fov_y * kDegToRad);
  return {from, glm::normalize(forward + (x * t * aspect) * right + (y * t) * up)};
}

std::optional<double> intersect(const OrbitCamera::Ray& ray, const Ellipsoid& e) {
  // In the ellipsoid's frame, scaled to a unit sphere: |o + s d|^2 = 1.
  const Quat inv = glm::conjugate(e.rotation);
  const Vec3 o = (inv * (ray.origin - e.center)) / e.radii;
  const Vec3 d = (inv * ray.direction) / e.radii;
  const double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - 1.0;
  if (c <= 0) return 0.0;  // inside
  const double disc = b * b - a * c;
  if (disc < 0 || b >= 0 || a == 0) return std::nullopt;  // misses, or points away
  // The nearer root, in the form that does not cancel: (-b - sqrt(disc)) / a = c / (-b + sqrt(disc)).
  return c / (-b + std::sqrt(disc));
}

int pick_muscle(const DrawList& list, const OrbitCamera::Ray& ray) {
  int best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (const DrawMuscle& m : list.muscles) {
    const std::optional<double> s = intersect(ray, m.shape);
    if (s && *s < nearest) nearest = *s, best = m.muscle;
  }
  return best;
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
