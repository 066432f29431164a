#include "depthcue/stimuli/scene_json.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/input_file.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/volume_loader.hpp"
#include "export_format.hpp"

#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace depthcue::stimuli {

namespace {

using nlohmann::json;

constexpr int kMaxSceneNesting = 64;

class SceneParser {
public:
  SceneParser(std::string file, std::string text)
      : file_(std::move(file)), text_(std::move(text)) {}

  LoadedScene parse() {
    checkNesting();
    json root;
    try {
      root = json::parse(text_);
    } catch (const json::parse_error& e) {
      throw InputError(fmt::format("not valid JSON: {}", shortMessage(e.what())),
                       SourceLocation{file_, static_cast<int>(lineOf(e.byte)), 0, ""});
    } catch (const json::exception& e) {
      // The parser's other errors (out_of_range.406: a number beyond double's range) carry
      // no place; a second, DOM-less pass learns where the parser stopped.
      throw InputError(fmt::format("not valid JSON: {}", withoutId(e.what())),
                       SourceLocation{file_, static_cast<int>(lineOf(failingByte())), 0, ""});
    }
    const json* sceneNode = &root;
    if (root.is_object() && root.contains("scene")) {
      sceneNode = &root["scene"];
    }
    if (!sceneNode->is_object()) {
      fail("scene", "must be an object");
    }
    LoadedScene loaded;
    const json& s = *sceneNode;
    loaded.scene.kind = string(s, "kind", "kind");
    if (s.contains("digest")) {
      loaded.digestInFile = string(s, "digest", "digest");
    }
    for (const auto& [i, v] : indexed(s, "volumes")) {
      // Voxels are not in the JSON; keep the shape so the scene's extent is known.
      VolumeInstance instance;
      const std::string at = fmt::format("volumes[{}]", i);
      instance.volume.dims = dims(v, at + ".dims");
      instance.volume.spacingMm = vec3(v, "spacingMm", at + ".spacingMm");
      instance.centreMm = vec3(v, "centreMm", at + ".centreMm");
      instance.spinAxis = vec3(v, "spinAxis", at + ".spinAxis");
      instance.spinDegPerS = number(v, "spinDegPerS", at + ".spinDegPerS");
      loaded.scene.volumes.push_back(std::move(instance));
      ++loaded.volumesWithoutVoxels;
    }
    for (const auto& [i, p] : indexed(s, "polylines")) {
      const std::string at = fmt::format("polylines[{}]", i);
      Polyline line;
      const json& points = member(p, "pointsMm", at + ".pointsMm");
      if (!points.is_array()) {
        fail(at + ".pointsMm", "must be an array of [x, y, z]");
      }
      for (std::size_t k = 0; k < points.size(); ++k) {
        line.pointsMm.push_back(vec3Value(points[k], fmt::format("{}.pointsMm[{}]", at, k)));
      }
      line.colour = colour(p, "colour", at + ".colour");
      line.widthMm = number(p, "widthMm", at + ".widthMm");
      line.closed = boolean(p, "closed", at + ".closed");
      loaded.scene.polylines.push_back(std::move(line));
    }
    for (const auto& [i, b] : indexed(s, "boxes")) {
      const std::string at = fmt::format("boxes[{}]", i);
      loaded.scene.boxes.push_back({vec3(b, "centreMm", at + ".centreMm"),
                                    vec3(b, "sizeMm", at + ".sizeMm"),
                                    colour(b, "colour", at + ".colour")});
    }
    for (const auto& [i, r] : indexed(s, "rectangles")) {
      const std::string at = fmt::format("rectangles[{}]", i);
      loaded.scene.rectangles.push_back(
          {vec3(r, "centreMm", at + ".centreMm"), number(r, "widthMm", at + ".widthMm"),
           number(r, "heightMm", at + ".heightMm"), colour(r, "colour", at + ".colour"),
           boolean(r, "filled", at + ".filled")});
    }
    for (const auto& [i, m] : indexed(s, "markers")) {
      const std::string at = fmt::format("markers[{}]", i);
      loaded.scene.markers.push_back(
          {vec3(m, "positionMm", at + ".positionMm"), number(m, "sizeMm", at + ".sizeMm"),
           colour(m, "colour", at + ".colour"), string(m, "label", at + ".label")});
    }
    if (!loaded.digestInFile.empty() && loaded.scene.volumes.empty()) {
      const std::string actual = digestHex(sceneDigest(loaded.scene));
      if (actual != loaded.digestInFile) {
        fail("digest", fmt::format("the file says {} but its content hashes to {} (edited by "
                                   "hand?)",
                                   loaded.digestInFile, actual));
      }
      loaded.digestVerified = true;
    }
    return loaded;
  }

private:
  // A scene is four levels deep; a document nested far deeper is not one, and parsing it
  // would build one object per level (a million levels took 300 MB under ASan). Brackets
  // inside strings do not count.
  void checkNesting() const {
    int depth = 0;
    int line = 1;
    bool inString = false;
    for (std::size_t i = 0; i < text_.size(); ++i) {
      const char c = text_[i];
      if (c == '\n') {
        ++line;
      } else if (inString) {
        if (c == '\\') {
          ++i; // the escaped character cannot end the string
        } else if (c == '"') {
          inString = false;
        }
      } else if (c == '"') {
        inString = true;
      } else if (c == '[' || c == '{') {
        if (++depth > kMaxSceneNesting) {
          throw InputError(
              fmt::format("not a scene: nested deeper than {} levels", kMaxSceneNesting),
              SourceLocation{file_, line, 0, ""});
        }
      } else if (c == ']' || c == '}') {
        --depth;
      }
    }
  }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(what, SourceLocation{file_, 0, 0, fmt::format("field '{}'", field)});
  }

