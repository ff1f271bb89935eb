#version 330 core
// The open water behind everything: a coarse grid over the screen whose vertices look up the
// water colour and light shafts of their view direction (both vary slowly across the view).
#include "common.glsl"

layout(location = 0) in vec2 a_ndc;
uniform mat4 u_inv_view_proj;
out vec3 v_colour;

void main() {
  vec4 a = u_inv_view_proj * vec4(a_ndc, -1.0, 1.0);
  vec4 b = u_inv_view_proj * vec4(a_ndc, 1.0, 1.0);
  vec3 d = normalize(b.xyz / b.w - a.xyz / a.w);
  v_colour = water_colour(d) + light_shafts(d, 60.0);
  gl_Position = vec4(a_ndc, 1.0, 1.0);
}
