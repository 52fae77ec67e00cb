#include "render/image.h"

#include <algorithm>
#include <cstring>

#include "render/render_error.h"

namespace teletwin::render {

Image TileImages(std::span<const Image> images, int columns) {
  if (columns <= 0) throw RenderError("TileImages: columns must be positive, got " + std::to_string(columns));
  Image out;
  if (images.empty()) return out;
  int cell_w = 0, cell_h = 0;
  for (const Image& im : images) {
    cell_w = std::max(cell_w, im.width);
    cell_h = std::max(cell_h, im.height);
  }
  const int n = static_cast<int>(images.size());
  const int cols = std::min(columns, n);
  const int rows = (n + cols - 1) / cols;
  out.Resize(cell_w * cols, cell_h * rows);
  std::fill(out.rgb.begin(), out.rgb.end(), uint8_t{0});
  for (int i = 0; i < n; ++i) {
    const Image& im = images[i];
    const int x0 = (i % cols) * cell_w, y0 = (i / cols) * cell_h;
    for (int y = 0; y < im.height; ++y) {
      std::memcpy(out.At(x0, y0 + y), im.At(0, y), static_cast<size_t>(im.width) * 3);
    }
  }
  return out;
}

}  // namespace teletwin::render
