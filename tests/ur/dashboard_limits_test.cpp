// The UR emulator's limits on loopback (docs/RELIABILITY.md, "Network"): a dashboard line longer
// than 4096 bytes closes the connection (with or without its newline), NUL and binary bytes are
// an unknown command, a 9th client of one service is closed at once, and a client that takes no
// data is dropped at 8 MB queued. Each closure is logged; the log is read after the emulator's
// thread stopped. Ports are the system's (port 0).

#include <gtest/gtest.h>

#include <atomic>
#include <sstream>
#include <thread>

#include "common/ideal_robot.h"
#include "core/realtime_pacer.h"
#include "net/socket.h"
#include "robots/arm.h"
#include "robots/ur5/ur_emulator.h"
#include "robots/ur5/ur_services.h"

namespace teletwin::ur {
namespace {

constexpr double kBoundS = 10;  // every wait in these tests ends within this

struct LoggedEmulator {
  test::IdealRobot robot{"ur5"};
  EventLog events;
  UrController controller{&robot, Ur5ControllerDefaults(0.002), &events};
  std::ostringstream log;
  std::unique_ptr<UrEmulator> emulator;
  std::atomic<bool> stop{false};
  std::thread thread;
  uint16_t dashboard = 0;

  LoggedEmulator() {
    UrEmulatorConfig c;
    for (const auto& [name, port] : UrServices()) c.ports[name] = 0;
    emulator = std::make_unique<UrEmulator>(&controller, ArmById("ur5"), c, DefaultScriptEngine(), &events, &log);
    emulator->Listen();
    dashboard = emulator->Address("dashboard").port;
    controller.Activate(0);
    thread = std::thread([this] {
      RealtimePacer pacer(0.002);
      for (int64_t k = 0; !stop && k < static_cast<int64_t>(kBoundS * 3 / 0.002); ++k) {
        pacer.WaitForCycle(k);
        emulator->Cycle(static_cast<double>(k) * 0.002);
      }
    });
  }
  // stops the cycles; the log may be read after this
  std::string StopAndLog() {
    stop = true;
    if (thread.joinable()) thread.join();
    return log.str();
  }
  ~LoggedEmulator() { StopAndLog(); }

