#include "session.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/matrix.hpp>

#include "sinew/io/file.hpp"
#include "sinew/io/text.hpp"
#include "sinew/io/xml.hpp"
#include "sinew/io/xml_write.hpp"

namespace sinew::viewer {

FileStamp stamp(const std::string& path) {
  FileStamp s;
  std::error_code ec;
  s.time = std::filesystem::last_write_time(path, ec);
  if (ec) return s;
  s.size = std::filesystem::file_size(path, ec);
  s.exists = !ec;
  return s;
}

// ---- Recorder

void Recorder::start(const State& state) {
  active_ = true;
  time_ = 0.0;
  muscles_ = static_cast<int>(state.command.size());
  times_.assign(1, 0.0);
  commands_.assign(state.command.begin(), state.command.end());
}

void Recorder::add(double dt, const State& state) {
  if (!active_ || static_cast<int>(state.command.size()) != muscles_) return;
  time_ += dt;
  times_.push_back(time_);
  commands_.insert(commands_.end(), state.command.begin(), state.command.end());
}

void Recorder::stop() {
  active_ = false;
  times_.clear();
  commands_.clear();
}

ClipDesc Recorder::take(const Rig& rig, const std::string& name) const {
  ClipDesc clip;
  clip.name.value = name;
  clip.duration.value = time_;
  clip.loop.value = false;
  const std::size_t frames = times_.size();
  const auto value = [&](std::size_t f, int m) { return commands_[f * muscles_ + m]; };
  for (int m = 0; m < muscles_ && m < rig.muscle_count(); ++m) {
    bool used = false;
    for (std::size_t f = 0; f < frames && !used; ++f) used = value(f, m) != 0.0;
    if (!used) continue;
    TrackDesc track;
    track.muscle.value = rig.muscle_id[m];
    track.interpolation.value = Interpolation::linear;
    // Keep a frame unless it lies on the line through its kept predecessor and its successor.
    // A frame of no duration (an update of dt 0) moved nothing: the earlier key of that time is
    // the command its update ran with, and the next frame carries the new command.
    std::size_t last = 0;
    const auto add_key = [&](std::size_t f) {
      KeyDesc k;
      k.time.value = times_[f];
      k.value.value = value(f, m);
      track.keys.push_back(k);
      last = f;
    };
    add_key(0);
    for (std::size_t f = 1; f < frames; ++f) {
      if (times_[f] <= times_[last]) continue;
      if (f + 1 < frames && times_[f + 1] > times_[f]) {
        const double u = (times_[f] - times_[last]) / (times_[f + 1] - times_[last]);
        const double on_line = value(last, m) + u * (value(f + 1, m) - value(last, m));
        if (std::abs(on_line - value(f, m)) <= 1e-12) continue;
      }
      add_key(f);
    }
    clip.tracks.push_back(std::move(track));
  }
  return clip;
}

// ---- Scripts

namespace {

using Action = ScriptStep::Action;

struct ActionSpec {
  const char* name;
  Action action;
  int min_args, max_args;
  const char* example;  // a whole step, for messages
};
constexpr ActionSpec kActions[] = {
    {"contract", Action::contract, 1, 2, "10 contract biceps 0.5"},
    {"release", Action::release, 1, 1, "10 release biceps"},
    {"relax", Action::relax, 0, 0, "10 relax"},
    {"select", Action::select, 1, 1, "10 select biceps"},
    {"click", Action::click, 2, 2, "10 click 640 360"},
    {"play", Action::play, 0, 0, "10 play"},
    {"pause", Action::pause, 0, 0, "10 pause"},
    {"seek", Action::seek, 1, 1, "10 seek 1.5"},
    {"speed", Action::speed, 1, 1, "10 speed 0.5"},
    {"loop", Action::loop, 1, 1, "10 loop on"},
    {"record", Action::record, 0, 0, "10 record"},
    {"save", Action::save, 1, 1, "10 save take.xml"},
    {"physics", Action::physics, 1, 1, "10 physics on"},
    {"tone", Action::tone, 1, 1, "10 tone 0.2"},
    {"throw", Action::throw_ball, 2, 2, "10 throw 640 360"},
    {"screenshot", Action::screenshot, 1, 1, "10 screenshot shot.png"},
    {"quit", Action::quit, 0, 0, "10 quit"}};  // the order the messages list them in

const ActionSpec& spec_of(Action a) {
  for (const ActionSpec& s : kActions) {
    if (s.action == a) return s;
  }
  SINEW_ASSERT(false);
  return kActions[0];
}

// What a numeric argument holds and the range it must lie in.
struct NumberSpec {
  const char* what;  // "a command in [0, 1]"
  double lo, hi;
};
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr NumberSpec kCommand{"a command in [0, 1]", 0.0, 1.0};
constexpr NumberSpec kPlayTime{"a play time in seconds", -kInf, kInf};
constexpr NumberSpec kSpeed{"a play speed in [0.05, 8]", 0.05, 8.0};
constexpr NumberSpec kTone{"a tone in [0, 1]", 0.0, 1.0};
constexpr NumberSpec kPixel{"a pixel's X Y from the window's top left", -kInf, kInf};

bool in_range(double v, const NumberSpec& n) { return v >= n.lo && v <= n.hi; }

// "contract takes a command in [0, 1], not 2", as parse_script() and Session::apply() say it.
std::string out_of_range(Action a, const NumberSpec& n, const std::string& given) {
  return std::string(spec_of(a).name) + " takes " + n.what + ", not " + given;
}

std::vector<std::string> action_names() {
  std::vector<std::string> names;
  for (const ActionSpec& a : kActions) names.emplace_back(a.name);
  return names;
}

}  // namespace

const char* script_action_name(ScriptStep::Action action) { return spec_of(action).name; }

Result<std::vector<ScriptStep>> parse_script(std::string_view text, const std::string& source) {
  std::vector<ScriptStep> steps;
  Diagnostics errors;
  const std::vector<std::string> names = action_names();
  const std::string all = text::join(names);
  int line_no = 0;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t nl = std::min(text.find('\n', at), text.size());
    std::string_view line = text.substr(at, nl - at);
    ++line_no;
    // Words with their columns, up to a comment.
    std::vector<std::pair<std::string, int>> words;
    for (std::size_t i = 0; i < line.size();) {
      if (line[i] == '#') break;
      if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
        ++i;
        continue;
      }
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '#') ++i;
      words.emplace_back(std::string(line.substr(start, i - start)), static_cast<int>(start) + 1);
    }
    at = nl + 1;
    if (words.empty()) continue;
    const std::size_t errors_before = errors.size();
    const auto error = [&](int col, const std::string& message) {
      errors.push_back({source, {line_no, col}, message});
    };
    const std::optional<double> frame = text::parse_number(words[0].first);
    if (!frame || *frame < 0 || *frame != std::floor(*frame) || *frame > 1e12) {
      error(words[0].second, "'" + words[0].first + "' is not a frame number; a step is FRAME ACTION [ARGS], as '10 contract biceps 1'");
      continue;
    }
    if (words.size() < 2) {
      error(words[0].second, "frame " + words[0].first + " has no action; the actions are " + all);
      continue;
    }
    const std::string& word = words[1].first;
    const ActionSpec* spec = nullptr;
    for (const ActionSpec& a : kActions) {
      if (word == a.name) spec = &a;
    }
    if (spec == nullptr) {
      error(words[1].second, "unknown action '" + word + "'" + did_you_mean(word, names) + "; the actions are " + all);
      continue;
    }
    const int nargs = static_cast<int>(words.size()) - 2;
    if (nargs < spec->min_args || nargs > spec->max_args) {
      error(words[1].second, "'" + word + "' takes " +
                                 (spec->min_args == spec->max_args ? std::to_string(spec->min_args)
                                                                   : std::to_string(spec->min_args) + " or " +
                                                                         std::to_string(spec->max_args)) +
                                 " argument" + (spec->max_args == 1 ? "" : "s") + ", not " + std::to_string(nargs) +
                                 "; write it as '" + spec->example + "'");
      continue;
    }
    ScriptStep step;
    step.frame = static_cast<long long>(*frame);
    step.action = spec->action;
    step.loc = {line_no, words[1].second};
    // The typed arguments: each number read once here, never a silent 0 later.
    const auto word_at = [&](int i) -> const std::pair<std::string, int>& { return words[static_cast<std::size_t>(i) + 2]; };
    const auto number = [&](int i, const NumberSpec& n) {
      const auto& [w, col] = word_at(i);
      const std::optional<double> v = text::parse_number(w);
      if (!v) {
        error(col, "'" + w + "' is not a number; " + word + " takes " + n.what + ", as '" + spec->example + "'");
        return 0.0;
      }
      if (!in_range(*v, n)) error(col, out_of_range(spec->action, n, w));
      return *v;
    };
    const auto on_off = [&](int i) {
      const auto& [w, col] = word_at(i);
      if (w != "on" && w != "off") error(col, word + " takes on or off, not '" + w + "'");
      return w == "on";
    };
    switch (spec->action) {
      case Action::contract:
        step.muscle = word_at(0).first;
        step.value = nargs > 1 ? number(1, kCommand) : 1.0;
        break;
      case Action::release:
      case Action::select:
        step.muscle = word_at(0).first;
        break;
      case Action::seek: step.value = number(0, kPlayTime); break;
      case Action::speed: step.value = number(0, kSpeed); break;
      case Action::tone: step.value = number(0, kTone); break;
      case Action::loop:
      case Action::physics: step.on = on_off(0); break;
      case Action::click:
      case Action::throw_ball:
        step.x = number(0, kPixel);
        step.y = number(1, kPixel);
        break;
      case Action::save:
      case Action::screenshot: step.file = word_at(0).first; break;
      case Action::relax:
      case Action::play:
      case Action::pause:
      case Action::record:
      case Action::quit: break;
    }
    if (errors.size() == errors_before) steps.push_back(std::move(step));
  }
  if (!errors.empty()) return errors;
  std::stable_sort(steps.begin(), steps.end(), [](const ScriptStep& a, const ScriptStep& b) { return a.frame < b.frame; });
  return steps;
}

