// The scene reader: pugixml over the text, every error as FILE:LINE:COL with a fix, in file
// order (errors of a model or clip file a character names sit at that character).
#include "sinew/io/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <optional>

#include <glm/geometric.hpp>
#include <pugixml.hpp>

#include "sinew/core/limits.hpp"
#include "sinew/io/file.hpp"
#include "sinew/io/text.hpp"
#include "sinew/io/xml.hpp"
#include "xml_source.hpp"

namespace sinew {
namespace {

// Diagnostics keyed by the scene position they belong to, sorted into file order at the end.
struct Errors {
  std::string source;
  std::vector<std::pair<SourceLoc, Diagnostic>> list;
  void add(SourceLoc at, std::string message) { list.push_back({at, {source, at, std::move(message)}}); }
  // Errors of a file the scene names, at the attribute that names it. One with no place of its
  // own (the file could not be read) takes that attribute's place in the scene.
  void add_from(SourceLoc at, const std::string& attribute, const Diagnostics& other) {
    for (const Diagnostic& d : other) {
      if (d.file.empty()) {
        list.push_back({at, {source, at, attribute + ": " + d.message +
                                              " (paths are relative to the scene file's folder)"}});
      } else {
        list.push_back({at, d});
      }
    }
  }
  Diagnostics sorted() {
    std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) {
      return a.first.line != b.first.line ? a.first.line < b.first.line
                                          : a.first.column < b.first.column;
    });
    Diagnostics out;
    for (auto& [at, d] : list) out.push_back(std::move(d));
    return out;
  }
};

class Reader : public detail::XmlSource {
 public:
  Reader(std::string_view text, Errors& errors) : XmlSource(text), errors_(errors) {}

  pugi::xml_node parse() {
    if (const std::optional<std::size_t> bad = detail::invalid_utf8(buffer_)) {
      errors_.add(lines_.at(*bad), "the file is not UTF-8; save it as UTF-8");
      return {};
    }
    // Fragment mode keeps text and elements outside the root element, so that they are reported.
    const pugi::xml_parse_result r = doc_.load_buffer_inplace(
        buffer_.data(), buffer_.size(), pugi::parse_default | pugi::parse_fragment, pugi::encoding_utf8);
    if (!r) {
      errors_.add(lines_.at(static_cast<std::size_t>(r.offset)),
                  std::string("malformed XML (") + r.description() +
                      "): check that every element is closed and every attribute is name=\"value\"");
      return {};
    }
    pugi::xml_node root;
    bool single = true;
    for (pugi::xml_node n : doc_.children()) {
      if (n.type() == pugi::node_pcdata || n.type() == pugi::node_cdata) {
        errors_.add(text_loc(n), "unexpected text outside the root element");
      } else if (n.type() == pugi::node_element && !root) {
        root = n;
      } else if (n.type() == pugi::node_element && single) {
        errors_.add(loc(n), "a second root element <" + std::string(n.name()) +
                                ">; a file holds one root element");
        single = false;
      }
    }
    if (!root) {
      errors_.add({1, 1}, "the file has no XML element; expected a <scene> document");
      return {};
    }
    if (std::strcmp(root.name(), "scene") != 0) {
      errors_.add(loc(root), "expected root element <scene>, found <" + std::string(root.name()) + ">");
      return {};
    }
    return single ? root : pugi::xml_node();
  }

  Errors& errors() { return errors_; }

 private:
  pugi::xml_document doc_;
  Errors& errors_;
};

