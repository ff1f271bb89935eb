#version 330 core
// Sand with baked ripples and dancing caustics (the body is sand.glsl).
#define EVQ_FRAGMENT
#include "common.glsl"
#include "sand.glsl"
