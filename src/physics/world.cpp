// The world's API and its step: the stages in order, each in its own file (world_impl.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "sinew/core/limits.hpp"

#include "body_math.hpp"
#include "narrow_phase.hpp"
#include "world_impl.hpp"

namespace sinew {
namespace {

// Within the world's reach (sinew/core/limits.hpp): each coordinate in +-kMaxPosition, not NaN.
bool within_reach(const Vec3& x) {
  const limits::Range reach{-limits::kMaxPosition, limits::kMaxPosition};
  return reach.contains(x.x) && reach.contains(x.y) && reach.contains(x.z);
}

}  // namespace

World::Impl::Impl(const PhysicsSettings& settings) : settings_(settings) {
  SINEW_ASSERT(settings.step > 0.0 && settings.substeps >= 1 && settings.iterations >= 1);
}

World::World(const PhysicsSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const PhysicsSettings& World::settings() const { return impl_->settings_; }

int World::add_plane(const PlaneShape& p) {
  impl_->planes_.push_back(p);
  return static_cast<int>(impl_->planes_.size()) - 1;
}
int World::add_box(const BoxShape& b) {
  impl_->boxes_.push_back(b);
  return static_cast<int>(impl_->boxes_.size()) - 1;
}
int World::add_sphere(const SphereShape& s) {
  impl_->spheres_.push_back(s);
  return static_cast<int>(impl_->spheres_.size()) - 1;
}
Result<int> World::add_body(const BodyDef& def) { return impl_->add_body(def); }
Result<int> World::add_character(std::shared_ptr<const Rig> rig, const CharacterDef& def) {
  return impl_->add_character(std::move(rig), def);
}

Skeleton& World::skeleton(int c) { return *impl_->chars_.at(c).driver; }
const Skeleton& World::skeleton(int c) const { return *impl_->chars_.at(c).driver; }
void World::reset_pose(int c) { impl_->reset_pose(c); }
void World::set_mode(int c, Mode mode) { impl_->set_mode(c, mode); }
Mode World::mode(int c) const { return impl_->chars_.at(c).mode; }
bool World::asleep(int c) const { return impl_->chars_.at(c).asleep; }
Status World::set_tone(int c, double value, double seconds) { return impl_->set_tone(c, value, seconds); }
double World::tone(int c) const { return impl_->chars_.at(c).tone; }
Status World::set_chain_weight(int c, int bone, double weight) {
  return impl_->set_chain_weight(c, bone, weight);
}
Status World::apply_impulse(int c, int bone, const Vec3& point, const Vec3& impulse) {
  return impl_->apply_impulse(c, bone, point, impulse);
}

Result<glm::dmat3> World::point_inverse_mass(int c, int bone, const Vec3& point) {
  return impl_->point_inverse_mass(c, bone, point);
}
Result<double> World::effective_mass(int c, int bone, const Vec3& point, const Vec3& direction) {
  const std::optional<Vec3> d = safe_normalize(direction);
  if (!d) return Diagnostic{"", {}, "an effective mass needs a finite, non-zero direction"};
  Result<glm::dmat3> k = point_inverse_mass(c, bone, point);
  if (!k) return k.errors();
  const double inv = glm::dot(*d, k.value() * *d);
  return inv > 0.0 ? 1.0 / inv : std::numeric_limits<double>::infinity();
}

Status World::step() {
  // The stages of docs/physics.md, "A step, stage by stage".
  Impl& w = *impl_;
  const double dt = w.settings_.step;
  w.drive_characters(dt);  // tone, clips, targets, the muscles' strengths
  w.runaway_body_ = -1;
  w.choose_passes(dt);     // xpbd: each group's passes
  w.begin_islands();
  w.stepping_ = true;
  w.collect_planes();
  w.reach_boxes(dt);       // broad phase: the articulated characters' boxes
  w.step_articulated(dt);  // each articulated character: its contacts, then its step
  w.substeps(dt);          // xpbd: bodies, projectiles and animated bones
  w.stepping_ = false;
  ++w.steps_;
  w.count_stillness(dt);   // islands and sleep
  w.fall_asleep();
  for (int c = 0; c < w.character_count(); ++c) w.write_outputs(c);
  return w.runaway_status();
}

double World::time() const { return impl_->time(); }
int World::character_count() const { return impl_->character_count(); }
int World::projectile_count() const { return static_cast<int>(impl_->proj_.size()); }

const State& World::character_state(int c) const { return impl_->chars_.at(c).state; }
BodyTransform World::character_body(int c) const {
  BodyTransform b;
  b.scale = impl_->chars_.at(c).driver->body_transform().scale;
  return b;
}
std::span<const BoneSegment> World::bones(int c) const { return impl_->chars_.at(c).segments; }
double World::bone_radius(int c, int bone) const { return impl_->b_.radius[impl_->chars_.at(c).first + bone]; }
double World::bone_mass(int c, int bone) const { return impl_->b_.mass[impl_->chars_.at(c).first + bone]; }
Vec3 World::bone_velocity(int c, int bone) const { return impl_->b_.v[impl_->chars_.at(c).first + bone]; }
Vec3 World::bone_angular_velocity(int c, int bone) const {
  return impl_->b_.w[impl_->chars_.at(c).first + bone];
}
Vec3 World::bone_center(int c, int bone) const { return impl_->b_.x[impl_->chars_.at(c).first + bone]; }
Quat World::bone_rotation(int c, int bone) const { return impl_->chars_.at(c).state.rotation.at(bone); }

World::ProjectileView World::projectile(int index) const {
  const Impl& w = *impl_;
  const int i = w.proj_.at(index);
  return {w.b_.shape[i] == kSphere ? BodyDef::Kind::sphere : BodyDef::Kind::box,
          w.b_.radius[i], w.b_.half[i], w.b_.mass[i], w.b_.x[i], w.b_.v[i], w.b_.w[i], w.b_.q[i],
          w.proj_asleep_[index] != 0, w.b_.restitution[i]};
}

std::span<const PlaneShape> World::planes() const { return impl_->planes_; }
std::span<const BoxShape> World::boxes() const { return impl_->boxes_; }
std::span<const SphereShape> World::spheres() const { return impl_->spheres_; }
std::uint64_t World::state_hash() const { return impl_->state_hash(); }

void World::Impl::add_group(int first, int count) {
  // Room for 8 contacts a body and pass (a box has 8 corners; a capsule seldom touches more than
  // a few things at once), so that steps do not allocate as bodies pile up.
  contacts_.reserve(contacts_.capacity() + static_cast<std::size_t>(8 * count * settings_.iterations));
  const int g = static_cast<int>(group_first_.size());
  group_of_.resize(b_.x.size(), g);
  sleep_island_.push_back(-1);
  island_root_.push_back(g);
  island_ready_.push_back(0);
  group_first_.push_back(first);
  group_count_.push_back(count);
  group_lo_.emplace_back(0.0);
  group_hi_.emplace_back(0.0);
  group_passes_.push_back(settings_.iterations);
}

int World::Impl::add_raw_body() {
  body_lo_.emplace_back(0.0);
  body_hi_.emplace_back(0.0);
  Bodies& B = b_;
  B.x.emplace_back(0.0);
  B.v.emplace_back(0.0);
  B.w.emplace_back(0.0);
  B.x_prev.emplace_back(0.0);
  B.q.emplace_back(1, 0, 0, 0);
  B.q_prev.emplace_back(1, 0, 0, 0);
  B.inv_mass.push_back(0.0);
  B.mass.push_back(0.0);
  B.inv_inertia.emplace_back(0.0);
  B.inv_inertia_world.emplace_back(0.0);
  B.shape.push_back(kCapsule);
  B.radius.push_back(0.0);
  B.half_length.push_back(0.0);
  B.half.emplace_back(0.0);
  B.friction.push_back(0.5);
  B.restitution.push_back(0.0);
  B.blend.push_back(1.0);
  B.target_x.emplace_back(0.0);
  B.target_x0.emplace_back(0.0);
  B.target_q.emplace_back(1, 0, 0, 0);
  B.target_q0.emplace_back(1, 0, 0, 0);
  B.articulated.push_back(0);
  owner_.push_back(-1);
  bone_.push_back(-1);
  return static_cast<int>(B.x.size()) - 1;
}

Result<int> World::Impl::add_body(const BodyDef& d) {
  const double qn = std::sqrt(d.rotation.w * d.rotation.w + d.rotation.x * d.rotation.x +
                              d.rotation.y * d.rotation.y + d.rotation.z * d.rotation.z);
  // The ranges of sinew/core/limits.hpp, as the scene reader checks them.
  const limits::Range& size = limits::kBodySize;
  const bool size_ok = d.kind == BodyDef::Kind::sphere
                           ? size.contains(d.radius)
                           : size.contains(d.half.x) && size.contains(d.half.y) && size.contains(d.half.z);
  if (!size_ok) return Diagnostic{"", {}, "a projectile's radius or half extents must lie in " + size.text()};
  if (!limits::kMass.contains(d.mass)) {
    return Diagnostic{"", {}, "a projectile's mass must lie in " + limits::kMass.text()};
  }
  if (!within_reach(d.position)) {
    return Diagnostic{"", {}, "a projectile's position must lie within +-1e6 m on each axis"};
  }
  const double start_speed = limits::max_start_speed(settings_.max_speed);
  if (!(glm::length(d.velocity) <= start_speed) || !(glm::length(d.angular_velocity) <= settings_.max_spin)) {
    return Diagnostic{"", {}, "a projectile's speed must be at most half max_speed (" + format_number(start_speed) +
                                  " m/s) and its spin at most max_spin (" + format_number(settings_.max_spin) + " rad/s)"};
  }
  if (!(std::abs(qn - 1.0) < 1e-6) || !limits::kFriction.contains(d.friction)) {
    return Diagnostic{"", {}, "a projectile needs a unit rotation and a friction in " + limits::kFriction.text()};
  }
  if (!limits::kUnit.contains(d.restitution)) {
    return Diagnostic{"", {}, "a projectile's restitution must lie in [0, 1]"};
  }
  const int i = add_raw_body();
  Bodies& B = b_;
  B.x[i] = B.x_prev[i] = d.position;
  B.q[i] = B.q_prev[i] = glm::normalize(d.rotation);
  B.v[i] = d.velocity;
  B.w[i] = d.angular_velocity;
  B.mass[i] = d.mass;
  B.inv_mass[i] = 1.0 / d.mass;
  B.friction[i] = d.friction;
  B.restitution[i] = d.restitution;
  if (d.kind == BodyDef::Kind::sphere) {
    B.shape[i] = kSphere;
    B.radius[i] = d.radius;
    B.inv_inertia[i] = Vec3(1.0 / (0.4 * d.mass * d.radius * d.radius));
  } else {
    B.shape[i] = kBox;
    B.half[i] = d.half;
    const Vec3 e = 2.0 * d.half, e2 = e * e;
    B.inv_inertia[i] = Vec3(12.0 / (d.mass * (e2.y + e2.z)), 12.0 / (d.mass * (e2.x + e2.z)),
                            12.0 / (d.mass * (e2.x + e2.y)));
  }
  refresh_inertia(i);
  bone_[i] = static_cast<int>(proj_.size());
  proj_.push_back(i);
  proj_asleep_.push_back(0);
  proj_still_.push_back(0.0);
  add_group(i, 1);
  return static_cast<int>(proj_.size()) - 1;
}

Result<int> World::Impl::add_character(std::shared_ptr<const Rig> rig, const CharacterDef& def) {
  SINEW_ASSERT(rig != nullptr);
  Character ch;
  ch.driver = std::make_unique<Skeleton>(rig);
  ch.driver->set_muscle_outputs(false);  // the bodies are drawn (character_state()), not these
  if (Status s = ch.driver->set_body_transform(def.body); !s) return s.errors();
  if (!within_reach(def.body.translation)) {
    return Diagnostic{"", {}, "a character's translation must lie within +-1e6 m on each axis"};
  }
  if (!(glm::length(def.velocity) <= limits::max_start_speed(settings_.max_speed))) {
    return Diagnostic{"", {}, "a character's speed must be at most half max_speed (" +
                                  format_number(limits::max_start_speed(settings_.max_speed)) + " m/s)"};
  }
  if (!(def.tone >= 0.0 && def.tone <= 1.0)) {
    return Diagnostic{"", {}, "tone must lie in [0, 1]"};
  }
  const Rig& r = *rig;
  const int n = r.bone_count();
  const double scale = def.body.scale;
  double reach = 0.0;  // m, of the scaled rest pose from the model's origin
  for (int b = 0; b < n; ++b) {
    for (const Vec3& p : {r.bone_rest_start[b], r.bone_rest_end[b]}) reach = std::max(reach, scale * glm::length(p));
  }
  if (!(reach <= limits::kMaxPosition)) {
    return Diagnostic{"", {}, "the character's rest pose at scale " + format_number(scale) + " reaches " +
                                  format_number(reach) + " m from its origin; it must stay within 1e6 m"};
  }
  ch.first = static_cast<int>(b_.x.size());
  ch.mode = def.mode;
  ch.velocity = def.velocity;
  ch.tone = ch.tone_target = def.tone;
  ch.weight.assign(n, 1.0);
  ch.state = make_state(r);
  ch.segments.resize(n);
  ch.drive_flex.assign(r.tendon_count(), 0.0);
  ch.drive_ext.assign(r.tendon_count(), 0.0);

  // Capsule radius: the scene's, else the model's (a bone's radius attribute), else the bone's
  // thickest relaxed muscle, else a neighbour's.
  auto radius = capsule_radii(r, def.radius, scale);
  if (!radius) return radius.errors();
  const std::vector<BoneBody> bodies = capsule_bodies(r, scale, radius.value(), settings_.density);
  if (settings_.solver == Solver::articulated) {
    auto art = Articulation::build(r, scale, bodies);
    if (!art) {
      return Diagnostic{"", {}, art.errors()[0].message +
                                    " (the articulated solver needs a single tree; the xpbd solver "
                                    "takes any: solver=\"xpbd\" on the <scene>, or --solver xpbd)"};
    }
    ch.art = std::make_unique<Articulation>(std::move(art.value()));
    // The characters step one after another: one set of working arrays stays in the cache.
    for (Character& other : chars_) {
      if (other.art) {
        ch.art->share_work(*other.art);
        break;
      }
    }
    ch.drives.assign(r.tendon_count(), JointDrive{});
  }
  muscle_torques(ch, bodies);
  hinge_frames(ch);

  const int c = static_cast<int>(chars_.size());
  add_bone_bodies(c, ch, bodies);
  if (!ch.art) floor_connector_inertia(ch);
  chars_.push_back(std::move(ch));
  kinematic_.reserve(chars_.size());  // (so that a step need not allocate for it)
  Character& C = chars_.back();
  add_group(C.first, n);
  reset_pose(c);
  find_no_collide(c);
  return c;
}

void World::Impl::reset_pose(int c) {
  Character& C = chars_.at(c);
  if (C.asleep) wake_island(C.first);  // what rests on it wakes, before it moves away
  set_targets(c, true);
  for (int bone = 0; bone < C.driver->rig().bone_count(); ++bone) {
    const int i = C.first + bone;
    b_.x[i] = b_.x_prev[i] = b_.target_x[i];
    b_.q[i] = b_.q_prev[i] = b_.target_q[i];
    b_.v[i] = C.velocity;
    b_.w[i] = Vec3(0.0);
  }
  refresh_inverse_mass(c);
  to_articulation(c);
  write_outputs(c);
}

void World::Impl::set_mode(int c, Mode mode) {
  Character& C = chars_.at(c);
  if (C.mode == mode) return;
  if (mode == Mode::kinematic) {
    // The skeleton's body goes where the physical root is, so the root does not jump.
    const Rig& r = C.driver->rig();
    const State& s = C.driver->state();
    BodyTransform body = C.driver->body_transform();
    const int i = C.first;
    const Quat world = glm::normalize(b_.q[i] * glm::conjugate(r.bone_rest_frame[0]));
    body.rotation = glm::normalize(world * glm::conjugate(s.rotation[0]));
    body.translation = b_.x[i] - body.rotation * (body.scale * 0.5 * (s.start[0] + s.end[0]));
    const Status ok = C.driver->set_body_transform(body);
    SINEW_ASSERT(ok.ok());
    C.velocity = Vec3(0.0);
    // Blend from where the bodies are now to the animation over the next step, which moves
    // these targets to its start (set_targets) before it sets the clip's.
    for (int bone = 0; bone < r.bone_count(); ++bone) {
      b_.target_x[C.first + bone] = b_.x[C.first + bone];
      b_.target_q[C.first + bone] = b_.q[C.first + bone];
    }
    C.posed = ~std::uint64_t{0};  // (not the driver's pose: the next step sets them from it)
  }
  C.mode = mode;
  if (C.asleep) wake_island(C.first);
  C.still_for = 0.0;
  refresh_inverse_mass(c);
  to_articulation(c);
}

Status World::Impl::set_tone(int c, double value, double seconds) {
  Character& C = chars_.at(c);
  if (!(value >= 0.0 && value <= 1.0)) return Diagnostic{"", {}, "tone must lie in [0, 1]"};
  if (!limits::kTime.contains(seconds)) {
    return Diagnostic{"", {}, "a tone fade must last a time in " + limits::kTime.text()};
  }
  C.tone_target = value;
  C.wake = true;
  if (seconds == 0.0) {
    C.tone = value;
    C.tone_rate = 0.0;
  } else {
    C.tone_rate = std::abs(value - C.tone) / seconds;
  }
  return {};
}

Status World::Impl::set_chain_weight(int c, int bone, double weight) {
  Character& C = chars_.at(c);
  const Rig& r = C.driver->rig();
  if (bone < 0 || bone >= r.bone_count()) return Diagnostic{"", {}, "no such bone"};
  if (!(weight >= 0.0 && weight <= 1.0)) {
    return Diagnostic{"", {}, "a chain weight must lie in [0, 1]"};
  }
  // A subtree: the bone and every bone whose parent chain reaches it (parents come first).
  std::vector<char> in(r.bone_count(), 0);
  in[bone] = 1;
  for (int b = bone; b < r.bone_count(); ++b) {
    if (b == bone || (r.bone_parent[b] >= 0 && in[r.bone_parent[b]])) {
      in[b] = 1;
      C.weight[b] = weight;
    }
  }
  if (C.asleep) wake_island(C.first);
  C.still_for = 0.0;
  refresh_inverse_mass(c);
  return {};
}

Status World::Impl::apply_impulse(int c, int bone, const Vec3& point, const Vec3& impulse) {
  Character& C = chars_.at(c);
  if (bone < 0 || bone >= C.driver->rig().bone_count()) return Diagnostic{"", {}, "no such bone"};
  if (!within_reach(point) || !(glm::length(impulse) <= limits::kMaxImpulse)) {
    return Diagnostic{"", {}, "an impulse needs a point within +-1e6 m on each axis and a length of at most 1e6 N s"};
  }
  if (C.asleep) wake_island(C.first);
  C.still_for = 0.0;
  const int i = C.first + bone;
  if (b_.inv_mass[i] == 0.0) return {};
  if (b_.articulated[i]) {
    prescribe_animated(c);  // (a chain weight may have changed since the last step)
    C.art->apply_impulse(bone, point, impulse);
    from_articulation(c);
    return {};
  }
  b_.v[i] += impulse * b_.inv_mass[i];
  b_.w[i] += inv_inertia_times(i, glm::cross(point - b_.x[i], impulse));
  return {};
}

Result<glm::dmat3> World::Impl::point_inverse_mass(int c, int bone, const Vec3& point) {
  if (c < 0 || c >= character_count()) return Diagnostic{"", {}, "no such character"};
  Character& C = chars_[c];
  if (bone < 0 || bone >= C.driver->rig().bone_count()) return Diagnostic{"", {}, "no such bone"};
  if (!within_reach(point)) return Diagnostic{"", {}, "a point needs to lie within +-1e6 m on each axis"};
  const int i = C.first + bone;
  if (b_.inv_mass[i] == 0.0) return glm::dmat3(0.0);  // animated: no impulse moves it
  if (b_.articulated[i]) {
    prescribe_animated(c);  // as apply_impulse() would hold them
    return C.art->point_inverse_mass(bone, point);
  }
  // The rigid body's, with the rotation apply_impulse() turns it by: v + j/m, w + I^-1 (r x j).
  const Vec3 r = point - b_.x[i];
  const glm::dmat3 cross_r(0.0, r.z, -r.y, -r.z, 0.0, r.x, r.y, -r.x, 0.0);  // [r]x, by columns
  return glm::dmat3(b_.inv_mass[i]) - cross_r * b_.inv_inertia_world[i] * cross_r;
}

std::uint64_t World::Impl::state_hash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto bytes = [&h](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ c[k]) * 1099511628211ull;
  };
  auto number = [&bytes](double x) { bytes(&x, sizeof x); };
  auto vec = [&number](const Vec3& v) { number(v.x), number(v.y), number(v.z); };
  bytes(&steps_, sizeof steps_);
  for (std::size_t i = 0; i < b_.x.size(); ++i) {
    vec(b_.x[i]);
    number(b_.q[i].w), number(b_.q[i].x), number(b_.q[i].y), number(b_.q[i].z);
    vec(b_.v[i]);
    vec(b_.w[i]);
  }
  for (const Character& C : chars_) number(C.tone);
  for (std::size_t g = 0; g < group_first_.size(); ++g) {
    const int first = group_first_[g];
    const bool asleep = sleeping(first);
    const unsigned char flag = asleep ? 1 : 0;
    bytes(&flag, 1);
    number(owner_[first] >= 0 ? chars_[owner_[first]].still_for : proj_still_[bone_[first]]);
    const std::int32_t island = sleep_island_[g];
    bytes(&island, sizeof island);
  }
  return h;
}

