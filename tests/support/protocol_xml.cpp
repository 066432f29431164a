#include "protocol_xml.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string_view>

namespace depthcue::test {

namespace {

// The order of a protocol's elements in the schema (protocols/protocol.cpp's known list).
constexpr std::array<std::string_view, 11> kOrder = {
    "experiment", "display",  "conditions", "design", "adaptive",      "practice",
    "screens",    "exposure", "responses",  "seed",   "model-observer"};

std::size_t rankOf(const std::string& name) {
  return static_cast<std::size_t>(std::find(kOrder.begin(), kOrder.end(), name) - kOrder.begin());
}

// The attribute value with the characters that would end or break it written as entities.
std::string escaped(const std::string& value) {
  static const std::map<char, std::string> kEntities = {
      {'&', "&amp;"}, {'<', "&lt;"}, {'"', "&quot;"}};
  std::string out;
  for (const char c : value) {
    const auto entity = kEntities.find(c);
    out += entity == kEntities.end() ? std::string(1, c) : entity->second;
  }
  return out;
}

std::string openTag(const XmlElement& e) {
  std::string tag = "<" + e.name;
  for (const auto& [attribute, value] : e.attributes) {
    tag += " " + attribute + "=\"" + escaped(value) + "\"";
  }
  return tag;
}

// The element on one line, children included.
std::string inlineText(const XmlElement& e) {
  if (!e.verbatim.empty()) {
    return e.verbatim;
  }
  if (e.children.empty()) {
    return openTag(e) + "/>";
  }
  std::string text = openTag(e) + ">";
  for (const XmlElement& child : e.children) {
    text += inlineText(child);
  }
  return text + "</" + e.name + ">";
}

std::vector<XmlElement>::iterator findChild(XmlElement& parent, const std::string& name) {
  return std::find_if(parent.children.begin(), parent.children.end(),
                      [&](const XmlElement& c) { return c.name == name; });
}

} // namespace

XmlElement& XmlElement::set(const std::string& attribute, std::string value) {
  for (auto& [existing, old] : attributes) {
    if (existing == attribute) {
      old = std::move(value);
      return *this;
    }
  }
  attributes.emplace_back(attribute, std::move(value));
  return *this;
}

XmlElement& XmlElement::add(XmlElement child) {
  children.push_back(std::move(child));
  return *this;
}

XmlElement& XmlElement::child(const std::string& childName) {
  const auto found = findChild(*this, childName);
  if (found == children.end()) {
    throw std::invalid_argument("<" + name + "> has no child <" + childName + ">");
  }
  return *found;
}

std::string XmlElement::text(int depth) const {
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  if (!verbatim.empty() || children.empty() || inlineChildren) {
    return indent + inlineText(*this) + "\n";
  }
  std::string lines = indent + openTag(*this) + ">\n";
  for (const XmlElement& c : children) {
    lines += c.text(depth + 1);
  }
  return lines + indent + "</" + name + ">\n";
}

XmlElement verbatimElement(std::string name, std::string xml) {
  XmlElement e = XmlElement(std::move(name), {});
  e.verbatim = std::move(xml);
  return e;
}

XmlElement psychometric(const std::string& mu, const std::string& sigma, const std::string& lapse) {
  return XmlElement(
      "psychometric",
      {{"shape", "gauss"}, {"mu", mu}, {"sigma", sigma}, {"guess", "0.5"}, {"lapse", lapse}});
}

XmlElement reactionTime(const std::string& medianMs, const std::string& spread) {
  return XmlElement("reaction-time",
                    {{"distribution", "log-normal"}, {"medianMs", medianMs}, {"spread", spread}});
}

XmlElement modelObserver(const std::string& display, const std::string& seed, XmlElement answer,
                         XmlElement reactionTimes) {
  return XmlElement("model-observer", {{"display", display}, {"seed", seed}},
                    {std::move(answer), std::move(reactionTimes)});
}

ProtocolXml::ProtocolXml()
    : root_(XmlElement(
          "depthcue-protocol", {{"version", "1"}, {"name", "t"}},
          {XmlElement("experiment", {{"controller", "depth-discrimination"}},
                      {XmlElement("parameter", {{"name", "baseSizeMm"}, {"value", "40"}})}),
           XmlElement("display", {{"file", "monitor-2d.xml"}}),
           XmlElement("conditions", {},
                      {XmlElement("factor", {{"name", "depthMm"}},
                                  {XmlElement("level", {{"value", "50"}}),
                                   XmlElement("level", {{"value", "20"}})},
                                  true)}),
           XmlElement("design", {{"repetitions", "4"}, {"order", "shuffled"}}),
           XmlElement("exposure", {{"durationMs", "1000"}, {"after", "black"}}),
           XmlElement("responses", {},
                      {XmlElement("key", {{"response", "left"}, {"key", "Left"}}),
                       XmlElement("key", {{"response", "right"}, {"key", "Right"}})},
                      true),
           XmlElement("seed", {{"value", "42"}}),
           modelObserver("monitor-2d", "1", psychometric("20", "5", "0.01"),
                         reactionTime("800", "0.3"))})) {}

XmlElement& ProtocolXml::at(const std::string& path) {
  XmlElement* e = &root_;
  std::size_t from = 0;
  while (from < path.size()) {
    const std::size_t slash = std::min(path.find('/', from), path.size());
    e = &e->child(path.substr(from, slash - from));
    from = slash + 1;
  }
  return *e;
}

ProtocolXml& ProtocolXml::set(const std::string& path, const std::string& attribute,
                              std::string value) {
  at(path).set(attribute, std::move(value));
  return *this;
}

ProtocolXml& ProtocolXml::drop(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  XmlElement& parent = slash == std::string::npos ? root_ : at(path.substr(0, slash));
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto found = findChild(parent, name);
  if (found == parent.children.end()) {
    throw std::invalid_argument("<" + parent.name + "> has no child <" + name + ">");
  }
  parent.children.erase(found);
  return *this;
}

ProtocolXml& ProtocolXml::put(XmlElement e) {
  std::vector<XmlElement>& children = root_.children;
  if (const auto same = findChild(root_, e.name); same != children.end()) {
    *same = std::move(e);
    return *this;
  }
  const std::size_t rank = rankOf(e.name);
  const auto after = std::find_if(children.begin(), children.end(),
                                  [&](const XmlElement& c) { return rankOf(c.name) > rank; });
  children.insert(after, std::move(e));
  return *this;
}

ProtocolXml&
ProtocolXml::experiment(const std::string& controller,
                        const std::vector<std::pair<std::string, std::string>>& parameters) {
  XmlElement e = XmlElement("experiment", {{"controller", controller}});
  for (const auto& [name, value] : parameters) {
    e.add(XmlElement("parameter", {{"name", name}, {"value", value}}));
  }
  return put(std::move(e));
}

ProtocolXml& ProtocolXml::levels(const std::string& factor,
                                 const std::vector<std::string>& values) {
  XmlElement f = XmlElement("factor", {{"name", factor}}, {}, true);
  for (const std::string& v : values) {
    f.add(XmlElement("level", {{"value", v}}));
  }
  return put(XmlElement("conditions", {}, {std::move(f)}));
}

ProtocolXml& ProtocolXml::design(const std::string& repetitions, const std::string& order) {
  removeAll("adaptive");
  return put(XmlElement("design", {{"repetitions", repetitions}, {"order", order}}));
}

ProtocolXml& ProtocolXml::adaptive(const std::string& interleave,
                                   const std::vector<std::string>& tracks) {
  removeAll("design");
  removeAll("conditions");
  XmlElement a = XmlElement("adaptive", {{"interleave", interleave}});
  for (const std::string& track : tracks) {
    a.add(verbatimElement("track", track));
  }
  return put(std::move(a));
}

ProtocolXml& ProtocolXml::modelObservers(const std::vector<XmlElement>& observers) {
  removeAll("model-observer");
  root_.children.insert(root_.children.end(), observers.begin(), observers.end());
  return *this;
}

void ProtocolXml::removeAll(const std::string& name) {
  std::erase_if(root_.children, [&](const XmlElement& c) { return c.name == name; });
}

std::string ProtocolXml::text() const {
  return root_.text(0);
}

std::filesystem::path ProtocolXml::writeTo(const std::filesystem::path& file) const {
  std::ofstream(file, std::ios::binary) << text();
  return file;
}

std::filesystem::path bundledDisplays() {
  return std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "protocols" / "displays";
}

} // namespace depthcue::test
