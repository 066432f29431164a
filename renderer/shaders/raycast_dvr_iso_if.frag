#version 450 core
// DVR + ISO with the study's if clause: search only where the sample exceeds the iso value.
#define RAYCAST_IF_CLAUSE 1
#include "raycast_common.glsl"
#include "raycast_classify.glsl"
#include "raycast_shading.glsl"
#include "raycast_iso.glsl"
#include "raycast_dvr_iso.glsl"