void World::Impl::collect_planes() {
  // The ground as a plane, after the static ones.
  all_planes_.assign(planes_.begin(), planes_.end());
  if (settings_.ground) {
    all_planes_.push_back({Vec3(0, 1, 0), settings_.ground_height, settings_.ground_friction});
  }
}

Status World::Impl::runaway_status() const {
  if (runaway_body_ < 0) return {};
  const int i = runaway_body_;
  const bool character = owner_[i] >= 0;
  const std::string what = character ? "bone '" + chars_[owner_[i]].driver->rig().bone_id[bone_[i]] +
                                           "' of character " + std::to_string(owner_[i])
                                     : "projectile " + std::to_string(bone_[i]);
  std::string bound;
  switch (runaway_bound_) {
    case Runaway::non_finite: bound = "a non-finite position or velocity"; break;
    case Runaway::speed: bound = "a speed over max_speed, " + format_number(settings_.max_speed) + " m/s"; break;
    case Runaway::spin: bound = "a spin over max_spin, " + format_number(settings_.max_spin) + " rad/s"; break;
  }
  // What the guard did (xpbd body by body, the articulated solver the character as a whole).
  std::string done;
  if (b_.articulated[i]) {
    done = runaway_bound_ == Runaway::non_finite
               ? "its character's step was undone and its motion stopped"
               : "its character's step was taken again with its motion slowed within the bounds";
  } else {
    done = runaway_bound_ == Runaway::non_finite ? "it was stopped at its last finite state"
                                                 : "its speed and its move were clamped to max_speed";
  }
  return Diagnostic{"", {}, what + " ran away at t = " + format_number(time()) + " s (" + bound +
                                "); " + done + ". Use smaller velocities or impulses" +
                                (b_.articulated[i] ? "" : ", or more substeps")};
}

}  // namespace sinew
