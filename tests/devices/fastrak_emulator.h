#pragma once
// A Polhemus FASTRAK on the master side of a pty, answering the commands the way the maker's
// manual documents them (shared/PROTOCOLS.md): `c`/`C` stop/start continuous output, `P` one
// record per station, `f`/`F` binary/ASCII, `u`/`U` cm/inches, `O<st>,<items>\r` output list,
// `l<st>\r` station states, `S` status, ^Y reset. Continuous output goes at `rate_hz` records per
// station. Everything the host sent is logged, byte for byte.

#include <atomic>
#include <cmath>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/types.h"
#include "tests/devices/device_test_support.h"

namespace teletwin::test {

class FastrakEmulator {
 public:
  // `active`: bit s-1 for each station whose receiver is plugged in
  FastrakEmulator(int master, unsigned active = 0xF, double rate_hz = 120) : fd_(master), active_(active), rate_hz_(rate_hz) {
    for (auto& p : pos_in_) p = Vec3::Zero();
    for (auto& e : euler_deg_) e = Vec3::Zero();
    thread_ = std::thread([this] { Run(); });
  }
  ~FastrakEmulator() { Stop(); }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  // the station's pose: position (inches, or cm when the host chose `u`) and Euler angles (deg)
  void SetPose(int station, const Vec3& p, const Vec3& az_el_roll_deg) {
    std::lock_guard<std::mutex> l(m_);
    pos_in_[station - 1] = p;
    euler_deg_[station - 1] = az_el_roll_deg;
  }
  // raw bytes sent at the next output instant, before the records (garbage, a broken record)
  void Inject(const std::string& bytes) {
    std::lock_guard<std::mutex> l(m_);
    inject_ += bytes;
  }
  // the next record of `station` has NaN for x
  void NextNan(int station) { nan_station_ = station; }
  // stops output without telling the host (a device that falls silent)
  void Mute(bool on) { mute_ = on; }
  // bytes written to the host so far
  uint64_t BytesSent() const { return bytes_sent_; }
  // stops one station's records (its receiver unplugged)
  void MuteStation(int station, bool on) { muted_stations_ = on ? (muted_stations_ | (1u << (station - 1))) : (muted_stations_ & ~(1u << (station - 1))); }
  std::string Log() {
    std::lock_guard<std::mutex> l(m_);
    return log_;
  }
  bool Continuous() const { return continuous_; }
  bool Binary() const { return binary_; }
  int Records() const { return records_; }

  // a record as the device sends it with the current format and output list
  std::string Record(int st) {
    std::lock_guard<std::mutex> l(m_);
    return RecordLocked(st);
  }

