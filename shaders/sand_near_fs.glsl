#version 330 core
// The sand around the creatures: sand.glsl plus their soft shadows and the selection ring.
#define EVQ_FRAGMENT
#define EVQ_SAND_NEAR
#include "common.glsl"
#include "sand.glsl"