// ---- Session

Result<std::unique_ptr<Session>> Session::open(const std::string& model, const std::string& clip) {
  Result<std::shared_ptr<const Rig>> rig = load_rig(model);
  if (!rig) return rig.errors();
  std::unique_ptr<Session> s(new Session(Skeleton(rig.value()), nullptr));
  s->model_path_ = model;
  s->clip_path_ = clip;
  s->model_stamp_ = stamp(model);
  if (!clip.empty()) {
    s->clip_stamp_ = stamp(clip);
    Result<std::shared_ptr<const Clip>> c = load_clip(clip, *rig.value());
    if (!c) return c.errors();
    s->clip_ = c.value();
    s->loop = s->clip_->loop;
    if (Status st = s->skeleton_.play(s->clip_); !st) return st.errors();
  }
  s->skeleton_.hold(0.0);
  s->refresh();
  return s;
}

JointView Session::selected_joint() const {
  if (world_) return joint_view(rig(), world_->character_state(0), world_->character_body(0), selected);
  return joint_view(rig(), skeleton_.state(), skeleton_.body_transform(), selected);
}

void Session::refresh() {
  if (!world_) return build_draw_list(skeleton_.rig(), skeleton_.state(), skeleton_.body_transform(), list_);
  build_draw_list(rig(), world_->character_state(0), world_->character_body(0), list_);
  // Projectiles as red spheres; with no muscle index, a click on one selects nothing.
  for (int p = 0; p < world_->projectile_count(); ++p) {
    const World::ProjectileView v = world_->projectile(p);
    DrawMuscle ball;
    ball.shape.center = v.position;
    ball.shape.rotation = v.rotation;
    ball.shape.radii = v.kind == BodyDef::Kind::sphere ? Vec3(v.radius) : v.half;
    ball.activation = 1.0;
    list_.muscles.push_back(ball);
    list_.bounds.add(ellipsoid_bounds(ball.shape));
  }
  if (grab_bone_ >= 0) list_.tendons.push_back({grab_point(), drag_target_, -1});  // the spring
}

