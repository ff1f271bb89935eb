#pragma once
// A capsule as one instance record of the capsule shader: five vec4 attributes
// (shaders/capsule_vs.glsl, i_centre to i_colour). Plain floats, no GL, so the layout the
// shader reads is tested without a window.
#include "scene/scene.h"

namespace evo {

inline constexpr int kFloatsPerInstance = 20;

// Writes c's record to out[0, kFloatsPerInstance): the centre and radius; the x axis and the
// cylinder length; the y axis and the torso flag; the z axis (the capsule's axis) and the
// glow; the sRGB colour and `selected` (the brightened rim of the chosen one in a crowd).
void pack_capsule_instance(const SceneCapsule& c, bool selected, float* out);

}  // namespace evo
