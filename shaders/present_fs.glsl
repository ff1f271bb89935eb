#version 330 core
// The scene scaled up to the window (bilinear), with a soft vignette that pulls the eye to
// the middle of the tank.
in vec2 v_uv;
out vec4 frag;
uniform sampler2D u_scene;

void main() {
  vec3 c = texture(u_scene, v_uv).rgb;
  vec2 q = v_uv - 0.5;
  float vignette = 1.0 - 0.55 * dot(q, q);
  frag = vec4(c * vignette, 1.0);
}
