#pragma once
// Atomic, durable file writes: every file teletwin writes (results, trajectories, meshes, MJCF,
// PNG stills, MP4 videos) goes to a temporary file in the target's folder, is fsynced, renamed
// over the target and the folder is fsynced. A reader sees either the old file or the complete
// new one, and a crash or power loss never leaves a half-written result. Pure C++/POSIX.

#include <string>
#include <string_view>

namespace teletwin {

// writes contents to path atomically (see above); the folder must exist. Throws
// std::runtime_error naming path and the system's reason; on failure the temporary file is
// removed and a file already at path is left untouched.
void WriteFileAtomically(const std::string& path, std::string_view contents);

// a file produced by a writer that opens it by name (libav's avio, libpng): the writer writes to
// TemporaryPath() and closes it, Commit() then fsyncs and renames it over path. Without Commit()
// the destructor removes the temporary file, so an abandoned write leaves nothing behind.
class AtomicFile {
 public:
  // creates the (empty) temporary file next to path, with a name unique to this process and
  // call; throws std::runtime_error naming path when the folder cannot take it
  explicit AtomicFile(std::string path);
  // removes the temporary file unless Commit() succeeded
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // appends bytes to the temporary file; throws std::runtime_error naming path
  void Write(std::string_view bytes);
  // fsyncs the temporary file, renames it over path, fsyncs the folder; every writer of
  // TemporaryPath() must have closed (flushed) it. Throws std::runtime_error naming path (the
  // temporary file is then removed); a second call does nothing.
  void Commit();

  const std::string& Path() const { return path_; }                    // the target
  const std::string& TemporaryPath() const { return temporary_path_; }  // where to write
  bool Committed() const { return committed_; }

 private:
  void Discard() noexcept;  // closes and removes the temporary file

  std::string path_;
  std::string temporary_path_;
  int fd_ = -1;  // the temporary file, open for writing until Commit() or Discard()
  bool committed_ = false;
};

}  // namespace teletwin