// One element's attributes against its schema.
class Element {
 public:
  Element(Reader& r, pugi::xml_node node, std::initializer_list<const char*> known)
      : r_(r), node_(node), known_(known.begin(), known.end()) {
    const std::size_t before = r.errors().list.size();
    std::vector<bool> seen(known_.size(), false);
    for (pugi::xml_attribute a : node.attributes()) {
      const auto k = std::find(known_.begin(), known_.end(), std::string(a.name()));
      if (k == known_.end()) {
        r.errors().add(r.loc(a), "unknown attribute '" + std::string(a.name()) + "' on <" + node.name() +
                                     ">" + did_you_mean(a.name(), known_) + "; it takes " + text::join(known_));
      } else if (seen[k - known_.begin()]) {
        r.errors().add(r.loc(a), "attribute '" + std::string(a.name()) + "' is given twice on <" +
                                     node.name() + ">");
      } else {
        seen[k - known_.begin()] = true;
      }
    }
    for (pugi::xml_node c : node.children()) {
      if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
        r.errors().add(r.loc_of(c.value()), "unexpected text inside <" + std::string(node.name()) + ">");
      }
    }
    first_error_ = before;
  }

  SourceLoc loc() const { return r_.loc(node_); }
  // Reports every child element of an element that takes none (text is reported already).
  void no_children() {
    for (pugi::xml_node c : node_.children()) {
      if (c.type() != pugi::node_element) continue;
      error(r_.loc(c), "unknown element <" + std::string(c.name()) + "> in <" + node_.name() +
                           ">; it takes no child elements");
    }
  }
  bool broken() const { return r_.errors().list.size() > first_error_; }
  bool has(const char* name) const { return bool(node_.attribute(name)); }
  void error(SourceLoc at, const std::string& message) { r_.errors().add(at, message); }

  pugi::xml_attribute attr(const char* name, bool required, const char* example) {
    pugi::xml_attribute a = node_.attribute(name);
    if (!a && required) {
      error(loc(), "<" + std::string(node_.name()) + "> needs " + name + "=\"" + example + "\"");
    }
    return a;
  }

  // A number in range; def when absent.
  double number(const char* name, double def, const limits::Range& range, bool required = false) {
    pugi::xml_attribute a = attr(name, required, "1");
    if (!a) return def;
    const std::optional<double> v = text::parse_number(a.value());
    if (!v) {
      error(r_.value_loc(a), std::string(name) + "=\"" + a.value() + "\" is not a finite number; write one in " + range.text());
      return def;
    }
    if (!range.contains(*v)) {
      error(r_.value_loc(a), std::string(name) + "=\"" + a.value() + "\" is out of range; it must lie in " + range.text());
      return def;
    }
    return *v;
  }

  Vec3 vec(const char* name, Vec3 def, bool required = false, bool nonzero = false) {
    pugi::xml_attribute a = attr(name, required, "x y z");
    if (!a) return def;
    const std::optional<Vec3> v = text::parse_vec3(a.value());
    if (!v) {
      error(r_.value_loc(a), std::string(name) + "=\"" + a.value() +
                                 "\" is not a vector: write three finite numbers, as \"0 1.5 0\"");
      return def;
    }
    if (nonzero && !safe_normalize(*v)) {
      error(r_.value_loc(a), std::string(name) + " must not be the zero vector");
      return def;
    }
    return *v;
  }

  // A point in the world: each coordinate within +-limits::kMaxPosition metres.
  Vec3 position(const char* name, Vec3 def, bool required = false) {
    const std::size_t before = r_.errors().list.size();
    const Vec3 v = vec(name, def, required);
    if (r_.errors().list.size() > before || !has(name)) return v;
    const limits::Range reach{-limits::kMaxPosition, limits::kMaxPosition};
    if (!(reach.contains(v.x) && reach.contains(v.y) && reach.contains(v.z))) {
      error(value_loc(name), std::string(name) + "=\"" + node_.attribute(name).value() +
                                 "\" is out of range; each coordinate must lie in " + reach.text() + " m");
      return def;
    }
    return v;
  }

  // A vector no longer than max (what: its units and the bound's name, for the message).
  Vec3 bounded(const char* name, Vec3 def, double max, const std::string& what, bool required = false) {
    const std::size_t before = r_.errors().list.size();
    const Vec3 v = vec(name, def, required);
    if (r_.errors().list.size() > before || !has(name)) return v;
    if (!(glm::length(v) <= max)) {
      error(value_loc(name), std::string(name) + "=\"" + node_.attribute(name).value() +
                                 "\" is out of range; its length must be at most " + format_number(max) + " " + what);
      return def;
    }
    return v;
  }

  // Extents: three numbers, each in range.
  Vec3 extents(const char* name, Vec3 def, bool required, const limits::Range& range) {
    const Vec3 v = vec(name, def, required);
    if (!has(name)) return v;
    if (!(range.contains(v.x) && range.contains(v.y) && range.contains(v.z))) {
      error(r_.value_loc(node_.attribute(name)), std::string(name) + " must be three numbers in " + range.text() +
                                                     " (half extents)");
      return def;
    }
    return v;
  }

  // "x y z degrees": a rotation about an axis.
  Quat rotation(const char* name) {
    pugi::xml_attribute a = attr(name, false, "");
    if (!a) return Quat(1, 0, 0, 0);
    double v[4];
    if (!text::parse_numbers(a.value(), v)) {
      error(r_.value_loc(a), std::string(name) + "=\"" + a.value() +
                                 "\" is not a rotation: write an axis and an angle in degrees, as \"0 1 0 90\"");
      return Quat(1, 0, 0, 0);
    }
    const std::optional<Vec3> axis = safe_normalize(Vec3(v[0], v[1], v[2]));
    if (!axis) {
      error(r_.value_loc(a), std::string(name) + " axis must not be zero");
      return Quat(1, 0, 0, 0);
    }
    if (!(std::abs(v[3]) <= limits::kMaxAngle)) {
      error(r_.value_loc(a), std::string(name) + " angle must lie in [-1e6, 1e6] degrees");
      return Quat(1, 0, 0, 0);
    }
    return axis_angle(*axis, v[3] * kDegToRad);
  }

  std::string text(const char* name, bool required, const char* example = "...") {
    pugi::xml_attribute a = attr(name, required, example);
    if (a && a.value()[0] == '\0') error(r_.value_loc(a), std::string(name) + " must not be empty");
    return a ? a.value() : "";
  }
  SourceLoc value_loc(const char* name) const {
    pugi::xml_attribute a = node_.attribute(name);
    return a ? r_.value_loc(a) : loc();
  }

  bool flag(const char* name, bool def) {
    pugi::xml_attribute a = attr(name, false, "");
    if (!a) return def;
    if (std::strcmp(a.value(), "true") == 0) return true;
    if (std::strcmp(a.value(), "false") == 0) return false;
    error(r_.value_loc(a), std::string(name) + "=\"" + a.value() + "\" must be true or false");
    return def;
  }

  int choice(const char* name, std::initializer_list<const char*> options, int def) {
    pugi::xml_attribute a = attr(name, false, "");
    if (!a) return def;
    std::vector<std::string> names(options.begin(), options.end());
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] == a.value()) return static_cast<int>(k);
    }
    error(r_.value_loc(a), std::string(name) + "=\"" + a.value() + "\" is not one of " + text::join(names) +
                               did_you_mean(a.value(), names));
    return def;
  }

 private:
  Reader& r_;
  pugi::xml_node node_;
  std::vector<std::string> known_;
  std::size_t first_error_ = 0;
};

