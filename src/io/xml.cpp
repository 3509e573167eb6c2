#include "sinew/io/xml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>

#include <pugixml.hpp>

#include "xml_source.hpp"

#include "sinew/core/skeleton.hpp"
#include "sinew/io/file.hpp"
#include "sinew/io/text.hpp"

namespace sinew {
namespace {

// What a malformed document most likely needs, by pugixml's status.
std::string xml_hint(pugi::xml_parse_status status) {
  switch (status) {
    case pugi::status_end_element_mismatch:
      return "a closing tag does not match the element it closes, or an element is never closed; "
             "check that each <element> has its </element> or ends with />";
    case pugi::status_unrecognized_tag:
    case pugi::status_bad_start_element:
      return "an element is cut short; check for a missing '>' or '/>' or a stray '<' "
             "(write &lt; for '<' inside a value)";
    case pugi::status_bad_attribute:
      return "an attribute is malformed; write name=\"value\", with both quotes";
    case pugi::status_bad_end_element:
      return "a closing tag is malformed; write </name>";
    case pugi::status_bad_comment:
      return "a comment is not closed; end it with -->";
    default:
      return "check the XML syntax here";
  }
}

// The offset of a character reference to code point 0 (&#0; or &#x0;), or npos.
std::size_t nul_reference(std::string_view text) {
  for (std::size_t at = text.find("&#"); at != std::string_view::npos; at = text.find("&#", at + 2)) {
    std::size_t i = at + 2;
    const bool hex = i < text.size() && (text[i] == 'x' || text[i] == 'X');
    if (hex) ++i;
    const std::size_t digits = i;
    while (i < text.size() && text[i] == '0') ++i;
    if (i > digits && i < text.size() && text[i] == ';') return at;
  }
  return std::string_view::npos;
}

// A parsed XML document with the means to turn its pointers back into source positions.
class Document : public detail::XmlSource {
 public:
  Document(std::string_view text, std::string source, Diagnostics& errors)
      : XmlSource(text), source_(std::move(source)), errors_(errors) {
    if (const std::optional<std::size_t> bad = detail::invalid_utf8(text)) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned char>(text[*bad]));
      error(lines_.at(*bad), std::string("byte ") + buf +
                                 " is not UTF-8; sinew reads UTF-8 files: save the file as UTF-8");
      return;
    }
    if (const std::size_t nul = nul_reference(text); nul != std::string_view::npos) {
      error(lines_.at(nul), "the character reference here stands for NUL, which XML does not allow");
      return;
    }
    // In-place parsing keeps every name and value at its original offset in buffer_. Fragment
    // mode keeps text outside the root element, so that it can be reported.
    const pugi::xml_parse_result r = doc_.load_buffer_inplace(
        buffer_.data(), buffer_.size(), pugi::parse_default | pugi::parse_fragment, pugi::encoding_utf8);
    if (r) {
      parsed_ = true;
    } else if (r.status == pugi::status_no_document_element) {
      error({1, 1}, "the file has no XML element; expected a <skeleton> or <animation> document");
    } else {
      error(lines_.at(static_cast<std::size_t>(r.offset)),
            std::string("malformed XML (") + r.description() + "): " + xml_hint(r.status));
    }
  }

  bool parsed() const { return parsed_; }
  const std::string& source() const { return source_; }
  std::size_t error_count() const { return errors_.size(); }

  void error(SourceLoc loc, std::string message) {
    errors_.push_back({source_, loc, std::move(message)});
  }

  // The single root element (null after reporting when there is none or several).
  pugi::xml_node root() {
    pugi::xml_node root = doc_.find_child([](pugi::xml_node n) { return n.type() == pugi::node_element; });
    if (!root) {
      error({1, 1}, "the file has no XML element; expected a <skeleton> or <animation> document");
      return {};
    }
    bool single = true;
    for (pugi::xml_node n : doc_.children()) {
      if (n.type() == pugi::node_pcdata || n.type() == pugi::node_cdata) {
        error(text_loc(n), "unexpected text outside the root element");
      } else if (n.type() == pugi::node_element && n != root && single) {
        error(loc(n), "a second root element <" + std::string(n.name()) +
                          ">; a file holds one root element");
        single = false;
      }
    }
    return single ? root : pugi::xml_node();
  }

  // The root element, checked to be called name.
  pugi::xml_node root(const char* name) {
    pugi::xml_node r = root();
    if (r && std::strcmp(r.name(), name) != 0) {
      error(loc(r), "expected root element <" + std::string(name) + ">, found <" + r.name() + ">");
      return {};
    }
    return r;
  }

 private:
  std::string source_;
  pugi::xml_document doc_;
  Diagnostics& errors_;
  bool parsed_ = false;
};

