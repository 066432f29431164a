#include "depthcue/stimuli/digest.hpp"

#include <bit>
#include <fmt/format.h>

namespace depthcue::stimuli {

VoxelType VolumeData::type() const {
  switch (voxels.index()) {
  case 0:
    return VoxelType::UInt8;
  case 1:
    return VoxelType::UInt16;
  default:
    return VoxelType::Float32;
  }
}

namespace {

// FNV-1a over the canonical serialisation described in digest.hpp. Values are split into
// bytes arithmetically, so the result does not depend on the host's byte order.
class Hasher {
public:
  void byte(std::uint8_t b) {
    hash_ ^= b;
    hash_ *= 0x100000001b3ULL;
  }
  // Unsigned integers little-endian, whatever the host.
  template <typename U>
  void unsignedBytes(U v) {
    for (std::size_t i = 0; i < sizeof(U); ++i) {
      byte(static_cast<std::uint8_t>(v >> (8 * i)));
    }
  }
  void u16(std::uint16_t v) { unsignedBytes(v); }
  void u32(std::uint32_t v) { unsignedBytes(v); }
  void u64(std::uint64_t v) { unsignedBytes(v); }
  // -0 and +0 are the same value (they compare equal and draw the same), so they hash alike:
  // adding +0.0 turns -0.0 into +0.0 and leaves every other value, NaN included, unchanged.
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v + 0.0)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v + 0.0f)); }
  void boolean(bool v) { byte(v ? 1 : 0); }
  void text(std::string_view s) {
    u64(s.size());
    for (char c : s) {
      byte(static_cast<std::uint8_t>(c));
    }
  }
  void vec3(const glm::dvec3& v) {
    f64(v.x);
    f64(v.y);
    f64(v.z);
  }
  void colour(const glm::vec4& c) {
    f32(c.r);
    f32(c.g);
    f32(c.b);
    f32(c.a);
  }
  // A scene item's fields in order, each by its type's rule above.
  void field(double v) { f64(v); }
  void field(bool v) { boolean(v); }
  void field(const std::string& s) { text(s); }
  void field(const glm::dvec3& v) { vec3(v); }
  void field(const glm::vec4& c) { colour(c); }
  template <typename... Fields>
  void fields(const Fields&... values) {
    (field(values), ...);
  }
  // A list: its length, then each item as `each` hashes it.
  template <typename T, typename Each>
  void list(const std::vector<T>& items, Each&& each) {
    u64(items.size());
    for (const T& item : items) {
      each(item);
    }
  }
  std::uint64_t value() const { return hash_; }

private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

void hashVolume(Hasher& h, const VolumeData& volume) {
  h.u64(volume.dims.x);
  h.u64(volume.dims.y);
  h.u64(volume.dims.z);
  h.vec3(volume.spacingMm);
  h.byte(static_cast<std::uint8_t>(volume.type()));
  std::visit(
      [&h](const auto& voxels) {
        h.u64(voxels.size());
        for (const auto v : voxels) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::uint8_t>) {
            h.byte(v);
          } else if constexpr (std::is_same_v<T, std::uint16_t>) {
            h.u16(v);
          } else {
            h.f32(v);
          }
        }
      },
      volume.voxels);
}

} // namespace

std::uint64_t volumeDigest(const VolumeData& volume) {
  Hasher h;
  h.text("depthcue-volume-v1");
  hashVolume(h, volume);
  return h.value();
}

std::uint64_t sceneDigest(const Scene& scene) {
  Hasher h;
  h.text("depthcue-scene-v1");
  h.text(scene.kind);
  h.list(scene.volumes, [&h](const VolumeInstance& v) {
    hashVolume(h, v.volume);
    h.fields(v.centreMm, v.spinAxis, v.spinDegPerS);
  });
  h.list(scene.polylines, [&h](const Polyline& line) {
    h.list(line.pointsMm, [&h](const glm::dvec3& p) { h.vec3(p); });
    h.fields(line.colour, line.widthMm, line.closed);
  });
  h.list(scene.boxes, [&h](const Box& b) { h.fields(b.centreMm, b.sizeMm, b.colour); });
  h.list(scene.rectangles, [&h](const Rectangle& r) {
    h.fields(r.centreMm, r.widthMm, r.heightMm, r.colour, r.filled);
  });
  h.list(scene.markers,
         [&h](const Marker& m) { h.fields(m.positionMm, m.sizeMm, m.colour, m.label); });
  return h.value();
}

std::string digestHex(std::uint64_t digest) {
  return fmt::format("{:016x}", digest);
}

} // namespace depthcue::stimuli
