#version 330 core
// The sand: a disc of rings around the camera, dense near it and sparse towards the fog, on
// the plane y = u_floor_y. Fog and shafts per vertex; texture work per fragment.
#include "common.glsl"

layout(location = 0) in vec2 a_polar;   // x: radius 0-1 (squared spacing), y: angle, rad
uniform mat4 u_view_proj;
uniform vec2 u_centre;                  // xz the disc is centred on
uniform float u_floor_y;
uniform float u_radius;                 // m

out vec3 v_world;
out vec4 v_water;                       // rgb: light added by the water, a: transmittance

void main() {
  float r = u_radius * a_polar.x * a_polar.x;
  vec3 p = vec3(u_centre.x + r * cos(a_polar.y), u_floor_y, u_centre.y + r * sin(a_polar.y));
  vec3 to_p = p - u_eye;
  float dist = length(to_p);
  v_world = p;
  v_water = water_between(to_p / max(dist, 1e-4), dist);
  gl_Position = u_view_proj * vec4(p, 1.0);
}
