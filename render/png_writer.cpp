#include "render/png_writer.h"

#include <png.h>

#include <cstdio>
#include <optional>
#include <stdexcept>

#include "core/atomic_file.h"
#include "render/render_error.h"

namespace teletwin::render {

void WritePng(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw RenderError("PNG '" + path + "': image has an invalid size " + std::to_string(image.width) +
                      "x" + std::to_string(image.height));
  }
  // libpng opens the temporary file by name; AtomicFile removes it unless committed
  std::optional<AtomicFile> file;
  try {
    file.emplace(path);
  } catch (const std::runtime_error& e) {
    throw RenderError(std::string("PNG: ") + e.what());
  }
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, file->TemporaryPath().c_str(), 0, image.rgb.data(), image.width * 3, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("cannot write PNG '" + path + "': " + why);
  }
  try {
    file->Commit();
  } catch (const std::runtime_error& e) {
    throw RenderError(std::string("PNG: ") + e.what());
  }
}

Image ReadPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw RenderError("cannot read PNG '" + path + "': " + png.message);
  }
  png.format = PNG_FORMAT_RGB;
  Image out;
  out.Resize(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, out.rgb.data(), out.width * 3, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("cannot decode PNG '" + path + "': " + why);
  }
  return out;
}

}  // namespace teletwin::render
