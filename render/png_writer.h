#pragma once
// PNG stills of rendered images (libpng), written atomically.

#include <string>

#include "render/image.h"

namespace teletwin::render {

// writes image as an 8-bit RGB PNG to path atomically (core/atomic_file.h: a temporary file in
// the same folder, fsynced and renamed), so a reader never sees a partial file; throws
// RenderError naming the file on failure
void WritePng(const std::string& path, const Image& image);

// reads an 8-bit RGB PNG (any PNG libpng can convert to RGB); throws RenderError naming the file
Image ReadPng(const std::string& path);

}  // namespace teletwin::render