void Session::seek(double t) {
  if (!clip_) return;
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, clip_->duration);
  (void)skeleton_.play(clip_, t);  // a clip of this rig: cannot fail
  skeleton_.hold(0.0);
  refresh();
}

void Session::step(double dt) {
  // A frame of no time (or a broken clock) changes nothing: a command set now takes effect on
  // the next frame, so a recording, whose keys need distinct times, replays it exactly.
  if (!(std::isfinite(dt) && dt > 0)) return refresh();
  double muscle_dt = dt;
  if (clip_ && playing) {
    // Play time stays within [0, duration] whatever the clip says about looping: the viewer's
    // loop decides, so the timeline, the track values and stopping agree.
    muscle_dt = dt * speed;
    const double now = skeleton_.time(), end = clip_->duration, next = now + muscle_dt;
    if (end > 0 && next >= end && loop) {
      (void)skeleton_.play(clip_, std::fmod(next, end));  // again from where the overshoot lands
      skeleton_.hold(muscle_dt);
    } else if (next >= end) {
      skeleton_.advance_to(std::max(now, end));  // the last frame, then stop there
      skeleton_.hold(muscle_dt - (std::max(now, end) - now));  // the rest of the frame's muscle time
      playing = false;
    } else {
      skeleton_.update(muscle_dt);
    }
  } else {
    skeleton_.hold(muscle_dt);
  }
  if (recorder.active()) recorder.add(muscle_dt, skeleton_.state());
  if (world_) step_world(dt);
  refresh();
}

