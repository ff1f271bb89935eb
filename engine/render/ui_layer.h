#pragma once
// The panels drawn into a texture of the window's size, so a frame can reuse the last
// drawing instead of blending every panel again: under Mesa's software renderer ImGui's
// panels cost about as much as the whole 3D scene (docs/decisions.md, Where a frame goes).
// The renderer lays the texture over the scene in its last pass (Renderer::draw).
#include <vector>

#include "render/shader.h"

namespace evo {

class UiLayer {
 public:
  UiLayer() = default;
  ~UiLayer();
  UiLayer(const UiLayer&) = delete;
  UiLayer& operator=(const UiLayer&) = delete;

  // Makes (or resizes) the layer to width x height, binds it as the framebuffer and clears
  // it to transparent, so what is drawn next lands in it premultiplied (ImGui blends alpha
  // with ONE, ONE_MINUS_SRC_ALPHA). end() binds the window's framebuffer again.
  void begin(int width, int height);
  // Binds the layer as it is, to draw over parts of it (clear_rect, then the panels clipped
  // to that rectangle: ui_damage.h); only when fits().
  void begin_update();
  // Clears a rectangle in framebuffer pixels, GL's way up (y from the bottom).
  static void clear_rect(int x, int y, int width, int height);
  void end();
  // The layer's pixels, RGBA rows from the bottom (tests: a partial update against a whole
  // drawing).
  std::vector<unsigned char> read() const;
  // Whether the layer holds a drawing of this size.
  bool fits(int width, int height) const { return drawn_ && width == w_ && height == h_; }
  GLuint texture() const { return colour_; }

 private:
  GLuint fbo_ = 0, colour_ = 0;
  int w_ = 0, h_ = 0;
  bool drawn_ = false;
};

}  // namespace evo
