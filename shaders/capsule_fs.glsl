#version 330 core
// Lit capsules in water: wrapped sun light, caustics dancing on the upper side, a sky-to-sand
// ambient, a wet highlight and a rim of scattered light; the torso wears spots and a stripe.
#define EVQ_FRAGMENT
#include "common.glsl"

in vec3 v_world;
in vec3 v_normal;
in vec3 v_local;
flat in vec4 v_colour;
flat in vec3 v_flags;
flat in vec2 v_size;
in vec4 v_water;
out vec4 frag;

// Torso markings: a darker stripe along the local +y side and a ring of light spots.
float torso_marks(vec3 local, vec3 n_local, float r, float len) {
  float stripe = smoothstep(0.55, 0.8, n_local.y);
  float around = atan(n_local.x, n_local.y);  // angle about the capsule axis
  vec2 q = vec2(around * 2.2, local.z / max(r, 1e-3) * 1.6);
  vec2 cell = floor(q), f = fract(q) - 0.5;
  float pick = texture(u_noise, (cell + 0.5) / 29.0).r;  // which cells hold a spot
  float spot = pick > 0.5 ? 1.0 - smoothstep(0.18, 0.28, length(f)) : 0.0;
  return clamp(stripe * 0.55 - spot * 0.6, -0.6, 0.6);
}

void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  vec3 albedo = srgb_to_linear(v_colour.rgb);
  float torso = v_flags.x, emissive = v_flags.y, selected = v_flags.z;

  if (torso > 0.5) {
    vec3 n_local = normalize(v_local - vec3(0.0, 0.0, clamp(v_local.z, -0.5 * v_size.y, 0.5 * v_size.y)));
    float m = torso_marks(v_local, n_local, v_size.x, v_size.y);
    albedo = m > 0.0 ? albedo * (1.0 - m) : mix(albedo, vec3(0.95, 0.92, 0.85), -m);
  }

  float wrap = max((dot(n, kSunDir) + 0.35) / 1.35, 0.0);
  vec3 ambient = mix(vec3(0.10, 0.09, 0.07), vec3(0.10, 0.24, 0.30), 0.5 + 0.5 * n.y);
  float caustic = caustics(v_world) * max(n.y, 0.0);
  vec3 h = normalize(kSunDir + v);
  float spec = pow(max(dot(n, h), 0.0), 48.0) * 0.45;
  float fres = pow(1.0 - max(dot(n, v), 0.0), 3.0);
  vec3 rim = vec3(0.25, 0.55, 0.65) * fres * (0.35 + 0.5 * selected);

  vec3 lit = albedo * (ambient + kSunColour * wrap * 0.85 + kSunColour * caustic * 0.6) +
             kSunColour * spec + rim;
  // Light passing through a thin body: the back side glows a little in the body's colour.
  lit += albedo * 0.12 * max(-dot(n, kSunDir), 0.0);
  vec3 glow = albedo * (1.2 + 0.6 * fres);
  vec3 c = mix(lit, glow, emissive);

  frag = encode_output(c * v_water.a + v_water.rgb);
}
