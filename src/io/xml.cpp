#include "sinew/xml.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <pugixml.hpp>

#include "sinew/skeleton.hpp"
#include "sinew/text.hpp"

namespace sinew {
namespace {

// A parsed XML document with the means to turn its pointers back into source positions.
class Document {
 public:
  Document(std::string_view text, std::string source)
      : source_(std::move(source)), buffer_(text), lines_(text) {
    // In-place parsing keeps every name and value at its original offset in buffer_.
    const pugi::xml_parse_result r = doc_.load_buffer_inplace(
        buffer_.data(), buffer_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!r) {
      if (r.status == pugi::status_no_document_element) {
        error({1, 1}, "the file has no XML element; expected a <skeleton> or <animation> document");
      } else {
        error(lines_.at(static_cast<std::size_t>(r.offset)),
              std::string("malformed XML: ") + r.description());
      }
    }
  }

  bool parsed() const { return errors_.empty(); }
  std::string root_name() const { return doc_.document_element().name(); }
  Diagnostics& errors() { return errors_; }
  const std::string& source() const { return source_; }

  void error(SourceLoc loc, std::string message) {
    errors_.push_back({source_, loc, std::move(message)});
  }

  SourceLoc loc_of(const char* p) const {
    if (p < buffer_.data() || p > buffer_.data() + buffer_.size()) return {};
    return lines_.at(static_cast<std::size_t>(p - buffer_.data()));
  }
  // An element's position is that of its '<'.
  SourceLoc loc(pugi::xml_node n) const {
    SourceLoc l = loc_of(n.name());
    if (l.column > 1) --l.column;
    return l;
  }
  SourceLoc loc(pugi::xml_attribute a) const { return loc_of(a.name()); }
  // A text node's position is that of its first non-blank character.
  SourceLoc text_loc(pugi::xml_node n) const {
    const char* p = n.value();
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    return loc_of(p);
  }
  SourceLoc value_loc(pugi::xml_attribute a) const {
    const SourceLoc l = loc_of(a.value());
    return l.line > 0 ? l : loc(a);
  }

  // The single root element, checked to be called name.
  pugi::xml_node root(const char* name) {
    pugi::xml_node root;
    for (pugi::xml_node n : doc_.children()) {
      if (n.type() == pugi::node_pcdata || n.type() == pugi::node_cdata) {
        error(text_loc(n), "unexpected text outside the root element");
      } else if (n.type() == pugi::node_element) {
        if (root) {
          error(loc(n), "a second root element <" + std::string(n.name()) +
                            ">; a file holds one <" + name + "> element");
        } else {
          root = n;
        }
      }
    }
    if (root && std::strcmp(root.name(), name) != 0) {
      error(loc(root), "expected root element <" + std::string(name) + ">, found <" +
                           root.name() + ">");
      return {};
    }
    return root;
  }

 private:
  std::string source_;
  std::string buffer_;       // parsed in place: names and values keep their offsets
  text::LineIndex lines_;    // over the caller's unmodified text
  pugi::xml_document doc_;
  Diagnostics errors_;
};

std::vector<std::string> names_of(std::initializer_list<const char*> list) {
  return std::vector<std::string>(list.begin(), list.end());
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Reads one element's attributes against its schema, reporting unknown, repeated, missing and
// malformed ones.
class Element {
 public:
  Element(Document& doc, pugi::xml_node node, std::initializer_list<const char*> known)
      : doc_(doc), node_(node), known_(names_of(known)) {
    const std::string tag = node.name();
    std::vector<std::string> seen;
    for (pugi::xml_attribute a : node.attributes()) {
      const std::string name = a.name();
      if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
        doc_.error(doc_.loc(a), "unknown attribute '" + name + "' on <" + tag + ">" +
                                    did_you_mean(name, known_) + "; it takes " + join(known_));
      } else if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
        doc_.error(doc_.loc(a), "attribute '" + name + "' is given twice on <" + tag + ">");
      }
      seen.push_back(name);
    }
  }

  SourceLoc loc() const { return doc_.loc(node_); }

  pugi::xml_attribute attr(const char* name, bool required, const char* example) {
    pugi::xml_attribute a = node_.attribute(name);
    if (!a && required) {
      doc_.error(loc(), "<" + std::string(node_.name()) + "> needs " + name + "=\"" + example + "\"");
    }
    return a;
  }

  Attr<std::string> id(const char* name, bool required) {
    Attr<std::string> out;
    out.loc = loc();
    if (pugi::xml_attribute a = attr(name, required, "...")) {
      out.value = a.value();
      out.loc = doc_.value_loc(a);
      if (out.value.empty()) doc_.error(out.loc, std::string(name) + " must not be empty");
    }
    return out;
  }