  static std::string shortMessage(const std::string& what) {
    // "[json.exception.parse_error.101] parse error at line 3, column 1: syntax error ..."
    const auto colon = what.find(": ");
    return colon == std::string::npos ? what : what.substr(colon + 2);
  }

  // "[json.exception.out_of_range.406] number overflow parsing '1e400'" without the id.
  static std::string withoutId(const std::string& what) {
    const auto close = what.find("] ");
    return close == std::string::npos ? what : what.substr(close + 2);
  }

  // Where the parser fails on text_, from a SAX pass that builds nothing and is told the
  // position of the error; 0 (no line) should the text parse after all.
  std::size_t failingByte() const {
    struct Locator : nlohmann::json_sax<json> {
      std::size_t byte = 0;
      bool null() override { return true; }
      bool boolean(bool) override { return true; }
      bool number_integer(number_integer_t) override { return true; }
      bool number_unsigned(number_unsigned_t) override { return true; }
      bool number_float(number_float_t, const string_t&) override { return true; }
      bool string(string_t&) override { return true; }
      bool binary(binary_t&) override { return true; }
      bool start_object(std::size_t) override { return true; }
      bool key(string_t&) override { return true; }
      bool end_object() override { return true; }
      bool start_array(std::size_t) override { return true; }
      bool end_array() override { return true; }
      bool parse_error(std::size_t position, const std::string&,
                       const nlohmann::detail::exception&) override {
        byte = position;
        return false;
      }
    } locator;
    json::sax_parse(text_, &locator);
    return locator.byte;
  }

  std::size_t lineOf(std::size_t byte) const {
    std::size_t line = 1;
    for (std::size_t i = 0; i + 1 < byte && i < text_.size(); ++i) {
      line += text_[i] == '\n' ? 1 : 0;
    }
    return line;
  }

  const json& member(const json& object, const char* key, const std::string& field) const {
    if (!object.is_object()) {
      fail(field.substr(0, field.rfind('.')), "must be an object");
    }
    const auto it = object.find(key);
    if (it == object.end()) {
      fail(field, "required");
    }
    return *it;
  }

  std::vector<std::pair<std::size_t, const json&>> indexed(const json& object, const char* key) {
    std::vector<std::pair<std::size_t, const json&>> items;
    const auto it = object.find(key);
    if (it == object.end()) {
      return items; // an absent list is an empty one
    }
    if (!it->is_array()) {
      fail(key, "must be an array");
    }
    for (std::size_t i = 0; i < it->size(); ++i) {
      items.emplace_back(i, (*it)[i]);
    }
    return items;
  }

  double number(const json& object, const char* key, const std::string& field) const {
    const json& v = member(object, key, field);
    if (!v.is_number()) {
      fail(field, "must be a number");
    }
    return v.get<double>();
  }

  bool boolean(const json& object, const char* key, const std::string& field) const {
    const json& v = member(object, key, field);
    if (!v.is_boolean()) {
      fail(field, "must be true or false");
    }
    return v.get<bool>();
  }

  std::string string(const json& object, const char* key, const std::string& field) const {
    const json& v = member(object, key, field);
    if (!v.is_string()) {
      fail(field, "must be a string");
    }
    return v.get<std::string>();
  }

