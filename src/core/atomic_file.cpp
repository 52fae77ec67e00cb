#include "core/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <unistd.h>

namespace teletwin {
namespace {

// a process-wide counter makes temporary names unique across threads and calls; the pid across
// processes writing into one folder
std::atomic<unsigned long> g_temporary_counter{0};

// stale temporaries of a crashed process with a reused pid are skipped, not overwritten
constexpr int kMaxNameAttempts = 100;

std::string Folder(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// err is the errno of the failed call, read right after it (building the message may change
// errno); a failure that set none is never reported as strerror(0), "Success"
[[noreturn]] void Throw(const std::string& what, int err) {
  throw std::runtime_error(what + ": " + (err != 0 ? std::strerror(err) : "the system gave no reason"));
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw std::runtime_error("cannot write '" + path_ + "': the path names no file");
  const std::string hidden = "." + name + "." + std::to_string(::getpid()) + ".";
  // a hidden name in the same folder (rename must not cross file systems), ending in .tmp
  for (int attempt = 0; attempt < kMaxNameAttempts; ++attempt) {
    const std::string unique = hidden + std::to_string(g_temporary_counter.fetch_add(1)) + ".tmp";
    temporary_path_ = (target.parent_path() / unique).string();
    fd_ = ::open(temporary_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0) return;
    if (errno != EEXIST) break;
  }
  const int err = errno;
  Throw("cannot write '" + path_ + "' (creating the temporary file '" + temporary_path_ + "')", err);
}

AtomicFile::~AtomicFile() {
  if (!committed_) Discard();
}

void AtomicFile::Discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_path_.empty()) ::unlink(temporary_path_.c_str());
  temporary_path_.clear();
}

void AtomicFile::Write(std::string_view bytes) {
  if (committed_ || fd_ < 0)
    throw std::runtime_error("cannot write '" + path_ + "': the file is already committed or discarded");
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      Discard();
      Throw("cannot write '" + path_ + "'", err);
    }
    done += static_cast<size_t>(n);
  }
}

void AtomicFile::Commit() {
  if (committed_) return;
  if (fd_ < 0) throw std::runtime_error("cannot write '" + path_ + "': the temporary file was discarded after an error");
  // the data on disk before the name points at it
  if (::fsync(fd_) != 0) {
    const int err = errno;
    Discard();
    Throw("cannot write '" + path_ + "' (fsync of '" + temporary_path_ + "')", err);
  }
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) {
    const int err = errno;
    Discard();
    Throw("cannot write '" + path_ + "' (closing '" + temporary_path_ + "')", err);
  }
  if (std::rename(temporary_path_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    Discard();
    Throw("cannot write '" + path_ + "' (renaming '" + temporary_path_ + "' over it)", err);
  }
  committed_ = true;
  // the new name on disk: fsync the folder (a file system that cannot sync folders says EINVAL)
  const std::string folder = Folder(path_);
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) {
    const int err = errno;
    Throw("wrote '" + path_ + "' but cannot open its folder to sync it", err);
  }
  if (::fsync(dir) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(dir);
    Throw("wrote '" + path_ + "' but cannot sync its folder '" + folder + "'", err);
  }
  ::close(dir);
}

void WriteFileAtomically(const std::string& path, std::string_view contents) {
  AtomicFile file(path);
  file.Write(contents);
  file.Commit();
}

}  // namespace teletwin