// The ranges of the scene's own settings (the rest are sinew/core/limits.hpp's).
constexpr limits::Range kDuration{0.0, 3600.0, true, "s"};
constexpr limits::Range kRate{1.0, 1e5, false, "steps a second"};
constexpr limits::Range kSubsteps{1.0, 1000.0};
constexpr limits::Range kIterations{1.0, 100.0};
constexpr limits::Range kSlowSpeed{0.0, 1e3, false, "m/s"};
constexpr limits::Range kReach{-limits::kMaxPosition, limits::kMaxPosition, false, "m"};
// A <bone radius>, model units: as a skeleton's bone radius.
constexpr limits::Range kBoneRadius{0.0, limits::kMaxCoordinate, true, "model units"};
const char* const kSpeedUnits = "m/s (half the world's max_speed)";
const char* const kSpinUnits = "degrees/s (the world's max_spin)";

const std::vector<std::string> kTags = {"gravity", "ground",     "plane", "box",  "sphere",   "character",
                                        "projectile", "hit", "tone", "mode", "contract"};

struct Builder {
  Reader& r;
  const std::string& base;
  std::unique_ptr<Scene> scene;
  std::vector<std::string> broken;  // characters declared with errors: events naming them are skipped

  double max_speed() const { return limits::max_start_speed(scene->world.settings().max_speed); }
  double max_spin_degrees() const { return scene->world.settings().max_spin * kRadToDeg; }