void Session::step_world(double dt) {
  // The ragdoll's muscles take the commands the kinematic skeleton runs with (clip, sliders,
  // keys), so play, pause, speed and scrubbing drive it alike.
  Skeleton& driver = world_->skeleton(0);
  for (int m = 0; m < rig().muscle_count(); ++m) (void)driver.contract(m, skeleton_.state().command[m]);
  const double h = world_->settings().step;
  physics_lag_ = std::min(physics_lag_ + dt, 0.25);  // a stalled frame does not snowball
  for (; physics_lag_ >= h; physics_lag_ -= h) {
    if (grab_bone_ >= 0) pull_grab(h);
    if (Status st = world_->step(); !st) notice_ = st.errors().front().message;
  }
}

void Session::pull_grab(double h) {
  // A critically damped spring on the grabbed point, its gains scaled by the body's mass, and
  // implicit: its impulse j is the spring's force over the step at the point's velocity v' and
  // place p + h v' after it, where v' = v + K j with K the point's inverse inertia through the
  // body (World::point_inverse_mass). So j = h k e - b v', b = h^2 k + h c, and
  // (I + b K) v' = v + h k K e. Stable whatever the point weighs: an explicit impulse of these
  // gains flings a light limb (a forearm on a ball joint), whose effective mass is far below h c.
  double mass = 0.0;
  for (int b = 0; b < rig().bone_count(); ++b) mass += world_->bone_mass(0, b);
  const double k = 40.0 * mass, c = 2.0 * std::sqrt(40.0) * mass;  // N/m, N s/m
  const Vec3 p = grab_point();
  Result<glm::dmat3> inv_mass = world_->point_inverse_mass(0, grab_bone_, p);
  if (!inv_mass) return;
  const glm::dmat3& K = inv_mass.value();
  const Vec3 r = p - world_->bone_center(0, grab_bone_);
  const Vec3 v = world_->bone_velocity(0, grab_bone_) + glm::cross(world_->bone_angular_velocity(0, grab_bone_), r);
  const Vec3 e = drag_target_ - p;
  const double b = h * h * k + h * c;
  const Vec3 after = glm::inverse(glm::dmat3(1.0) + b * K) * (v + h * k * (K * e));  // I + b K >= I
  (void)world_->apply_impulse(0, grab_bone_, p, h * k * e - b * after);
}

Status Session::set_physics(bool on) {
  if (on == physics()) return {};
  if (!on) {
    // Carry on animated from where the body lies: the root's place becomes the body transform.
    world_->set_mode(0, Mode::kinematic);
    const BodyTransform body = world_->skeleton(0).body_transform();
    world_.reset();
    grab_bone_ = -1;
    Status st = skeleton_.set_body_transform(body);
    refresh();
    return st;
  }
  PhysicsSettings settings;
  // The articulated solver (the default) takes one tree; a rig with several roots takes xpbd.
  const auto& parents = rig().bone_parent;
  if (std::count(parents.begin(), parents.end(), -1) > 1) settings.solver = Solver::xpbd;
  settings.ground_height = std::min(0.0, list_.bounds.empty() ? 0.0 : list_.bounds.lo.y);
  auto world = std::make_unique<World>(settings);
  CharacterDef def;
  def.body = skeleton_.body_transform();
  def.mode = Mode::kinematic;
  def.tone = tone_;
  Result<int> c = world->add_character(skeleton_.shared_rig(), def);
  if (!c) return c.errors();
  // Start from this skeleton's pose exactly: the same commands and the same activations, even
  // where a muscle is still catching up on its command, so nothing jumps; then physics.
  Skeleton& driver = world->skeleton(0);
  for (int m = 0; m < rig().muscle_count(); ++m) {
    (void)driver.contract(m, skeleton_.state().command[m]);
    (void)driver.set_activation(m, skeleton_.state().activation[m]);
  }
  driver.hold(0.0);  // tendons and bones from those activations: the kinematic pose shown
  world->reset_pose(0);
  world->set_mode(0, Mode::physics);
  world_ = std::move(world);
  physics_lag_ = 0.0;
  refresh();
  return {};
}