  glm::dvec3 vec3Value(const json& v, const std::string& field) const {
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
        !v[2].is_number()) {
      fail(field, "must be [x, y, z] numbers");
    }
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }

  // A volume's shape: three whole voxel counts, each at least 1, no more voxels in all than a
  // loaded volume may have (a cast of -1 or 2.5 would give a shape no file could hold).
  glm::u32vec3 dims(const json& object, const std::string& field) const {
    const json& v = member(object, "dims", field);
    const char* const shape = "must be three whole numbers of voxels, each at least 1";
    if (!v.is_array() || v.size() != 3) {
      fail(field, shape);
    }
    glm::u32vec3 dims{0, 0, 0};
    std::uint64_t count = 1;
    for (int i = 0; i < 3; ++i) {
      const json& n = v[static_cast<std::size_t>(i)];
      if (!n.is_number_unsigned() || n.get<std::uint64_t>() < 1 ||
          n.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max()) {
        fail(field, shape);
      }
      dims[i] = static_cast<std::uint32_t>(n.get<std::uint64_t>());
      // Compared by division: count * dims[i] itself could pass 2^64 and wrap.
      if (dims[i] > kMaxVolumeVoxels / count) {
        fail(field, fmt::format("{} x {} x {} voxels is more than the {} a volume may have",
                                v[0].dump(), v[1].dump(), v[2].dump(), kMaxVolumeVoxels));
      }
      count *= dims[i];
    }
    return dims;
  }

  glm::dvec3 vec3(const json& object, const char* key, const std::string& field) const {
    return vec3Value(member(object, key, field), field);
  }

  glm::vec4 colour(const json& object, const char* key, const std::string& field) const {
    const json& v = member(object, key, field);
    if (!v.is_array() || v.size() != 4) {
      fail(field, "must be [r, g, b, a]");
    }
    glm::vec4 c;
    for (int i = 0; i < 4; ++i) {
      if (!v[static_cast<std::size_t>(i)].is_number()) {
        fail(field, "must be [r, g, b, a] numbers");
      }
      c[i] = static_cast<float>(v[static_cast<std::size_t>(i)].get<double>());
    }
    return c;
  }

  std::string file_;
  std::string text_;
};

} // namespace

std::string sceneJson(const Scene& scene) {
  using namespace format;
  std::string out = "{\n";
  out += fmt::format("  \"kind\": {},\n", jsonString(scene.kind));
  out += fmt::format("  \"digest\": \"{}\",\n", digestHex(sceneDigest(scene)));
  out += jsonArray(
      "volumes", scene.volumes,
      [](const VolumeInstance& v) {
        return fmt::format("{{\"dims\": [{}, {}, {}], \"spacingMm\": {}, \"type\": \"{}\", "
                           "\"centreMm\": {}, \"spinAxis\": {}, \"spinDegPerS\": {}}}",
                           v.volume.dims.x, v.volume.dims.y, v.volume.dims.z,
                           vec3Json(v.volume.spacingMm), nrrdType(v.volume.type()),
                           vec3Json(v.centreMm), vec3Json(v.spinAxis), number(v.spinDegPerS));
      },
      false);
  out += jsonArray(
      "polylines", scene.polylines,
      [](const Polyline& p) {
        std::string points;
        for (std::size_t k = 0; k < p.pointsMm.size(); ++k) {
          points += (k == 0 ? "" : ", ") + vec3Json(p.pointsMm[k]);
        }
        return fmt::format(
            "{{\"pointsMm\": [{}], \"colour\": {}, \"widthMm\": {}, \"closed\": {}}}", points,
            colourJson(p.colour), number(p.widthMm), p.closed);
      },
      false);
  out += jsonArray(
      "boxes", scene.boxes,
      [](const Box& b) {
        return fmt::format("{{\"centreMm\": {}, \"sizeMm\": {}, \"colour\": {}}}",
                           vec3Json(b.centreMm), vec3Json(b.sizeMm), colourJson(b.colour));
      },
      false);
  out += jsonArray(
      "rectangles", scene.rectangles,
      [](const Rectangle& r) {
        return fmt::format("{{\"centreMm\": {}, \"widthMm\": {}, \"heightMm\": {}, "
                           "\"colour\": {}, \"filled\": {}}}",
                           vec3Json(r.centreMm), number(r.widthMm), number(r.heightMm),
                           colourJson(r.colour), r.filled);
      },
      false);
  out += jsonArray(
      "markers", scene.markers,
      [](const Marker& m) {
        return fmt::format("{{\"positionMm\": {}, \"sizeMm\": {}, \"colour\": {}, \"label\": {}}}",
                           vec3Json(m.positionMm), number(m.sizeMm), colourJson(m.colour),
                           jsonString(m.label));
      },
      true);
  out += "}\n";
  return out;
}

LoadedScene readSceneJson(const std::filesystem::path& path) {
  const SourceLocation where{path.string(), 0, 0, ""};
  return SceneParser(path.string(), readTextInput(path, where)).parse();
}

} // namespace depthcue::stimuli