  std::string resolve(const std::string& path) const {
    const std::filesystem::path p(path);
    return p.is_absolute() || base.empty() ? path : (std::filesystem::path(base) / p).string();
  }

  int find_character(Element& e, const char* attr) {
    const std::string id = e.text(attr, true);
    if (id.empty()) return -1;
    const auto& ids = scene->character_id;
    const auto it = std::find(ids.begin(), ids.end(), id);
    if (it == ids.end() && std::find(broken.begin(), broken.end(), id) != broken.end()) {
      return -2;  // its own errors were reported: the event is skipped silently
    }
    if (it == ids.end()) {
      e.error(e.value_loc(attr), "unknown character '" + id + "'" + did_you_mean(id, ids) +
                                     "; characters are declared before the events that name them");
      return -1;
    }
    return static_cast<int>(it - ids.begin());
  }

  void character(pugi::xml_node n) {
    const std::string id = n.attribute("id").value();
    if (!read_character(n)) broken.push_back(id);
  }

  bool read_character(pugi::xml_node n) {
    Element e(r, n, {"id", "model", "translate", "rotate", "scale", "velocity", "mode", "tone", "clip",
                     "clip_start"});
    const std::string id = e.text("id", true);
    if (!id.empty() && std::find(scene->character_id.begin(), scene->character_id.end(), id) !=
                           scene->character_id.end()) {
      e.error(e.value_loc("id"), "character id '" + id + "' is used twice; give each character its own id");
    }
    const std::string model = e.text("model", true, "../human.xml");
    CharacterDef def;
    def.body.translation = e.position("translate", Vec3(0.0));
    def.body.rotation = e.rotation("rotate");
    def.body.scale = e.number("scale", 1.0, limits::kScale);
    def.velocity = e.bounded("velocity", Vec3(0.0), max_speed(), kSpeedUnits);
    def.mode = e.choice("mode", {"physics", "kinematic"}, 0) == 0 ? Mode::physics : Mode::kinematic;
    def.tone = e.number("tone", 1.0, limits::kUnit);
    const std::string clip = e.text("clip", false);
    const double clip_start = e.number("clip_start", 0.0, limits::kTime);
    if (model.empty()) return false;
    Result<std::shared_ptr<const Rig>> rig = load_rig(resolve(model));
    if (!rig) {
      r.errors().add_from(e.value_loc("model"), "model=\"" + model + "\"", rig.errors());
      return false;
    }
    std::shared_ptr<const Clip> bound;
    if (!clip.empty()) {
      Result<std::shared_ptr<const Clip>> c = load_clip(resolve(clip), *rig.value());
      if (!c) {
        r.errors().add_from(e.value_loc("clip"), "clip=\"" + clip + "\"", c.errors());
      } else {
        bound = c.value();
      }
    }
    // Children: muscle commands and per-bone settings.
    const Rig& rr = *rig.value();
    struct Command { int muscle; double value; };
    struct BoneSet { int bone; double weight; };
    std::vector<Command> commands;
    std::vector<BoneSet> weights;
    def.radius.assign(rr.bone_count(), 0.0);
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      const std::string tag = c.name();
      if (tag == "contract") {
        Element ce(r, c, {"muscle", "value"});
        const std::string m = ce.text("muscle", true);
        const double v = ce.number("value", 1.0, limits::kUnit);
        ce.no_children();
        const int mi = m.empty() ? -1 : rr.muscle_index.find(m);
        if (!m.empty() && mi < 0) {
          ce.error(ce.value_loc("muscle"), "model '" + rr.name + "' has no muscle '" + m + "'" +
                                               did_you_mean(m, rr.muscle_id));
        }
        if (mi >= 0) commands.push_back({mi, v});
      } else if (tag == "bone") {
        Element be(r, c, {"id", "radius", "weight"});
        const std::string b = be.text("id", true);
        const double rad = be.number("radius", 0.0, kBoneRadius);
        const double w = be.number("weight", -1.0, limits::kUnit);
        be.no_children();
        const int bi = b.empty() ? -1 : rr.bone_index.find(b);
        if (!b.empty() && bi < 0) {
          be.error(be.value_loc("id"), "model '" + rr.name + "' has no bone '" + b + "'" +
                                           did_you_mean(b, rr.bone_id));
        }
        if (bi >= 0) {
          def.radius[bi] = rad;
          if (w >= 0.0) weights.push_back({bi, w});
        }
      } else {
        e.error(r.loc(c), "unknown element <" + tag + "> in <character>" +
                              did_you_mean(tag, {"contract", "bone"}) + "; it takes contract, bone");
      }
    }
    if (e.broken()) return false;
    Result<int> ci = scene->world.add_character(rig.value(), def);
    if (!ci) {
      for (const Diagnostic& d : ci.errors()) e.error(e.loc(), d.message);
      return false;
    }
    const int c = ci.value();
    Skeleton& sk = scene->world.skeleton(c);
    for (const Command& k : commands) {
      const Status s = sk.contract(k.muscle, k.value);
      SINEW_ASSERT(s.ok());
    }
    // Start settled in the commanded pose: activations reach their commands first.
    sk.update(1e3);
    if (bound) {
      const Status s = sk.play(bound, clip_start);
      SINEW_ASSERT(s.ok());
    }
    sk.update(0.0);
    scene->world.reset_pose(c);
    // Weights in file order: a later, inner chain overrides the chain it lies in.
    for (const BoneSet& w : weights) {
      const Status s = scene->world.set_chain_weight(c, w.bone, w.weight);
      SINEW_ASSERT(s.ok());
    }
    scene->character_id.push_back(id);
    scene->character_loc.push_back(e.loc());  // (for a runaway's place: advance_scene)
    return true;
  }

  void projectile(pugi::xml_node n) {
    Element e(r, n, {"id", "shape", "radius", "half", "mass", "position", "rotate", "velocity",
                     "angular_velocity", "friction", "restitution"});
    BodyDef d;
    const std::string id = e.text("id", false);
    d.kind = e.choice("shape", {"sphere", "box"}, 0) == 0 ? BodyDef::Kind::sphere : BodyDef::Kind::box;
    if (d.kind == BodyDef::Kind::sphere) {
      d.radius = e.number("radius", 0.1, limits::kBodySize);
      if (e.has("half")) e.error(e.value_loc("half"), "a sphere takes radius, not half; or set shape=\"box\"");
    } else {
      d.half = e.extents("half", Vec3(0.1), true, limits::kBodySize);
      if (e.has("radius")) e.error(e.value_loc("radius"), "a box takes half (extents), not radius");
    }
    d.mass = e.number("mass", 1.0, limits::kMass, true);
    d.position = e.position("position", Vec3(0.0), true);
    d.rotation = e.rotation("rotate");
    d.velocity = e.bounded("velocity", Vec3(0.0), max_speed(), kSpeedUnits);
    d.angular_velocity = e.bounded("angular_velocity", Vec3(0.0), max_spin_degrees(), kSpinUnits) * kDegToRad;
    d.friction = e.number("friction", 0.5, limits::kFriction);
    d.restitution = e.number("restitution", 0.0, limits::kUnit);
    e.no_children();
    if (e.broken()) return;
    Result<int> p = scene->world.add_body(d);
    if (!p) {
      for (const Diagnostic& x : p.errors()) e.error(e.loc(), x.message);
      return;
    }
    scene->projectile_id.push_back(id.empty() ? "projectile" + std::to_string(p.value()) : id);
    scene->projectile_loc.push_back(e.loc());
  }

  void event(pugi::xml_node n, const std::string& tag) {
    SceneEvent ev;
    if (tag == "hit") {
      Element e(r, n, {"time", "character", "bone", "point", "impulse"});
      ev.kind = SceneEvent::Kind::hit;
      ev.time = e.number("time", 0.0, limits::kTime);
      ev.character = find_character(e, "character");
      const std::string bone = e.text("bone", true);
      ev.at_point = e.has("point");
      ev.point = e.position("point", Vec3(0.0));
      ev.impulse = e.bounded("impulse", Vec3(0.0), limits::kMaxImpulse, "N s", true);
      if (ev.character >= 0 && !bone.empty()) {
        const Rig& rr = scene->world.skeleton(ev.character).rig();
        ev.bone = rr.bone_index.find(bone);
        if (ev.bone < 0) {
          e.error(e.value_loc("bone"), "character has no bone '" + bone + "'" + did_you_mean(bone, rr.bone_id));
        }
      }
      e.no_children();
      if (!e.broken() && ev.character >= 0) scene->events.push_back(ev);
    } else if (tag == "tone") {
      Element e(r, n, {"time", "character", "value", "fade"});
      ev.kind = SceneEvent::Kind::tone;
      ev.time = e.number("time", 0.0, limits::kTime);
      ev.character = find_character(e, "character");
      ev.value = e.number("value", 0.0, limits::kUnit, true);
      ev.fade = e.number("fade", 0.0, limits::kTime);
      e.no_children();
      if (!e.broken() && ev.character >= 0) scene->events.push_back(ev);
    } else if (tag == "mode") {
      Element e(r, n, {"time", "character", "value"});
      ev.kind = SceneEvent::Kind::mode;
      ev.time = e.number("time", 0.0, limits::kTime);
      ev.character = find_character(e, "character");
      if (!e.has("value")) e.error(e.loc(), "<mode> needs value=\"physics\" or value=\"kinematic\"");
      ev.mode = e.choice("value", {"physics", "kinematic"}, 0) == 0 ? Mode::physics : Mode::kinematic;
      e.no_children();
      if (!e.broken() && ev.character >= 0) scene->events.push_back(ev);
    } else {
      Element e(r, n, {"time", "character", "muscle", "value"});
      ev.kind = SceneEvent::Kind::contract;
      ev.time = e.number("time", 0.0, limits::kTime);
      ev.character = find_character(e, "character");
      const std::string m = e.text("muscle", true);
      ev.value = e.number("value", 1.0, limits::kUnit);
      if (ev.character >= 0 && !m.empty()) {
        const Rig& rr = scene->world.skeleton(ev.character).rig();
        ev.muscle = rr.muscle_index.find(m);
        if (ev.muscle < 0) {
          e.error(e.value_loc("muscle"), "character has no muscle '" + m + "'" + did_you_mean(m, rr.muscle_id));
        }
      }
      e.no_children();
      if (!e.broken() && ev.character >= 0) scene->events.push_back(ev);
    }
  }
};

}  // namespace