// Whether an ID is one printable word: no spaces or control characters (C0, DEL, C1).
bool plain_id(const char* s) {
  for (; *s != '\0'; ++s) {
    const auto c = static_cast<unsigned char>(*s);
    if (c <= 0x20 || c == 0x7F) return false;
    if (c == 0xC2 && static_cast<unsigned char>(s[1]) >= 0x80 && static_cast<unsigned char>(s[1]) <= 0x9F) {
      return false;
    }
  }
  return true;
}

// Reads one element's attributes against its schema, reporting unknown, repeated, missing and
// malformed ones; broken() tells whether any were reported.
class Element {
 public:
  Element(Document& doc, pugi::xml_node node, std::initializer_list<const char*> known)
      : doc_(doc), node_(node), known_(known.begin(), known.end()) {
    const std::string tag = node.name();
    std::vector<bool> seen(known_.size(), false);
    for (pugi::xml_attribute a : node.attributes()) {
      const std::string name = a.name();
      const auto k = std::find(known_.begin(), known_.end(), name);
      if (k == known_.end()) {
        const std::string hint = did_you_mean(name, known_);
        // A near miss ("prent") is probably the attribute meant, so its value counts as missing.
        typo_ |= !hint.empty();
        doc_.error(doc_.loc(a), "unknown attribute '" + name + "' on <" + tag + ">" + hint +
                                    "; it takes " + text::join(known_));
      } else if (seen[k - known_.begin()]) {
        doc_.error(doc_.loc(a), "attribute '" + name + "' is given twice on <" + tag + ">");
      } else {
        seen[k - known_.begin()] = true;
      }
    }
    first_error_ = doc.error_count();  // other unknown or repeated attributes leave the values usable
  }

  SourceLoc loc() const { return doc_.loc(node_); }
  // Whether a value read so far was missing or malformed.
  bool broken() const { return typo_ || doc_.error_count() > first_error_; }

  pugi::xml_attribute attr(const char* name, bool required, const char* example) {
    pugi::xml_attribute a = node_.attribute(name);
    if (!a && required) {
      doc_.error(loc(), "<" + std::string(node_.name()) + "> needs " + name + "=\"" + example + "\"");
    }
    return a;
  }

  // An ID (or a reference to one): a non-empty word.
  Attr<std::string> id(const char* name, bool required) {
    Attr<std::string> out;
    out.loc = loc();
    if (pugi::xml_attribute a = attr(name, required, "...")) {
      out.value = a.value();
      out.loc = doc_.value_loc(a);
      if (out.value.empty()) {
        doc_.error(out.loc, std::string(name) + " must not be empty");
      } else if (detail::invalid_utf8(out.value)) {
        doc_.error(out.loc, std::string(name) + " holds a character reference that is not a Unicode character");
      } else if (!plain_id(a.value())) {
        doc_.error(out.loc, std::string(name) + "=\"" + out.value +
                                "\" contains a space or control character; IDs are single words");
      }
    }
    return out;
  }

  // A free-form name: any text.
  Attr<std::string> text(const char* name) {
    Attr<std::string> out;
    out.loc = loc();
    if (pugi::xml_attribute a = attr(name, false, "")) {
      out.value = a.value();
      out.loc = doc_.value_loc(a);
      if (detail::invalid_utf8(out.value)) {
        doc_.error(out.loc, std::string(name) + " holds a character reference that is not a Unicode character");
      }
    }
    return out;
  }

  void number(Attr<double>& out, const char* name, bool required = false) {
    out.loc = loc();
    if (pugi::xml_attribute a = attr(name, required, "0")) {
      out.loc = doc_.value_loc(a);
      if (const auto v = text::parse_number(a.value())) {
        out.value = *v;
      } else {
        doc_.error(out.loc, std::string(name) + "=\"" + a.value() + "\" is not a finite number");
      }
    }
  }

  void optional_number(Attr<std::optional<double>>& out, const char* name) {
    out.loc = loc();
    if (!node_.attribute(name)) return;
    Attr<double> n{std::nan("")};
    number(n, name);
    out.loc = n.loc;
    if (!std::isnan(n.value)) out.value = n.value;  // unset when malformed (reported already)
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
    doc_.error(out.loc, std::string(name) + "=\"" + a.value() + "\" is not one of " + text::join(names) +
                            did_you_mean(a.value(), names));
  }

  // Reports any child element or text of an element that takes none.
  void no_children() {
    children({}, [](pugi::xml_node, const std::string&) {});
  }