  void number(Attr<double>& out, const char* name, bool required = false) {
    if (pugi::xml_attribute a = attr(name, required, "0")) {
      out.loc = doc_.value_loc(a);
      if (const auto v = text::parse_number(a.value())) {
        out.value = *v;
      } else {
        doc_.error(out.loc, std::string(name) + "=\"" + a.value() + "\" is not a finite number");
      }
    } else {
      out.loc = loc();
    }
  }

  void optional_number(Attr<std::optional<double>>& out, const char* name) {
    out.loc = loc();
    if (pugi::xml_attribute a = attr(name, false, "0")) {
      out.loc = doc_.value_loc(a);
      if (const auto v = text::parse_number(a.value())) {
        out.value = *v;
      } else {
        doc_.error(out.loc, std::string(name) + "=\"" + a.value() + "\" is not a finite number");
      }
    }
  }

  void vector(Attr<std::optional<Vec3>>& out, const char* name, bool required) {
    out.loc = loc();
    if (pugi::xml_attribute a = attr(name, required, "x y z")) {
      out.loc = doc_.value_loc(a);
      if (const auto v = text::parse_vec3(a.value())) {
        out.value = *v;
      } else {
        doc_.error(out.loc, std::string(name) + "=\"" + a.value() +
                                "\" is not a vector: write three finite numbers, as \"0 1.5 0\"");
      }
    }
  }

  template <class E>
  void choice(Attr<E>& out, const char* name, std::initializer_list<std::pair<const char*, E>> options) {
    out.loc = loc();
    pugi::xml_attribute a = attr(name, false, "");
    if (!a) return;
    out.loc = doc_.value_loc(a);
    std::vector<std::string> names;
    for (const auto& [text, value] : options) {
      if (std::strcmp(a.value(), text) == 0) {
        out.value = value;
        return;
      }
      names.emplace_back(text);
    }
    doc_.error(out.loc, std::string(name) + "=\"" + a.value() + "\" is not one of " + join(names) +
                            did_you_mean(a.value(), names));
  }

  // Elements that take no children: anything inside is an error.
  void no_children() {
    for (pugi::xml_node c : node_.children()) {
      if (c.type() == pugi::node_element) {
        doc_.error(doc_.loc(c), "<" + std::string(node_.name()) + "> takes no child elements; found <" +
                                    c.name() + ">");
      } else if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
        doc_.error(doc_.text_loc(c), "unexpected text inside <" + std::string(node_.name()) + ">");
      }
    }
  }

 private:
  Document& doc_;
  pugi::xml_node node_;
  std::vector<std::string> known_;
};

// Visits the element children of node, reporting text and elements not in known.
template <class F>
void for_each_child(Document& doc, pugi::xml_node node, std::initializer_list<const char*> known, F&& f) {
  const std::vector<std::string> names = names_of(known);
  for (pugi::xml_node c : node.children()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      doc.error(doc.text_loc(c), "unexpected text inside <" + std::string(node.name()) + ">");
      continue;
    }
    if (c.type() != pugi::node_element) continue;
    const std::string tag = c.name();
    if (std::find(names.begin(), names.end(), tag) == names.end()) {
      doc.error(doc.loc(c), "unknown element <" + tag + "> in <" + node.name() + ">" +
                                did_you_mean(tag, names) + "; it takes " + join(names));
      continue;
    }
    f(c, tag);
  }
}

void read_version(Document& doc, Element& e) {
  if (pugi::xml_attribute a = e.attr("version", true, "1")) {
    if (text::parse_number(a.value()) != 1.0) {
      doc.error(doc.value_loc(a), "version=\"" + std::string(a.value()) +
                                      "\" is not supported; this sinew reads version=\"1\"");
    }
  }
}

}  // namespace

Result<std::string> read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Diagnostic{"", {}, "'" + path + "' is a directory, not a file"};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Diagnostic{"", {}, "cannot open '" + path + "': " + std::strerror(errno)};
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Diagnostic{"", {}, "cannot read '" + path + "': " + std::strerror(errno)};
  std::string text = ss.str();
  if (text.empty()) return Diagnostic{path, {}, "the file is empty; expected an XML document"};
  if (text.find('\0') != std::string::npos) {
    return Diagnostic{path, {}, "the file contains NUL bytes; it is not a UTF-8 XML text file (binary, or UTF-16?)"};
  }
  return text;
}

Result<std::string> xml_root_name(std::string_view text, const std::string& source) {
  Document doc(text, source);
  if (!doc.parsed()) return std::move(doc.errors());
  return doc.root_name();
}

