#version 330 core
#define EVQ_FRAGMENT
#include "common.glsl"

in vec3 v_colour;
out vec4 frag;

void main() { frag = encode_output(v_colour); }
