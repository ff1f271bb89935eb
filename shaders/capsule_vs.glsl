#version 330 core
#include "common.glsl"
// Instanced capsules: one unit mesh (a sphere split at its equator into two caps) stretched
// per instance to radius r and cylinder length L, posed by the part's rotation.
layout(location = 0) in vec3 a_dir;      // unit direction from the cap's centre (local frame)
layout(location = 1) in float a_end;     // 0: the cap at the axis start, 1: at the end
layout(location = 2) in vec4 i_centre;   // xyz: capsule centre, w: radius
layout(location = 3) in vec4 i_axis_x;   // xyz: local x axis, w: cylinder length
layout(location = 4) in vec4 i_axis_y;   // xyz: local y axis, w: torso (0/1)
layout(location = 5) in vec4 i_axis_z;   // xyz: local z axis, w: emissive (0-1)
layout(location = 6) in vec4 i_colour;   // rgb: sRGB albedo, w: selected (0/1)

uniform mat4 u_view_proj;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_local;      // position in the capsule frame, z from -L/2 to L/2 (caps beyond)
flat out vec4 v_colour;
flat out vec3 v_flags; // torso, emissive, selected
flat out vec2 v_size;  // radius, length
out vec4 v_water;      // rgb: light added by the water on the way to the eye, a: transmittance

void main() {
  float r = i_centre.w, len = i_axis_x.w;
  vec3 local = a_dir * r + vec3(0.0, 0.0, (a_end - 0.5) * len);
  mat3 rot = mat3(i_axis_x.xyz, i_axis_y.xyz, i_axis_z.xyz);
  vec3 world = i_centre.xyz + rot * local;
  v_world = world;
  v_normal = rot * a_dir;
  v_local = local;
  v_colour = i_colour;
  v_flags = vec3(i_axis_y.w, i_axis_z.w, i_colour.w);
  v_size = vec2(r, len);
  vec3 to_p = world - u_eye;
  float dist = length(to_p);
  v_water = water_between(to_p / max(dist, 1e-4), dist);
  gl_Position = u_view_proj * vec4(world, 1.0);
}
