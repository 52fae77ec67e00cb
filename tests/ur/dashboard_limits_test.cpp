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
#include "served_ur.h"

namespace teletwin::ur {
namespace {

// the served controller with its log kept (read after StopAndLog), the dashboard's connections
struct LoggedEmulator {
  std::ostringstream log;
  ServedUr served{&log};
  std::string StopAndLog() {
    served.Stop();
    return log.str();
  }
  net::TcpStream Connect() { return served.Connect("dashboard"); }
};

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
