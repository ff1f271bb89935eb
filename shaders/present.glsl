// The scene scaled up to the window (bilinear), with a soft vignette that pulls the eye to
// the middle of the tank; shared by present_fs.glsl and present_ui_fs.glsl (EVQ_UI_LAYER:
// the panels, drawn earlier into a texture of the window's size, laid over it in the same
// pass, which costs a texel read a pixel instead of a second pass over the window).
in vec2 v_uv;
out vec4 frag;
uniform sampler2D u_scene;
#ifdef EVQ_UI_LAYER
uniform sampler2D u_ui;  // premultiplied: ImGui's blending into a cleared (0, 0, 0, 0) target
#endif

void main() {
  vec3 c = texture(u_scene, v_uv).rgb;
  vec2 q = v_uv - 0.5;
  float vignette = 1.0 - 0.55 * dot(q, q);
  c *= vignette;
#ifdef EVQ_UI_LAYER
  vec4 ui = texture(u_ui, v_uv);  // same size, nearest: texel for pixel
  c = c * (1.0 - ui.a) + ui.rgb;
#endif
  frag = vec4(c, 1.0);
}
