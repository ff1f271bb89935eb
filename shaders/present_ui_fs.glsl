#version 330 core
// The scene scaled up to the window with the panels' layer over it (the body is present.glsl).
#define EVQ_UI_LAYER
#include "present.glsl"
