#pragma once
// KUKA RSI (KR C4) over UDP, the messages (shared/PROTOCOLS.md) and the configuration that names
// their tags. Every cycle (4 ms) the controller sends
//   <Rob TYPE="KUKA"><RIst X Y Z A B C/><RSol X Y Z A B C/><AIPos A1..A6/><ASPos A1..A6/>
//        <Delay D="n"/><IPOC>n</IPOC></Rob>           (mm and degrees; IPOC a 64-bit number)
// and the sensor answers within the cycle
//   <Sen Type="ImFree"><AK A1..A6/><IPOC>echoed</IPOC></Sen>   (axis corrections in degrees)
// The sensor-side names come from the RSI Ethernet configuration file, read strictly in KUKA's
// layout (config/rsi_ethernet.xml is the common one, and the default):
//   <ROOT><CONFIG><IP_NUMBER/><PORT/><SENTYPE/><ONLYSEND/></CONFIG>
//         <SEND><ELEMENTS><ELEMENT TAG="DEF_RIst" .../>...</ELEMENTS></SEND>
//         <RECEIVE><ELEMENTS><ELEMENT TAG="AK.A1" TYPE="DOUBLE" INDX="1" HOLDON="1"/>...</ELEMENTS></RECEIVE></ROOT>
// Messages are at most 1024 bytes (the controller's buffers). Pure code.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace teletwin::rsi {

inline constexpr uint16_t kDefaultPort = 49152;
inline constexpr size_t kMaxMessageBytes = 1024;
inline constexpr double kDeg = 180.0 / 3.14159265358979323846;  // degrees per radian (RSI speaks degrees)

struct RsiConfig {
  std::string file;                     // where it was read ("" for the built-in default)
  std::string ip_number = "127.0.0.1";  // CONFIG IP_NUMBER: the sensor's address
  uint16_t port = kDefaultPort;         // CONFIG PORT: the sensor's port
  std::string sen_type = "ImFree";      // CONFIG SENTYPE: the Type attribute of <Sen>
  bool only_send = false;               // CONFIG ONLYSEND: TRUE means the sensor never answers (refused here)
  std::string correction_tag = "AK";    // RECEIVE: the axis correction element
  std::array<std::string, 6> correction_attributes{"A1", "A2", "A3", "A4", "A5", "A6"};
};

// the common layout (what config/rsi_ethernet.xml holds)
RsiConfig DefaultRsiConfig();
// reads a file in KUKA's layout; throws std::runtime_error naming the file, the element and the
// value (an unknown tag, a missing correction axis, ONLYSEND TRUE, ...)
RsiConfig ReadRsiConfig(const std::string& path);
RsiConfig ParseRsiConfig(std::string_view text, const std::string& file);

// the controller's message
struct RobotFrame {
  std::array<double, 6> rist{};       // actual Cartesian pose X, Y, Z (mm), A, B, C (deg)
  std::array<double, 6> rsol{};       // commanded Cartesian pose
  std::array<double, 6> aipos_deg{};  // actual axis positions A1..A6
  std::array<double, 6> aspos_deg{};  // commanded axis positions
  long delay = 0;                     // late answers counted by the controller
  uint64_t ipoc = 0;                  // the cycle's stamp, echoed by the sensor
};
std::string EncodeRobot(const RobotFrame& f);
// strict: every element and attribute present, finite numbers; nullopt with *error
std::optional<RobotFrame> DecodeRobot(std::string_view text, std::string* error);

// the sensor's answer
struct SensorFrame {
  std::array<double, 6> correction_deg{};  // AK A1..A6 against the position at RSI start
  uint64_t ipoc = 0;
};
std::string EncodeSensor(const RsiConfig& c, const SensorFrame& f);
std::optional<SensorFrame> DecodeSensor(const RsiConfig& c, std::string_view text, std::string* error);

}  // namespace teletwin::rsi