Status Session::set_tone(double value, double seconds) {
  if (!(value >= 0 && value <= 1)) return Diagnostic{"", {}, "tone must lie in [0, 1]"};
  tone_ = value;
  return world_ ? world_->set_tone(0, value, seconds) : Status{};
}

Status Session::throw_ball(const OrbitCamera::Ray& ray, double ball_speed, double mass) {
  if (!world_) return Diagnostic{"", {}, "balls fly in physics mode: switch physics on first (T)"};
  BodyDef ball;
  ball.kind = BodyDef::Kind::sphere;
  ball.radius = 0.06 * std::max(list_.bounds.radius(), 0.1);
  ball.mass = mass;
  ball.position = ray.origin;
  ball.velocity = ball_speed * ray.direction;
  Result<int> added = world_->add_body(ball);
  if (!added) return added.errors();
  refresh();
  return {};
}

int Session::grab(const OrbitCamera::Ray& ray) {
  grab_bone_ = -1;
  if (!world_) return -1;
  // The bone whose capsule the ray meets nearest the eye: closest approach of the ray and the
  // bone's segment within the capsule's radius.
  double nearest = std::numeric_limits<double>::infinity();
  const std::span<const BoneSegment> bones = world_->bones(0);
  for (int b = 0; b < static_cast<int>(bones.size()); ++b) {
    const Vec3 u = bones[b].end - bones[b].start, w0 = ray.origin - bones[b].start;
    const double a = glm::dot(u, u), bb = glm::dot(u, ray.direction), d = glm::dot(u, w0),
                 e = glm::dot(ray.direction, w0), den = a - bb * bb;
    double sb = a > 0 && den > 1e-12 * a ? std::clamp((d - bb * e) / den, 0.0, 1.0) : 0.0;
    const double t = std::max(0.0, bb * sb - e);
    if (a > 0) sb = std::clamp(glm::dot(ray.origin + t * ray.direction - bones[b].start, u) / a, 0.0, 1.0);
    const Vec3 on_bone = bones[b].start + sb * u;
    const double along = std::max(0.0, glm::dot(on_bone - ray.origin, ray.direction));
    const Vec3 on_ray = ray.origin + along * ray.direction;
    if (glm::length(on_ray - on_bone) <= world_->bone_radius(0, b) * 1.5 && along < nearest) {
      nearest = along;
      grab_bone_ = b;
      grab_local_ = glm::conjugate(world_->bone_rotation(0, b)) * (on_bone - world_->bone_center(0, b));
      drag_target_ = on_bone;
    }
  }
  return grab_bone_;
}

Vec3 Session::grab_point() const {
  if (!world_ || grab_bone_ < 0) return Vec3(0.0);
  return world_->bone_center(0, grab_bone_) + world_->bone_rotation(0, grab_bone_) * grab_local_;
}

void Session::set_command(int muscle, double c) {
  if (muscle < 0 || muscle >= rig().muscle_count()) return;
  (void)skeleton_.contract(muscle, std::clamp(std::isfinite(c) ? c : 0.0, 0.0, 1.0));
}

void Session::release(int muscle) {
  if (muscle >= 0 && muscle < rig().muscle_count()) skeleton_.release(muscle);
}

void Session::relax_all() { skeleton_.release_all(); }

Status Session::set_body(const BodyTransform& body) {
  Status st = skeleton_.set_body_transform(body);
  refresh();
  return st;
}

Status Session::open_clip(const std::string& path) {
  Result<std::shared_ptr<const Clip>> c = load_clip(path, rig());
  if (!c) {
    errors_ = c.errors();
    return c.errors();
  }
  errors_.clear();
  clip_ = c.value();
  clip_path_ = path;
  clip_stamp_ = stamp(path);
  loop = clip_->loop;
  playing = true;
  (void)skeleton_.play(clip_);
  skeleton_.hold(0.0);
  refresh();
  return {};
}

bool Session::poll_files() {
  const FileStamp model = stamp(model_path_);
  const FileStamp clip = clip_path_.empty() ? FileStamp{} : stamp(clip_path_);
  if (model == model_stamp_ && clip == clip_stamp_) return false;
  model_stamp_ = model;
  clip_stamp_ = clip;
  return reload().ok();
}