Result<std::unique_ptr<Scene>> parse_scene(std::string_view text, const std::string& source,
                                           const std::string& base_dir, double rate,
                                           std::optional<Solver> solver) {
  Errors errors{source, {}};
  Reader r(text, errors);
  pugi::xml_node root = r.parse();
  if (!root) return errors.sorted();

  // First the world's settings, which the world is built with.
  PhysicsSettings set;
  Element top(r, root, {"name", "version", "duration", "rate", "substeps", "iterations",
                        "min_iterations", "slow_speed", "self_collision", "solver"});
  const std::string name = top.text("name", false);
  if (pugi::xml_attribute v = root.attribute("version"); v && std::strcmp(v.value(), "1") != 0) {
    top.error(r.value_loc(v), "version=\"" + std::string(v.value()) + "\" is not supported; this sinew reads version=\"1\"");
  }
  const double duration = top.number("duration", 2.0, kDuration);
  set.step = 1.0 / top.number("rate", 240.0, kRate);
  if (rate > 0.0) set.step = 1.0 / rate;
  const double substeps = top.number("substeps", set.substeps, kSubsteps);
  const double iterations = top.number("iterations", set.iterations, kIterations);
  const double min_iterations = top.number("min_iterations", set.min_iterations, kIterations);
  set.slow_speed = top.number("slow_speed", set.slow_speed, kSlowSpeed);
  if (substeps != std::floor(substeps)) top.error(top.value_loc("substeps"), "substeps must be a whole number");
  const bool whole = iterations == std::floor(iterations);
  if (!whole) top.error(top.value_loc("iterations"), "iterations must be a whole number");
  if (min_iterations != std::floor(min_iterations)) {
    top.error(top.value_loc("min_iterations"), "min_iterations must be a whole number");
  } else if (whole && min_iterations > iterations) {
    top.error(top.value_loc("min_iterations"),
              "min_iterations (" + format_number(min_iterations) + ") is more than iterations (" +
                  format_number(iterations) + "); make it at most that, or equal to use every pass in every step");
  }
  set.substeps = static_cast<int>(substeps);
  set.iterations = static_cast<int>(iterations);
  set.min_iterations = static_cast<int>(min_iterations);
  set.self_collision = top.flag("self_collision", false);
  set.solver = top.choice("solver", {"xpbd", "articulated"}, 1) == 0 ? Solver::xpbd : Solver::articulated;
  if (solver) set.solver = *solver;
  SourceLoc gravity_at, ground_at;
  for (pugi::xml_node n : root.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string tag = n.name();
    if (tag == "gravity" || tag == "ground") {
      // One of each: a second would silently replace the first.
      SourceLoc& first = tag == "gravity" ? gravity_at : ground_at;
      if (first.line > 0) {
        top.error(r.loc(n), "a second <" + tag + "> (the first is on line " + std::to_string(first.line) +
                                "); a scene takes one: merge them");
        continue;
      }
      first = r.loc(n);
      if (tag == "gravity") {
        Element e(r, n, {"value"});
        set.gravity = e.bounded("value", set.gravity, limits::kMaxGravity, "m/s^2", true);
        e.no_children();
      } else {
        Element e(r, n, {"height", "friction", "enabled"});
        set.ground = e.flag("enabled", true);
        set.ground_height = e.number("height", 0.0, kReach);
        set.ground_friction = e.number("friction", set.ground_friction, limits::kFriction);
        e.no_children();
      }
    } else if (std::find(kTags.begin(), kTags.end(), tag) == kTags.end()) {
      top.error(r.loc(n), "unknown element <" + tag + "> in <scene>" + did_you_mean(tag, kTags) +
                              "; it takes " + text::join(kTags));
    }
  }

  Builder b{r, base_dir, std::make_unique<Scene>(set), {}};
  b.scene->name = name;
  b.scene->source = source;
  b.scene->duration = duration;
  for (pugi::xml_node n : root.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string tag = n.name();
    if (tag == "plane") {
      Element e(r, n, {"normal", "offset", "friction"});
      PlaneShape p;
      p.normal = e.vec("normal", p.normal, true, true);
      p.offset = e.number("offset", 0.0, kReach);
      p.friction = e.number("friction", p.friction, limits::kFriction);
      p.normal = safe_normalize(p.normal).value_or(Vec3(0, 1, 0));  // glm's over- and underflows
      e.no_children();
      if (!e.broken()) b.scene->world.add_plane(p);
    } else if (tag == "box") {
      Element e(r, n, {"center", "half", "rotate", "friction"});
      BoxShape x;
      x.center = e.position("center", x.center, true);
      x.half = e.extents("half", x.half, true, limits::kColliderSize);
      x.rotation = e.rotation("rotate");
      x.friction = e.number("friction", x.friction, limits::kFriction);
      e.no_children();
      if (!e.broken()) b.scene->world.add_box(x);
    } else if (tag == "sphere") {
      Element e(r, n, {"center", "radius", "friction"});
      SphereShape s;
      s.center = e.position("center", s.center, true);
      s.radius = e.number("radius", s.radius, limits::kColliderSize, true);
      s.friction = e.number("friction", s.friction, limits::kFriction);
      e.no_children();
      if (!e.broken()) b.scene->world.add_sphere(s);
    } else if (tag == "character") {
      b.character(n);
    } else if (tag == "projectile") {
      b.projectile(n);
    } else if (tag == "hit" || tag == "tone" || tag == "mode" || tag == "contract") {
      b.event(n, tag);
    }
  }
  if (!errors.list.empty()) return errors.sorted();
  std::stable_sort(b.scene->events.begin(), b.scene->events.end(),
                   [](const SceneEvent& x, const SceneEvent& y) { return x.time < y.time; });
  return std::move(b.scene);
}

Result<std::unique_ptr<Scene>> load_scene(const std::string& path, double rate,
                                          std::optional<Solver> solver) {
  Result<std::string> text = read_text_file(path);
  if (!text) return text.errors();
  return parse_scene(text.value(), path, std::filesystem::path(path).parent_path().string(), rate,
                     solver);
}

}  // namespace sinew
