#include "sinew/io/xml_write.hpp"

#include <charconv>
#include <sstream>

#include <pugixml.hpp>

namespace sinew {
namespace {

// The shortest text that reads back as exactly x.
std::string number(double x) {
  if (x == 0) return "0";  // also -0, which reads back as 0 in every use
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, x).ptr;
  return std::string(buf, end);
}

std::string vec(const Vec3& v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

void set(pugi::xml_node n, const char* name, const std::string& value) {
  n.append_attribute(name).set_value(value.c_str());
}

std::string to_text(const pugi::xml_document& doc) {
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
  return out.str();
}

pugi::xml_document with_declaration() {
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  return doc;
}

}  // namespace

std::string write_skeleton_xml(const SkeletonDesc& d) {
  pugi::xml_document doc = with_declaration();
  pugi::xml_node root = doc.append_child("skeleton");
  set(root, "name", d.name.value);
  set(root, "version", "1");
  for (const BoneDesc& b : d.bones) {
    pugi::xml_node n = root.append_child("bone");
    set(n, "id", b.id.value);
    if (!b.parent.value.empty()) set(n, "parent", b.parent.value);
    if (b.start.value) set(n, "start", vec(*b.start.value));
    set(n, "end", vec(b.end.value));
    if (b.radius.value) set(n, "radius", number(*b.radius.value));
  }
  for (const TendonDesc& t : d.tendons) {
    pugi::xml_node n = root.append_child("tendon");
    set(n, "id", t.id.value);
    set(n, "start", t.start.value);
    set(n, "end", t.end.value);
    if (t.kind.value == DofKind::swing) set(n, "kind", "swing");
    if (t.kind.value == DofKind::twist) set(n, "kind", "twist");
    if (t.axis.value) set(n, "axis", vec(*t.axis.value));
    set(n, "min_angle", number(t.min_angle.value));
    set(n, "max_angle", number(t.max_angle.value));
    if (t.cone.value) set(n, "cone", number(*t.cone.value));
    set(n, "origin", number(t.origin.value));
    set(n, "insertion", number(t.insertion.value));
  }
  for (const MuscleDesc& m : d.muscles) {
    pugi::xml_node n = root.append_child("muscle");
    set(n, "id", m.id.value);
    set(n, "bone", m.bone.value);
    set(n, "tendon", m.tendon.value);
    set(n, "action", m.action.value == MuscleAction::flex ? "flex" : "extend");
    set(n, "radius", number(m.radius.value));
    set(n, "bulge", number(m.bulge.value));
    set(n, "activation_time", number(m.activation_time.value));
    set(n, "deactivation_time", number(m.deactivation_time.value));
  }
  return to_text(doc);
}

std::string write_clip_xml(const ClipDesc& d) {
  pugi::xml_document doc = with_declaration();
  pugi::xml_node root = doc.append_child("animation");
  set(root, "name", d.name.value);
  if (d.duration.value) set(root, "duration", number(*d.duration.value));
  set(root, "loop", d.loop.value ? "true" : "false");
  for (const TrackDesc& t : d.tracks) {
    pugi::xml_node n = root.append_child("track");
    set(n, "muscle", t.muscle.value);
    const char* kinds[] = {"linear", "step", "smooth"};
    set(n, "interpolation", kinds[static_cast<int>(t.interpolation.value)]);
    for (const KeyDesc& k : t.keys) {
      pugi::xml_node key = n.append_child("key");
      set(key, "time", number(k.time.value));
      set(key, "value", number(k.value.value));
    }
  }
  return to_text(doc);
}

}  // namespace sinew
