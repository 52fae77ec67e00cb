#pragma once
// The exception type of teletwin::render: context creation, encoder and file errors.

#include <stdexcept>

namespace teletwin::render {

// an error of the rendering library; the message names the file, size or option at fault
struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace teletwin::render
