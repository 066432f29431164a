#version 450 core
// DVR + ISO, searching the iso crossing at every contributing step.
#define RAYCAST_IF_CLAUSE 0
#include "raycast_common.glsl"
#include "raycast_classify.glsl"
#include "raycast_shading.glsl"
#include "raycast_iso.glsl"
#include "raycast_dvr_iso.glsl"
