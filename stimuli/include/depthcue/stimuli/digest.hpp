#pragma once

// A stable 64-bit digest of a scene's content, recorded with every trial so results say
// exactly what was shown.
//
// Definition: 64-bit FNV-1a (offset basis 0xcbf29ce484222325, prime 0x100000001b3) over a
// canonical byte serialisation of the scene, never over memory (no addresses, no padding):
//   "depthcue-scene-v1", then kind, volumes, polylines, boxes, rectangles, markers, each list
//   as its element count followed by its elements, every field in declaration order.
//   Integers: little-endian u64 (counts, dims) or u8 (bools, voxel type); doubles: their
//   IEEE 754 binary64 bit pattern as little-endian u64; floats (colours, float voxels):
//   binary32 bit pattern as little-endian u32; u16 voxels: little-endian u16; strings: byte
//   count as u64, then the UTF-8 bytes.
// Any change of content, however small, changes the digest; equal content gives equal digests
// on every platform.

#include "depthcue/stimuli/scene.hpp"

#include <cstdint>
#include <string>

namespace depthcue::stimuli {

std::uint64_t sceneDigest(const Scene& scene);
std::uint64_t volumeDigest(const VolumeData& volume); // the same rules, over one volume alone

// 16 lower-case hexadecimal digits.
std::string digestHex(std::uint64_t digest);

} // namespace depthcue::stimuli