Result<SkeletonDesc> parse_skeleton_xml(std::string_view text, const std::string& source) {
  Document doc(text, source);
  if (!doc.parsed()) return std::move(doc.errors());
  SkeletonDesc desc;
  desc.source = source;
  pugi::xml_node root = doc.root("skeleton");
  if (!root) return std::move(doc.errors());
  Element top(doc, root, {"name", "version"});
  desc.name = top.id("name", true);
  read_version(doc, top);
  for_each_child(doc, root, {"bone", "tendon", "muscle"}, [&](pugi::xml_node n, const std::string& tag) {
    if (tag == "bone") {
      Element e(doc, n, {"id", "parent", "start", "end"});
      BoneDesc b;
      b.loc = e.loc();
      b.id = e.id("id", true);
      b.parent = e.id("parent", false);
      e.vector(b.start, "start", false);
      Attr<std::optional<Vec3>> end;
      e.vector(end, "end", true);
      b.end.loc = end.loc;
      b.end.value = end.value.value_or(Vec3(0.0));
      e.no_children();
      desc.bones.push_back(std::move(b));
    } else if (tag == "tendon") {
      Element e(doc, n, {"id", "start", "end", "axis", "min_angle", "max_angle", "origin", "insertion"});
      TendonDesc t;
      t.loc = e.loc();
      t.id = e.id("id", true);
      t.start = e.id("start", true);
      t.end = e.id("end", true);
      e.vector(t.axis, "axis", false);
      e.number(t.min_angle, "min_angle");
      e.number(t.max_angle, "max_angle");
      e.number(t.origin, "origin");
      e.number(t.insertion, "insertion");
      e.no_children();
      desc.tendons.push_back(std::move(t));
    } else {
      Element e(doc, n, {"id", "bone", "tendon", "action", "radius", "bulge", "activation_time",
                         "deactivation_time"});
      MuscleDesc m;
      m.loc = e.loc();
      m.id = e.id("id", true);
      m.bone = e.id("bone", true);
      m.tendon = e.id("tendon", true);
      e.choice(m.action, "action", {{"flex", MuscleAction::flex}, {"extend", MuscleAction::extend}});
      e.number(m.radius, "radius");
      e.number(m.bulge, "bulge");
      e.number(m.activation_time, "activation_time");
      e.number(m.deactivation_time, "deactivation_time");
      e.no_children();
      desc.muscles.push_back(std::move(m));
    }
  });
  if (!doc.errors().empty()) return std::move(doc.errors());
  return desc;
}

Result<ClipDesc> parse_clip_xml(std::string_view text, const std::string& source) {
  Document doc(text, source);
  if (!doc.parsed()) return std::move(doc.errors());
  ClipDesc desc;
  desc.source = source;
  pugi::xml_node root = doc.root("animation");
  if (!root) return std::move(doc.errors());
  Element top(doc, root, {"name", "duration", "loop"});
  desc.loc = top.loc();
  desc.name = top.id("name", true);
  top.optional_number(desc.duration, "duration");
  top.choice(desc.loop, "loop", {{"true", true}, {"false", false}});
  for_each_child(doc, root, {"track"}, [&](pugi::xml_node n, const std::string&) {
    Element e(doc, n, {"muscle", "interpolation"});
    TrackDesc track;
    track.loc = e.loc();
    track.muscle = e.id("muscle", true);
    e.choice(track.interpolation, "interpolation",
             {{"linear", Interpolation::linear}, {"step", Interpolation::step}, {"smooth", Interpolation::smooth}});
    for_each_child(doc, n, {"key"}, [&](pugi::xml_node k, const std::string&) {
      Element ke(doc, k, {"time", "value"});
      KeyDesc key;
      key.loc = ke.loc();
      ke.number(key.time, "time", true);
      ke.number(key.value, "value", true);
      ke.no_children();
      track.keys.push_back(key);
    });
    desc.tracks.push_back(std::move(track));
  });
  if (!doc.errors().empty()) return std::move(doc.errors());
  return desc;
}

Result<std::shared_ptr<const Rig>> load_rig(const std::string& path) {
  Result<std::string> text = read_text_file(path);
  if (!text) return text.errors();
  Result<SkeletonDesc> desc = parse_skeleton_xml(text.value(), path);
  if (!desc) return desc.errors();
  return compile(desc.value());
}

Result<std::shared_ptr<const Clip>> load_clip(const std::string& path, const Rig& rig) {
  Result<std::string> text = read_text_file(path);
  if (!text) return text.errors();
  Result<ClipDesc> desc = parse_clip_xml(text.value(), path);
  if (!desc) return desc.errors();
  return compile_clip(desc.value(), rig);
}

Result<Skeleton> Skeleton::load(const std::string& path) {
  Result<std::shared_ptr<const Rig>> rig = load_rig(path);
  if (!rig) return rig.errors();
  return Skeleton(rig.value());
}

Result<Skeleton> Skeleton::parse(std::string_view xml, const std::string& source) {
  Result<SkeletonDesc> desc = parse_skeleton_xml(xml, source);
  if (!desc) return desc.errors();
  Result<std::shared_ptr<const Rig>> rig = compile(desc.value());
  if (!rig) return rig.errors();
  return Skeleton(rig.value());
}

}  // namespace sinew
