#version 330 core
// The sand: a disc of rings around the camera, dense near it and sparse towards the fog, on
// the plane y = u_floor_y. Fog, shafts and the large-scale colour per vertex; texture work
// per fragment. Both sand programs use this shader, and `invariant` makes their depths equal
// bit for bit, so the second draw's depth test rejects what the first drew (renderer.cpp).
#include "common.glsl"

layout(location = 0) in vec2 a_polar;   // x: radius 0-1 (squared spacing), y: angle, rad
uniform mat4 u_view_proj;
uniform vec2 u_centre;                  // xz the disc is centred on
uniform float u_floor_y;
uniform float u_radius;                 // m

out vec3 v_world;
out vec4 v_water;                       // rgb: light added by the water, a: transmittance
out float v_macro;                      // large-scale albedo variation, 0-1
invariant gl_Position;

void main() {
  float r = u_radius * a_polar.x * a_polar.x;
  vec3 p = vec3(u_centre.x + r * cos(a_polar.y), u_floor_y, u_centre.y + r * sin(a_polar.y));
  vec3 to_p = p - u_eye;
  float dist = length(to_p);
  v_world = p;
  v_water = water_between(to_p / max(dist, 1e-4), dist);
  // Noise 41 m a tile, read at the mip level of this vertex's spacing (40 rings: dr =
  // u_radius x / 20; 64 spokes: 0.1 r), as a fragment's mipmap would, so it never aliases.
  float spacing = max(u_radius * a_polar.x / 20.0, 0.1 * r);
  v_macro = textureLod(u_noise, p.xz * (1.0 / 41.0), log2(max(spacing, 1e-3) * 256.0 / 41.0)).r;
  gl_Position = u_view_proj * vec4(p, 1.0);
}
