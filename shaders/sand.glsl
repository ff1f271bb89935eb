// The sand's fragment shader, shared by sand_fs.glsl (most of the floor) and sand_near_fs.glsl
// (EVQ_SAND_NEAR: the patch around the creatures, adding their shadows and the selection
// ring). Mesa's software renderer runs every branch under a mask, so a term skipped by an
// `if` still costs every pixel; the renderer draws the near patch alone, inside a scissor
// rectangle, and the rest of the sand without that code at all.

in vec3 v_world;
in vec4 v_water;
in float v_macro;                       // large-scale albedo variation (noise, per vertex)
out vec4 frag;

uniform sampler2D u_sand;               // rgb: normal (y up), a: albedo factor
const float kSandTile = 3.5;            // m per sand texture tile

#ifdef EVQ_SAND_NEAR
const int kMaxCasters = 16;
uniform int u_caster_count;
uniform vec4 u_caster_a[kMaxCasters];   // xyz: axis start, w: radius
uniform vec4 u_caster_b[kMaxCasters];   // xyz: axis end
uniform vec4 u_ring;                    // xyz: centre on the sand, w: radius (0: none)
uniform vec3 u_ring_colour;

// Soft shadow of the casters at p: the share of sunlight that gets through. A capsule casts
// along the sun; its shadow widens and fades with its height above the sand.
float sunlight_at(vec3 p) {
  float lit = 1.0;
  vec2 lean = kSunDir.xz / kSunDir.y;
  for (int i = 0; i < kMaxCasters; ++i) {
    if (i >= u_caster_count) break;
    vec3 a = u_caster_a[i].xyz, b = u_caster_b[i].xyz;
    float r = u_caster_a[i].w;
    vec2 pa = a.xz - lean * (a.y - p.y);
    vec2 pb = b.xz - lean * (b.y - p.y);
    vec2 ab = pb - pa, ap = p.xz - pa;
    float t = clamp(dot(ap, ab) / max(dot(ab, ab), 1e-6), 0.0, 1.0);
    float d = length(ap - ab * t);
    float height = max(mix(a.y, b.y, t) - p.y, 0.0);
    float blur = r * 0.5 + height * 0.18;
    lit *= 1.0 - (1.0 - smoothstep(r - blur, r + blur, d)) * 0.7 * exp(-height * 0.10);
  }
  return lit;
}
#endif

void main() {
  vec3 p = v_world;
  vec4 sand = texture(u_sand, p.xz * (1.0 / kSandTile));
  vec3 n = sand.xyz * 2.0 - 1.0;
  vec3 albedo = srgb_to_linear(mix(vec3(0.74, 0.63, 0.46), vec3(0.84, 0.76, 0.58), v_macro)) * sand.a;

  float diffuse = max(dot(n, kSunDir), 0.0);
  vec3 sunlit = kSunColour * (diffuse * 0.45 + caustics(p) * 0.85);
#ifdef EVQ_SAND_NEAR
  sunlit *= sunlight_at(p);
#endif
  vec3 lit = albedo * (vec3(0.09, 0.17, 0.21) + sunlit);

#ifdef EVQ_SAND_NEAR
  if (u_ring.w > 0.0) {
    float d = abs(length(p.xz - u_ring.xz) - u_ring.w);
    float pulse = 0.75 + 0.25 * sin(u_time * 3.0);
    lit += u_ring_colour * (exp(-d * d * 300.0) * 0.6 * pulse + exp(-d * 5.0) * 0.05);
  }
#endif
  frag = encode_output(lit * v_water.a + v_water.rgb);
}
