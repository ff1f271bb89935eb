// Shared by every Evoquarium shader: the water, the light, caustics, tone mapping.
// Colours are linear until encode_output(); the framebuffer is plain 8-bit.
// Cheap on purpose: Mesa's software renderer runs these on the CPU. Patterns come from
// textures baked at start-up (scene/procedural.h), and everything that depends only on the
// view direction or the distance (water colour, shafts, fog) is computed per vertex.

uniform float u_time;          // seconds
uniform vec3 u_eye;            // camera position, world
uniform float u_surface_y;     // height of the water surface the light comes through
uniform sampler2D u_caustics;  // the caustic network now: r the first layer's frame, g the second's
uniform sampler2D u_noise;     // smooth tileable noise

uniform vec3 u_sun;            // unit, towards the sun through the surface (renderer.h)
#define kSunDir u_sun
const vec3 kSunColour = vec3(1.0, 0.96, 0.86);
const float kFogDensity = 0.055;   // per metre: 50% extinction at about 12.6 m
const float kCausticTile = 7.0;    // m of sand per caustic texture tile

// Caustic brightness at world point p (about 0-1.4), projected from the surface along the
// sun: two layers of the baked network at different scales and speeds; where they cross,
// the light focuses most. (One layer alone reads as a tiled floor.) Each layer's frame of
// the animation loop is blended on the CPU once a frame (renderer.cpp), so a fragment reads
// two 2D texel squares rather than two 3D cubes.
float caustics(vec3 p) {
  vec2 q = p.xz - kSunDir.xz * ((u_surface_y - p.y) / kSunDir.y);
  float a = texture(u_caustics, q * (1.0 / kCausticTile)).r;
  float b = texture(u_caustics, q * (1.0 / (kCausticTile * 0.63)) + vec2(0.37, 0.71)).g;
  return 0.55 * a + 0.35 * b + 1.1 * a * b;
}

// The water seen along direction d with nothing in the way: dark below, bright towards the
// surface and the sun.
vec3 water_colour(vec3 d) {
  const vec3 deep = vec3(0.003, 0.018, 0.045);
  const vec3 mid = vec3(0.008, 0.085, 0.150);
  const vec3 high = vec3(0.070, 0.330, 0.430);
  float up = d.y;
  vec3 c = mix(deep, mid, smoothstep(-0.7, 0.05, up));
  c = mix(c, high, smoothstep(0.05, 0.95, up));
  float s = max(dot(d, kSunDir), 0.0);
  c += vec3(0.30, 0.55, 0.55) * pow(s, 6.0) * 0.45 + kSunColour * pow(s, 90.0) * 1.0;
  return c;
}

// Light shafts: streaks that fan out from the sun's direction through the water, flickering
// slowly as the surface moves, seen along d over `dist` metres of water.
vec3 light_shafts(vec3 d, float dist) {
  vec3 e1 = normalize(cross(kSunDir, vec3(0.0, 0.0, 1.0)));  // a frame about the sun
  vec3 e2 = cross(kSunDir, e1);
  float angle = atan(dot(d, e2), dot(d, e1));      // around the sun direction
  float c = dot(d, kSunDir);
  float streak = texture(u_noise, vec2(angle * 0.95, u_time * 0.012)).r;
  streak = smoothstep(0.48, 0.78, streak) * texture(u_noise, vec2(angle * 2.3, 0.3 + u_time * 0.02)).r;
  float towards = 0.25 + 0.75 * pow(max(c, 0.0), 1.5);   // brightest facing the sun
  float depth = 1.0 - exp(-min(dist, 60.0) * 0.05);       // more water, more light
  return vec3(0.22, 0.45, 0.45) * streak * towards * depth * smoothstep(-0.6, 0.3, c);
}

// Light from the water between the eye and a point at distance dist along d: what is added
// (rgb) and how much of the point's own colour gets through (a).
vec4 water_between(vec3 d, float dist) {
  float transmit = exp(-dist * kFogDensity);
  return vec4(water_colour(d) * (1.0 - transmit) + light_shafts(d, dist), transmit);
}

vec3 srgb_to_linear(vec3 c) { return c * c; }  // gamma 2, the inverse of encode_output

#ifdef EVQ_FRAGMENT  // uses gl_FragCoord
// Exposure tone map: 1 - exp(-k c) keeps the dark water's gradient and rolls highlights
// (the sun, glowing markers) off softly instead of clipping them. Then gamma 2, with a
// little ordered noise that hides the 8-bit banding of the dark gradient.
vec4 encode_output(vec3 c) {
  c = 1.0 - exp(-1.6 * c);
  vec3 g = sqrt(c);
  float dither = fract(dot(gl_FragCoord.xy, vec2(0.7548777, 0.5698403)));  // the R2 sequence
  return vec4(g + (dither - 0.5) / 255.0, 1.0);
}
#endif
