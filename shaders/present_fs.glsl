#version 330 core
// The scene scaled up to the window (the body is present.glsl).
#include "present.glsl"