  net::TcpStream Connect() {
    std::string err;
    auto s = net::TcpStream::Connect({"127.0.0.1", dashboard}, 2, &err);
    EXPECT_TRUE(s) << err;
    return std::move(*s);
  }
};

// reads until a line arrives (returned without its newline), the peer closes ("<closed>") or the
// bound passes ("<timeout>")
std::string Line(net::TcpStream& s, std::string& buf) {
  const double deadline = MonotonicNow() + kBoundS;
  while (buf.find('\n') == std::string::npos && MonotonicNow() < deadline) {
    s.WaitReadable(0.05);
    const net::IoStatus st = s.ReadSome(buf);
    if (st == net::IoStatus::kClosed || st == net::IoStatus::kError) {
      if (buf.find('\n') == std::string::npos) return "<closed>";
    }
  }
  const size_t nl = buf.find('\n');
  if (nl == std::string::npos) return "<timeout>";
  std::string line = buf.substr(0, nl);
  buf.erase(0, nl + 1);
  return line;
}

// true when the peer closes within the bound (whatever it still sends is read and dropped)
bool ClosedByPeer(net::TcpStream& s) {
  const double deadline = MonotonicNow() + kBoundS;
  std::string buf;
  while (MonotonicNow() < deadline) {
    s.WaitReadable(0.05);
    const net::IoStatus st = s.ReadSome(buf);
    if (st == net::IoStatus::kClosed || st == net::IoStatus::kError) return true;
    buf.clear();
  }
  return false;
}

size_t Count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(DashboardLimits, LinesLongerThan4096BytesCloseTheConnection) {
  LoggedEmulator e;
  // 4096 bytes and its newline: the longest line taken (an unknown command, echoed)
  net::TcpStream ok = e.Connect();
  std::string buf;
  ASSERT_EQ(Line(ok, buf), "Connected: Universal Robots Dashboard Server");
  ASSERT_EQ(ok.WriteAll(std::string(4096, 'x') + "\n", 1), net::IoStatus::kOk);
  EXPECT_EQ(Line(ok, buf), "could not understand: '" + std::string(4096, 'x') + "'");
  EXPECT_EQ(ok.WriteAll("robotmode\n", 1), net::IoStatus::kOk);
  EXPECT_EQ(Line(ok, buf), "Robotmode: RUNNING");
  // 5000 bytes without a newline, and 5000 bytes with one (in one write): each is closed
  net::TcpStream open_line = e.Connect();
  ASSERT_EQ(open_line.WriteAll(std::string(5000, 'y'), 1), net::IoStatus::kOk);
  EXPECT_TRUE(ClosedByPeer(open_line));
  net::TcpStream whole_line = e.Connect();
  ASSERT_EQ(whole_line.WriteAll(std::string(5000, 'z') + "\nrobotmode\n", 1), net::IoStatus::kOk);
  std::string wbuf;
  EXPECT_EQ(Line(whole_line, wbuf), "Connected: Universal Robots Dashboard Server");
  EXPECT_EQ(Line(whole_line, wbuf), "<closed>") << "no answer to the long line nor to the line after it";
  // the first client is still served
  EXPECT_EQ(ok.WriteAll("safetymode\n", 1), net::IoStatus::kOk);
  EXPECT_EQ(Line(ok, buf), "Safetymode: NORMAL");
  const std::string log = e.StopAndLog();
  EXPECT_EQ(Count(log, ": a line longer than 4096 bytes"), 2u) << log;
  EXPECT_EQ(Count(log, "dashboard: closing 127.0.0.1:"), 2u) << log;
}

TEST(DashboardLimits, NulAndBinaryBytesAreAnUnknownCommand) {
  LoggedEmulator e;
  net::TcpStream s = e.Connect();
  std::string buf;
  ASSERT_EQ(Line(s, buf), "Connected: Universal Robots Dashboard Server");
  const std::string binary("\x00\xff\x01garbage\x7f", 11);
  ASSERT_EQ(s.WriteAll(binary + "\n", 1), net::IoStatus::kOk);
  EXPECT_EQ(Line(s, buf), "could not understand: '" + binary + "'");
  ASSERT_EQ(s.WriteAll("robotmode\n", 1), net::IoStatus::kOk);
  EXPECT_EQ(Line(s, buf), "Robotmode: RUNNING");
}

TEST(DashboardLimits, NinthClientIsClosedAtOnce) {
  LoggedEmulator e;
  std::vector<net::TcpStream> clients;
  std::string buf;
  for (int k = 0; k < 8; ++k) {
    clients.push_back(e.Connect());
    buf.clear();
    ASSERT_EQ(Line(clients.back(), buf), "Connected: Universal Robots Dashboard Server") << "client " << k + 1;
  }
  net::TcpStream ninth = e.Connect();
  std::string nbuf;
  EXPECT_EQ(Line(ninth, nbuf), "<closed>") << "no welcome for a ninth client";
  // one of the eight leaves: a new client is served again
  clients.erase(clients.begin());
  bool served = false;
  for (int attempt = 0; attempt < 50 && !served; ++attempt) {
    net::TcpStream again = e.Connect();
    std::string abuf;
    served = Line(again, abuf) == "Connected: Universal Robots Dashboard Server";
    if (!served) SleepUntil(MonotonicNow() + 0.01);
  }
  EXPECT_TRUE(served);
  const std::string log = e.StopAndLog();
  EXPECT_GE(Count(log, "dashboard: refused a connection from 127.0.0.1:"), 1u) << log;
  EXPECT_GE(Count(log, "(8 clients already)"), 1u) << log;
}

TEST(DashboardLimits, ClientThatTakesNoDataIsDroppedAt8MBQueued) {
  LoggedEmulator e;
  net::TcpStream s = e.Connect();
  // 4000-byte unknown commands, each answered with its echo; this client never reads. At most
  // 64 MB are sent (the kernel's buffers hold a few MB; the emulator's queue 8 MB)
  const std::string line = std::string(4000, 'q') + "\n";
  bool closed = false;
  const double deadline = MonotonicNow() + kBoundS;
  for (size_t sent = 0; sent < (64u << 20) && !closed && MonotonicNow() < deadline; sent += line.size()) {
    const net::IoStatus st = s.WriteAll(line, 1);
    closed = st == net::IoStatus::kClosed || st == net::IoStatus::kError;
  }
  const std::string log = e.StopAndLog();
  EXPECT_TRUE(closed) << "the emulator dropped the client, so its writes fail";
  EXPECT_EQ(Count(log, "dashboard: dropping 127.0.0.1:"), 1u) << log;
  EXPECT_EQ(Count(log, ": it took no data for 8388608 bytes"), 1u) << log;
}

}  // namespace
}  // namespace teletwin::ur
