#version 330 core
// Marine snow: specks drifting in a box that travels with the camera's target, so the water
// always has depth cues. Positions come from the vertex id alone (no buffers).
#include "common.glsl"

// Four values in [0, 1) from an integer: an LCG step then xor-shift-multiply rounds.
uint mix_bits(uint x) {
  x = x * 747796405u + 2891336453u;
  x ^= x >> 17;
  x *= 0xed5ad4bbu;
  x ^= x >> 11;
  x *= 0xac4c1b51u;
  x ^= x >> 15;
  return x;
}
vec4 hash4(uint i) {
  uint a = mix_bits(i), b = mix_bits(a), c = mix_bits(b), d = mix_bits(c);
  return vec4(uvec4(a, b, c, d) >> 8u) * (1.0 / 16777216.0);
}

uniform mat4 u_view_proj;
uniform vec3 u_centre;     // box centre (the camera's target)
uniform float u_box;       // box edge, m
uniform float u_viewport_h;

out float v_fade;

void main() {
  vec4 hs = hash4(uint(gl_VertexID));
  vec3 h = hs.xyz;
  float s = hs.w;
  // Slow drift down and along the current, plus a little wobble.
  vec3 drift = vec3(0.05, -0.03, 0.02) * u_time +
               0.1 * vec3(sin(u_time * 0.3 + 6.28 * s), 0.0, cos(u_time * 0.25 + 6.28 * h.x));
  vec3 p = u_centre + (fract(h + (drift - u_centre) / u_box) - 0.5) * u_box;
  vec4 clip = u_view_proj * vec4(p, 1.0);
  gl_Position = clip;
  float dist = length(p - u_eye);
  gl_PointSize = clamp((0.025 + 0.03 * s) * u_viewport_h / max(dist, 0.1), 1.0, 9.0);
  // Fade in the far part of the box and at its edges, so wrap-around never pops.
  vec3 e = abs(fract(h + (drift - u_centre) / u_box) - 0.5) * 2.0;
  float edge = 1.0 - smoothstep(0.75, 1.0, max(max(e.x, e.y), e.z));
  v_fade = edge * exp(-dist * kFogDensity * 1.5) * (0.4 + 0.6 * s);
}
