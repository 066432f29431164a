#pragma once

// Inline protocol XML for tests. ProtocolXml{} is a small valid depth-discrimination protocol
// (monitor-2d.xml, two depth levels, four shuffled repetitions, a model observer); a test
// changes the attributes and elements its case is about and leaves the rest, so each test
// shows only what its protocol has of its own:
//
//   ProtocolXml{}.display("small.xml").set("exposure", "durationMs", "33").text()
//
// The default text is laid out as protocol_validation_test.cpp's line and column numbers
// expect: one element a line, levels and keys on their parent's line.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace depthcue::test {

// One XML element: a name, attributes in order, children. Written on one line when it has no
// children or `inlineChildren`, else with each child on a line of its own, indented.
struct XmlElement {
  XmlElement() = default;
  XmlElement(std::string elementName,
             std::vector<std::pair<std::string, std::string>> elementAttributes = {},
             std::vector<XmlElement> elementChildren = {}, bool childrenInline = false)
      : name(std::move(elementName)), attributes(std::move(elementAttributes)),
        children(std::move(elementChildren)), inlineChildren(childrenInline) {}

  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlElement> children;
  bool inlineChildren = false;
  // When not empty, written instead of the element, as given (XML laid out by hand).
  std::string verbatim;

  // Sets `attribute`: its value where it is there, else appended.
  XmlElement& set(const std::string& attribute, std::string value);
  XmlElement& add(XmlElement child);
  // The first child named `childName`; throws std::invalid_argument where there is none.
  XmlElement& child(const std::string& childName);
  // The element's lines at `depth` (two spaces of indent a level), each ending in '\n'.
  std::string text(int depth) const;
};

// An element of hand-laid-out XML named `name` (for its place among the protocol's elements).
XmlElement verbatimElement(std::string name, std::string xml);

// <psychometric shape="gauss" mu sigma guess="0.5" lapse/>.
XmlElement psychometric(const std::string& mu, const std::string& sigma, const std::string& lapse);
// <reaction-time distribution="log-normal" medianMs spread/>.
XmlElement reactionTime(const std::string& medianMs, const std::string& spread);
// <model-observer display seed> with its answer (psychometric, accuracy) and reaction time.
XmlElement modelObserver(const std::string& display, const std::string& seed, XmlElement answer,
                         XmlElement reactionTimes);

class ProtocolXml {
public:
  ProtocolXml();

  // The element at `path`: element names below the root separated by '/' ("design",
  // "model-observer/psychometric"), the first of its name at each step; "" is the root.
  // Throws std::invalid_argument where there is none.
  XmlElement& at(const std::string& path);
  ProtocolXml& set(const std::string& path, const std::string& attribute, std::string value);
  // Removes the element at `path`.
  ProtocolXml& drop(const std::string& path);
  // Puts `element` among the root's children at its place in the schema's order (experiment,
  // display, conditions, design, adaptive, practice, screens, exposure, responses, seed,
  // model-observer), replacing the first of its name. Other names go last.
  ProtocolXml& put(XmlElement element);

  // Shorthands for what tests change most.
  ProtocolXml& name(std::string protocolName) { return set("", "name", std::move(protocolName)); }
  ProtocolXml& display(std::string file) { return set("display", "file", std::move(file)); }
  // The experiment's controller and its parameters (name, value), replacing the default's.
  ProtocolXml& experiment(const std::string& controller,
                          const std::vector<std::pair<std::string, std::string>>& parameters);
  // <conditions> of one factor with these levels.
  ProtocolXml& levels(const std::string& factor, const std::vector<std::string>& values);
  // <design repetitions order>, in place of an <adaptive>.
  ProtocolXml& design(const std::string& repetitions, const std::string& order);
  // <adaptive interleave> of these track elements (each a line as given), in place of the
  // <design> and the <conditions>.
  ProtocolXml& adaptive(const std::string& interleave, const std::vector<std::string>& tracks);
  // The model observers, replacing the default's.
  ProtocolXml& modelObservers(const std::vector<XmlElement>& observers);

  std::string text() const;
  // Writes text() to `file` and returns `file`.
  std::filesystem::path writeTo(const std::filesystem::path& file) const;

private:
  // Removes the root's children named `name`, if any.
  void removeAll(const std::string& name);

  XmlElement root_;
};

// The display files shipped with depthcue (protocols/displays), where the default protocol's
// monitor-2d.xml is.
std::filesystem::path bundledDisplays();

} // namespace depthcue::test