 private:
  std::string RecordLocked(int st) {
    const Vec3 p = pos_in_[st - 1];
    const Vec3 e = euler_deg_[st - 1];
    const bool nan = nan_station_.exchange(0) == st;
    std::string r = "0" + std::to_string(st) + " ";
    const std::string& list = list_[st - 1];
    if (binary_) {
      // items as listed: 2 position, 11 quaternion, 4 euler, 0 space, 1 CR LF
      const double k = M_PI / 180;
      const Quat q(Eigen::AngleAxisd(e[0] * k, Vec3::UnitZ()) * Eigen::AngleAxisd(e[1] * k, Vec3::UnitY()) *
                   Eigen::AngleAxisd(e[2] * k, Vec3::UnitX()));
      for (const std::string& item : Items(list)) {
        std::vector<float> f;
        if (item == "2") f = {nan ? NAN : static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
        if (item == "11") f = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())};
        if (item == "4") f = {static_cast<float>(e[0]), static_cast<float>(e[1]), static_cast<float>(e[2])};
        for (float x : f) {
          char b[4];
          std::memcpy(b, &x, 4);  // x86-64 is little-endian, as the device
          r.append(b, 4);
        }
        if (item == "0") r += " ";
        if (item == "1") r += "\r\n";
      }
    } else {
      char b[64];
      for (const std::string& item : Items(list)) {
        if (item == "2") {
          if (nan) r += "    nan";
          else std::snprintf(b, sizeof(b), "%7.2f", p.x()), r += b;
          std::snprintf(b, sizeof(b), "%7.2f%7.2f", p.y(), p.z()), r += b;
        }
        if (item == "4") std::snprintf(b, sizeof(b), "%7.2f%7.2f%7.2f", e[0], e[1], e[2]), r += b;
        if (item == "0") r += " ";
        if (item == "1") r += "\r\n";
      }
    }
    ++records_;
    return r;
  }
  static std::vector<std::string> Items(const std::string& list) {
    std::vector<std::string> out;
    size_t a = 0;
    while (a <= list.size()) {
      const size_t b = list.find(',', a);
      out.push_back(list.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    return out;
  }
  void Send(const std::string& s) {
    if (WriteAll(fd_, s.data(), s.size())) bytes_sent_ += s.size();
  }

  void Command(const std::string& cmd) {
    const char c = cmd[0];
    if (c == 'c') continuous_ = false;
    else if (c == 'C') continuous_ = true;
    else if (c == 'f') binary_ = true;
    else if (c == 'F') binary_ = false;
    else if (c == 'u' || c == 'U') centimetres_ = c == 'u';
    else if (c == 'S') {
      // the status record: '2', station, 'S', then the configuration fields, CR LF (55 bytes)
      std::string s = "21S" + std::string(binary_ ? "    0" : "    1") + "  0.0 FASTRAK 3.0 emulator for teletwin tests";
      s.resize(53, ' ');
      Send(s + "\r\n");
    } else if (c == 'P') {
      for (int st = 1; st <= 4; ++st)
        if (active_ >> (st - 1) & 1u) Send(RecordLocked(st));
    } else if (c == 'l') {
      std::string r = "2" + cmd.substr(1, 1) + "l";
      for (int st = 0; st < 4; ++st) r += (active_ >> st & 1u) ? '1' : '0';
      Send(r + "\r\n");
    } else if (c == 'O') {
      const int st = cmd[1] - '0';
      if (st >= 1 && st <= 4 && cmd.size() > 3) list_[st - 1] = cmd.substr(3, cmd.size() - 4);
    } else if (c == 0x19) {
      continuous_ = false;
      binary_ = false;
    }
  }

  void Run() {
    std::string pending;
    auto next = std::chrono::steady_clock::now();
    const auto end = next + std::chrono::seconds(20);
    while (!stop_ && std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      const int r = ::poll(&p, 1, 1);
      if (r > 0 && (p.revents & POLLIN)) {
        char buf[256];
        const ssize_t n = ::read(fd_, buf, sizeof(buf));
        if (n > 0) {
          std::lock_guard<std::mutex> l(m_);
          log_.append(buf, static_cast<size_t>(n));
          pending.append(buf, static_cast<size_t>(n));
          // single-letter commands act at once; O and l commands end with CR
          while (!pending.empty()) {
            const char c = pending[0];
            if (c == 'O' || c == 'l' || c == 'x' || c == 'v') {
              const size_t cr = pending.find('\r');
              if (cr == std::string::npos) break;
              Command(pending.substr(0, cr + 1));
              pending.erase(0, cr + 1);
            } else {
              Command(pending.substr(0, 1));
              pending.erase(0, 1);
            }
          }
        }
      } else if (r > 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));  // no slave open (POLLHUP)
      }
      const auto now = std::chrono::steady_clock::now();
      if (continuous_ && !mute_ && now >= next) {
        next = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1 / rate_hz_));
        std::lock_guard<std::mutex> l(m_);
        std::string out = inject_;
        inject_.clear();
        for (int st = 1; st <= 4; ++st)
          if ((active_ >> (st - 1) & 1u) && !(muted_stations_ >> (st - 1) & 1u) && !list_[st - 1].empty()) out += RecordLocked(st);
        Send(out);
      }
    }
  }

  int fd_;
  unsigned active_;
  double rate_hz_;
  std::thread thread_;
  std::atomic<uint64_t> bytes_sent_{0};
  std::atomic<bool> stop_{false}, mute_{false}, continuous_{false}, binary_{false}, centimetres_{false};
  std::atomic<int> nan_station_{0}, records_{0};
  std::atomic<unsigned> muted_stations_{0};
  std::mutex m_;
  Vec3 pos_in_[4], euler_deg_[4];
  std::string list_[4];
  std::string inject_, log_;
};

}  // namespace teletwin::test