  // Visits the element children, reporting text and elements not in known.
  template <class F>
  void children(std::initializer_list<const char*> known, F&& f) {
    const std::vector<std::string> names(known.begin(), known.end());
    for (pugi::xml_node c : node_.children()) {
      if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
        doc_.error(doc_.text_loc(c), "unexpected text inside <" + std::string(node_.name()) + ">");
        continue;
      }
      if (c.type() != pugi::node_element) continue;
      const std::string tag = c.name();
      if (std::find(names.begin(), names.end(), tag) == names.end()) {
        doc_.error(doc_.loc(c), "unknown element <" + tag + "> in <" + node_.name() + ">" +
                                    (names.empty() ? "; it takes no child elements"
                                                   : did_you_mean(tag, names) + "; it takes " + text::join(names)));
        continue;
      }
      f(c, tag);
    }
  }

 private:
  Document& doc_;
  pugi::xml_node node_;
  std::vector<std::string> known_;
  std::size_t first_error_ = 0;
  bool typo_ = false;
};

void read_version(Document& doc, Element& e) {
  if (pugi::xml_attribute a = e.attr("version", true, "1")) {
    if (std::strcmp(a.value(), "1") != 0) {
      doc.error(doc.value_loc(a), "version=\"" + std::string(a.value()) +
                                      "\" is not supported; this sinew reads version=\"1\"");
    }
  }
}

SkeletonDesc read_skeleton_body(Document& doc, pugi::xml_node root, const std::string& source) {
  SkeletonDesc desc;
  desc.source = source;
  Element top(doc, root, {"name", "version"});
  desc.name = top.text("name");  // compile() reports a missing name
  read_version(doc, top);
  top.children({"bone", "tendon", "muscle"}, [&](pugi::xml_node n, const std::string& tag) {
    if (tag == "bone") {
      Element e(doc, n, {"id", "parent", "start", "end", "radius"});
      BoneDesc b;
      b.loc = e.loc();
      b.id = e.id("id", true);
      b.parent = e.id("parent", false);
      e.vector(b.start, "start", false);
      Attr<std::optional<Vec3>> end;
      e.vector(end, "end", true);
      b.end.loc = end.loc;
      b.end.value = end.value.value_or(Vec3(0.0));
      e.optional_number(b.radius, "radius");
      b.broken = e.broken();
      e.no_children();
      desc.bones.push_back(std::move(b));
    } else if (tag == "tendon") {
      Element e(doc, n, {"id", "start", "end", "kind", "axis", "min_angle", "max_angle", "cone",
                         "origin", "insertion"});
      TendonDesc t;
      t.loc = e.loc();
      t.id = e.id("id", true);
      t.start = e.id("start", true);
      t.end = e.id("end", true);
      e.choice(t.kind, "kind", {{"bend", DofKind::bend}, {"swing", DofKind::swing}, {"twist", DofKind::twist}});
      if (t.kind.value != DofKind::bend) {  // a turn from rest, either way
        t.min_angle.value = -90.0;
        t.max_angle.value = 90.0;
      }
      e.vector(t.axis, "axis", false);
      e.optional_number(t.cone, "cone");
      e.number(t.min_angle, "min_angle");
      e.number(t.max_angle, "max_angle");
      e.number(t.origin, "origin");
      e.number(t.insertion, "insertion");
      t.broken = e.broken();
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
      m.broken = e.broken();
      e.no_children();
      desc.muscles.push_back(std::move(m));
    }
  });
  return desc;
}

ClipDesc read_clip_body(Document& doc, pugi::xml_node root, const std::string& source) {
  ClipDesc desc;
  desc.source = source;
  Element top(doc, root, {"name", "duration", "loop"});
  desc.loc = top.loc();
  desc.name = top.text("name");  // check_clip() reports a missing name
  top.optional_number(desc.duration, "duration");
  top.choice(desc.loop, "loop", {{"true", true}, {"false", false}});
  top.children({"track"}, [&](pugi::xml_node n, const std::string&) {
    Element e(doc, n, {"muscle", "interpolation"});
    TrackDesc track;
    track.loc = e.loc();
    track.muscle = e.id("muscle", true);
    track.broken = e.broken();  // only the muscle matters to the checks that follow
    e.choice(track.interpolation, "interpolation",
             {{"linear", Interpolation::linear}, {"step", Interpolation::step}, {"smooth", Interpolation::smooth}});
    e.children({"key"}, [&](pugi::xml_node k, const std::string&) {
      Element ke(doc, k, {"time", "value"});
      KeyDesc key;
      key.loc = ke.loc();
      ke.number(key.time, "time", true);
      ke.number(key.value, "value", true);
      key.broken = ke.broken();
      ke.no_children();
      track.keys.push_back(key);
    });
    desc.tracks.push_back(std::move(track));
  });
  return desc;
}

// Diagnostics in file order, as a reader of the file meets them.
Diagnostics sorted(Diagnostics d) {
  std::stable_sort(d.begin(), d.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::pair(a.loc.line, a.loc.column) < std::pair(b.loc.line, b.loc.column);
  });
  return d;
}

