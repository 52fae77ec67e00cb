#pragma once
// Writes a file atomically: the content goes to a temporary file in the same folder, is flushed,
// then renamed over the target, so a reader never sees a half-written result and an interrupted
// run never destroys what was recorded before.

#include <string>

namespace teletwin {

// throws std::runtime_error naming the file when it cannot be written
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace teletwin