Status Session::reload() {
  Result<std::shared_ptr<const Rig>> loaded = load_rig(model_path_);
  if (!loaded) {
    errors_ = loaded.errors();
    return loaded.errors();
  }
  std::shared_ptr<const Clip> clip;
  if (!clip_path_.empty()) {
    Result<std::shared_ptr<const Clip>> c = load_clip(clip_path_, *loaded.value());
    if (!c) {
      errors_ = c.errors();
      return c.errors();
    }
    clip = c.value();
  }
  errors_.clear();
  // The world holds the old rig: leave physics for the swap and come back to it after.
  const bool was_physics = physics();
  if (was_physics) (void)set_physics(false);
  // The new skeleton takes over what it can by ID: held muscles, the selection, the play head.
  Skeleton next(loaded.value());
  const Rig& old = rig();
  const std::string selected_id = selected >= 0 ? old.muscle_id[selected] : "";
  for (int m = 0; m < old.muscle_count(); ++m) {
    if (skeleton_.overridden(m)) (void)next.contract(old.muscle_id[m], skeleton_.override_value(m));
  }
  (void)next.set_body_transform(skeleton_.body_transform());
  if (clip) (void)next.play(clip, std::min(skeleton_.time(), clip->duration));
  notice_.clear();
  if (recorder.active() && next.rig().muscle_id != old.muscle_id) {
    // The take's columns are the old muscles: stop it here, named by the old IDs, to be saved.
    pending_take_ = recorder.take(old, "recording");
    recorder.stop();
    notice_ = "the model's muscles changed, so the recording stopped at the reload; save it to keep it";
  }
  skeleton_ = std::move(next);
  clip_ = clip;
  selected = selected_id.empty() ? -1 : rig().muscle_index.find(selected_id);
  skeleton_.hold(0.0);
  refresh();
  if (was_physics) return set_physics(true);
  return {};
}

Status Session::save_recording(const std::string& path, const std::string& name) {
  if (!recorder.active() && !pending_take_) {
    return Diagnostic{"", {}, "nothing is being recorded: start a recording first"};
  }
  ClipDesc desc = recorder.active() ? recorder.take(rig(), name) : *pending_take_;
  desc.name.value = name;
  if (recorder.active()) {
    if (Result<std::shared_ptr<const Clip>> check = compile_clip(desc, rig()); !check) return check.errors();
  }
  if (Status st = write_file(path, write_clip_xml(desc)); !st) return st;  // still recording
  recorder.stop();
  pending_take_.reset();
  notice_.clear();
  return {};
}

Status Session::apply(const ScriptStep& step) {
  const auto muscle = [&](int& m) -> Status {
    m = rig().muscle_index.find(step.muscle);
    if (m >= 0) return {};
    return Diagnostic{"", step.loc, "unknown muscle '" + step.muscle + "'" + did_you_mean(step.muscle, rig().muscle_id)};
  };
  // Steps built in code skip parse_script()'s checks: the ranges are checked again here.
  const auto range = [&](const NumberSpec& n) -> Status {
    if (in_range(step.value, n)) return {};
    return Diagnostic{"", step.loc, out_of_range(step.action, n, format_number(step.value))};
  };
  // An error of the session's own (nothing recorded, a file not written) is placed at the step.
  const auto at_step = [&](Status st) -> Status {
    if (st) return st;
    Diagnostics d = st.errors();
    for (Diagnostic& x : d) {
      if (x.file.empty() && x.loc.line == 0) x.loc = step.loc;
    }
    return d;
  };
  int m = -1;
  switch (step.action) {
    case Action::contract:
      if (Status st = muscle(m); !st) return st;
      if (Status st = range(kCommand); !st) return st;
      set_command(m, step.value);
      return {};
    case Action::release:
      if (Status st = muscle(m); !st) return st;
      release(m);
      return {};
    case Action::select:
      if (Status st = muscle(m); !st) return st;
      selected = m;
      return {};
    case Action::relax: relax_all(); return {};
    case Action::play:
    case Action::pause: playing = step.action == Action::play; return {};
    case Action::seek:
      if (Status st = range(kPlayTime); !st) return st;
      seek(step.value);
      return {};
    case Action::speed:
      if (Status st = range(kSpeed); !st) return st;
      speed = step.value;
      return {};
    case Action::loop: loop = step.on; return {};
    case Action::record: start_recording(); return {};
    case Action::physics: return at_step(set_physics(step.on));
    case Action::tone:
      if (Status st = range(kTone); !st) return st;
      return at_step(set_tone(step.value));
    case Action::save: return at_step(save_recording(step.file));
    case Action::click:
    case Action::throw_ball:
    case Action::screenshot:
    case Action::quit: break;
  }
  return Diagnostic{"", step.loc, "'" + std::string(script_action_name(step.action)) + "' needs the window"};
}

}  // namespace sinew::viewer
