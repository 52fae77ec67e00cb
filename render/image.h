#pragma once
// An 8-bit RGB image with top-down rows, and a helper that tiles several images into one.

#include <cstdint>
#include <span>
#include <vector>

namespace teletwin::render {

// an RGB image, rows top-down (row 0 is the top of the picture), 3 bytes per pixel, no padding
struct Image {
  int width = 0;              // pixels
  int height = 0;             // pixels
  std::vector<uint8_t> rgb;   // pixel data (height x width x 3)

  // (re)sizes the buffer; keeps the allocation when the size does not change
  void Resize(int w, int h) {
    width = w;
    height = h;
    rgb.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  }
  // pointer to pixel (x right, y down) of the image
  uint8_t* At(int x, int y) { return rgb.data() + (static_cast<size_t>(y) * width + x) * 3; }
  const uint8_t* At(int x, int y) const {
    return rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
  }
};

// tiles images left to right, top to bottom in `columns` columns; every cell has the size of the
// largest image, smaller images sit in the top-left corner of their cell, the rest is black
Image TileImages(std::span<const Image> images, int columns);

}  // namespace teletwin::render
