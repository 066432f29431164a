#pragma once

// The scene data model: everything a stimulus shows, as plain data the renderer consumes.
// Lengths are millimetres in display coordinates: the screen is the plane z = 0, x to the
// viewer's right, y up, the viewer in front at z > 0 (so z < 0 is behind the screen).
// Colours are linear RGBA in [0, 1]. Nothing here depends on the renderer.

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <variant>
#include <vector>

namespace depthcue::stimuli {

enum class VoxelType : std::uint8_t { UInt8 = 1, UInt16 = 2, Float32 = 3 };

// A regular grid of scalar voxels, x fastest, then y, then z (index = x + nx·(y + ny·z)).
struct VolumeData {
  glm::u32vec3 dims{0, 0, 0};
  glm::dvec3 spacingMm{1.0, 1.0, 1.0}; // distance between voxel centres along x, y, z
  std::variant<std::vector<std::uint8_t>, std::vector<std::uint16_t>, std::vector<float>> voxels;

  VoxelType type() const;
  std::size_t voxelCount() const { return std::size_t{dims.x} * dims.y * dims.z; }
  glm::dvec3 extentMm() const { return glm::dvec3(dims) * spacingMm; }
};

// A volume placed in the scene: its centre, and a spin about an axis through that centre
// (animation is a function of time: angle(t) = spinDegPerS · t, right-handed about spinAxis).
struct VolumeInstance {
  VolumeData volume;
  glm::dvec3 centreMm{0.0, 0.0, 0.0};
  glm::dvec3 spinAxis{0.0, 1.0, 0.0}; // unit vector
  double spinDegPerS = 0.0;
};

// Connected line segments through `pointsMm`; `closed` joins the last point to the first.
struct Polyline {
  std::vector<glm::dvec3> pointsMm;
  glm::vec4 colour{1.0f, 1.0f, 1.0f, 1.0f};
  double widthMm = 1.0;
  bool closed = false;
};

// An axis-aligned solid box.
struct Box {
  glm::dvec3 centreMm{0.0, 0.0, 0.0};
  glm::dvec3 sizeMm{1.0, 1.0, 1.0};
  glm::vec4 colour{1.0f, 1.0f, 1.0f, 1.0f};
};

// A rectangle parallel to the screen (constant z), filled or drawn as its outline.
struct Rectangle {
  glm::dvec3 centreMm{0.0, 0.0, 0.0};
  double widthMm = 0.0;
  double heightMm = 0.0;
  glm::vec4 colour{1.0f, 1.0f, 1.0f, 1.0f};
  bool filled = true;
};

// A labelled point of interest (e.g. the start of the target branch), drawn as a highlight.
struct Marker {
  glm::dvec3 positionMm{0.0, 0.0, 0.0};
  double sizeMm = 1.0;
  glm::vec4 colour{1.0f, 0.0f, 0.0f, 1.0f};
  std::string label;
};

struct Scene {
  std::string kind; // "cylinder", "focus-squares", "rectangles", "branches"
  std::vector<VolumeInstance> volumes;
  std::vector<Polyline> polylines;
  std::vector<Box> boxes;
  std::vector<Rectangle> rectangles;
  std::vector<Marker> markers;
};

} // namespace depthcue::stimuli
