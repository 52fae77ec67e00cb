#pragma once
// Helpers of the device tests: a per-test temporary folder, a pseudo-terminal standing in for a
// serial port (its slave reached through a symlink in the folder, so a test can "replug" the
// device on a new pty), a controllable clock, and bounded waits.

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

#include "devices/drivers/stream_driver.h"

namespace teletwin::test {

inline constexpr double kWait = 5.0;  // wall-time bound of every wait of the device tests, s

// a folder of its own per test (mkdtemp), removed at the end
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/teletwin-dev-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& Path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// a pseudo-terminal: the test holds the master (the device's side), the driver opens the slave
class Pty {
 public:
  Pty() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) throw std::runtime_error("posix_openpt failed");
    slave_ = ptsname(master_);
    // the slave raw from the start (no echo of what the device side writes)
    const int s = ::open(slave_.c_str(), O_RDWR | O_NOCTTY);
    termios t{};
    tcgetattr(s, &t);
    cfmakeraw(&t);
    tcsetattr(s, TCSANOW, &t);
    ::close(s);
  }
  ~Pty() { Close(); }
  void Close() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }
  int Master() const { return master_; }
  const std::string& SlavePath() const { return slave_; }
  // points `link` at this pty's slave (replacing an older link)
  void LinkAs(const std::string& link) const {
    std::error_code ec;
    std::filesystem::remove(link, ec);
    std::filesystem::create_symlink(slave_, link);
  }

 private:
  int master_ = -1;
  std::string slave_;
};

// writes all bytes to a non-blocking descriptor (bounded: 2 s)
inline bool WriteAll(int fd, const void* data, size_t n) {
  return WriteAllFd(fd, std::string(static_cast<const char*>(data), n), 2.0);
}

// calls `step` until it returns true or `limit_s` of wall time pass; true when it did
inline bool WaitFor(double limit_s, const std::function<bool()>& step) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (std::chrono::steady_clock::now() < end) {
    if (step()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

}  // namespace teletwin::test
