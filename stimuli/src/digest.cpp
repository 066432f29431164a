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
  void u16(std::uint16_t v) {
    byte(static_cast<std::uint8_t>(v));
    byte(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      byte(static_cast<std::uint8_t>(v >> (8 * i)));
    }
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      byte(static_cast<std::uint8_t>(v >> (8 * i)));
    }
  }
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
  h.u64(scene.volumes.size());
  for (const VolumeInstance& v : scene.volumes) {
    hashVolume(h, v.volume);
    h.vec3(v.centreMm);
    h.vec3(v.spinAxis);
    h.f64(v.spinDegPerS);
  }
  h.u64(scene.polylines.size());
  for (const Polyline& line : scene.polylines) {
    h.u64(line.pointsMm.size());
    for (const glm::dvec3& p : line.pointsMm) {
      h.vec3(p);
    }
    h.colour(line.colour);
    h.f64(line.widthMm);
    h.boolean(line.closed);
  }
  h.u64(scene.boxes.size());
  for (const Box& box : scene.boxes) {
    h.vec3(box.centreMm);
    h.vec3(box.sizeMm);
    h.colour(box.colour);
  }
  h.u64(scene.rectangles.size());
  for (const Rectangle& r : scene.rectangles) {
    h.vec3(r.centreMm);
    h.f64(r.widthMm);
    h.f64(r.heightMm);
    h.colour(r.colour);
    h.boolean(r.filled);
  }
  h.u64(scene.markers.size());
  for (const Marker& m : scene.markers) {
    h.vec3(m.positionMm);
    h.f64(m.sizeMm);
    h.colour(m.colour);
    h.text(m.label);
  }
  return h.value();
}

std::string digestHex(std::uint64_t digest) {
  return fmt::format("{:016x}", digest);
}

} // namespace depthcue::stimuli
