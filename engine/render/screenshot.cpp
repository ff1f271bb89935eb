#include "render/screenshot.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stb_image_write.h>

#include <cstring>

#include "core/atomic_file.h"
#include "core/error.h"

namespace evo {

Image read_framebuffer(int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  std::vector<uint8_t> raw(size_t(width) * size_t(height) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  img.rgb.resize(raw.size());
  const size_t row = size_t(width) * 3;
  // GL's rows run bottom to top.
  for (int y = 0; y < height; ++y)
    std::memcpy(img.rgb.data() + size_t(y) * row, raw.data() + size_t(height - 1 - y) * row, row);
  return img;
}

void read_back_buffer_rgba(int width, int height, std::vector<uint8_t>* out) {
  out->resize(size_t(width) * size_t(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out->data());
}

void save_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw InputError(input_message(path, "", "empty image"));
  std::string bytes;
  auto sink = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
  };
  if (!stbi_write_png_to_func(sink, &bytes, image.width, image.height, 3, image.rgb.data(), image.width * 3))
    throw InputError(input_message(path, "", "PNG encoding failed"));
  write_file_atomic(path, bytes);
}

}  // namespace evo