// The result of checking a description, with the reading errors found before it merged in.
template <class Out>
Result<Out> merge(Diagnostics reading, Result<Out> checked) {
  if (reading.empty()) return checked;
  if (!checked) reading.insert(reading.end(), checked.errors().begin(), checked.errors().end());
  return sorted(std::move(reading));
}

// The clip reader's half of read_skeleton_xml(), for compile_clip_xml() and parse_clip_xml().
std::optional<ClipDesc> read_clip_xml(std::string_view text, const std::string& source,
                                      Diagnostics& errors) {
  Document doc(text, source, errors);
  if (!doc.parsed()) return std::nullopt;
  pugi::xml_node root = doc.root("animation");
  if (!root) return std::nullopt;
  return read_clip_body(doc, root, source);
}

}  // namespace

std::optional<SkeletonDesc> read_skeleton_xml(std::string_view text, const std::string& source,
                                              Diagnostics& errors) {
  Document doc(text, source, errors);
  if (!doc.parsed()) return std::nullopt;
  pugi::xml_node root = doc.root("skeleton");
  if (!root) return std::nullopt;
  return read_skeleton_body(doc, root, source);
}


Result<CheckedXml> check_xml(std::string_view text, const std::string& source, const Rig* rig) {
  Diagnostics errors;
  Document doc(text, source, errors);
  if (!doc.parsed()) return errors;
  pugi::xml_node root = doc.root();
  if (!root) return errors;
  const std::string kind = root.name();
  CheckedXml out;
  if (kind == "skeleton") {
    SkeletonDesc desc = read_skeleton_body(doc, root, source);
    Result<std::shared_ptr<const Rig>> compiled = merge(std::move(errors), compile(desc));
    if (!compiled) return compiled.errors();
    out.rig = compiled.value();
  } else if (kind == "animation") {
    ClipDesc desc = read_clip_body(doc, root, source);
    if (rig != nullptr) {
      Result<std::shared_ptr<const Clip>> bound = merge(std::move(errors), compile_clip(desc, *rig));
      if (!bound) return bound.errors();
      out.bound = bound.value();
    } else {
      Diagnostics more = check_clip(desc);
      Result<ClipDesc> checked = more.empty() ? Result<ClipDesc>(desc) : Result<ClipDesc>(more);
      checked = merge(std::move(errors), std::move(checked));
      if (!checked) return checked.errors();
    }
    out.clip = std::move(desc);
  } else {
    return Diagnostic{source, doc.loc(root), "root element <" + kind + "> is neither <skeleton> nor <animation>"};
  }
  return out;
}
// Reads a description, then checks it with next; every error of both, in file order.
template <class Desc, class Out, class Next>
Result<Out> read_then(std::optional<Desc> (*read)(std::string_view, const std::string&, Diagnostics&),
                      std::string_view text, const std::string& source, Next next) {
  Diagnostics errors;
  std::optional<Desc> desc = read(text, source, errors);
  if (!desc) return errors;
  Result<Out> out = next(*desc);
  return merge(std::move(errors), std::move(out));
}

Result<std::shared_ptr<const Rig>> compile_skeleton_xml(std::string_view text, const std::string& source) {
  return read_then<SkeletonDesc, std::shared_ptr<const Rig>>(
      read_skeleton_xml, text, source, [](const SkeletonDesc& d) { return compile(d); });
}

Result<std::shared_ptr<const Clip>> compile_clip_xml(std::string_view text, const std::string& source,
                                                     const Rig& rig) {
  return read_then<ClipDesc, std::shared_ptr<const Clip>>(
      read_clip_xml, text, source, [&rig](const ClipDesc& d) { return compile_clip(d, rig); });
}

Result<ClipDesc> parse_clip_xml(std::string_view text, const std::string& source) {
  return read_then<ClipDesc, ClipDesc>(read_clip_xml, text, source,
                                       [](ClipDesc& d) -> Result<ClipDesc> { return std::move(d); });
}

Result<std::shared_ptr<const Rig>> load_rig(const std::string& path) {
  Result<std::string> text = read_text_file(path);
  if (!text) return text.errors();
  return compile_skeleton_xml(text.value(), path);
}

Result<std::shared_ptr<const Clip>> load_clip(const std::string& path, const Rig& rig) {
  Result<std::string> text = read_text_file(path);
  if (!text) return text.errors();
  return compile_clip_xml(text.value(), path, rig);
}

Result<Skeleton> load_skeleton(const std::string& path) {
  Result<std::shared_ptr<const Rig>> rig = load_rig(path);
  if (!rig) return rig.errors();
  return Skeleton(rig.value());
}

Result<Skeleton> parse_skeleton(std::string_view xml, const std::string& source) {
  Result<std::shared_ptr<const Rig>> rig = compile_skeleton_xml(xml, source);
  if (!rig) return rig.errors();
  return Skeleton(rig.value());
}

}  // namespace sinew
