#version 330 core
#define EVQ_FRAGMENT
#include "common.glsl"

in float v_fade;
out vec4 frag;

void main() {
  vec2 q = gl_PointCoord * 2.0 - 1.0;
  float a = exp(-dot(q, q) * 3.0) * v_fade;
  // Premultiplied and additive: specks only ever brighten the water.
  frag = vec4(vec3(0.55, 0.75, 0.75) * a * 0.55, a);
}
