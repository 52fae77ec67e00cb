#pragma once
// The host of the URScript interpreter: the emulated controller's robot, its register file and
// its message channel. The interpreter calls these from Interpreter::Step and never anything else
// (no clock, no sockets, no MuJoCo). Units SI: rad, rad/s, rad/s^2, m, m/s, s.

#include <cstdint>
#include <string>

#include "robots/ur5/urscript/value.h"

namespace teletwin::urscript {

class Machine {
 public:
  virtual ~Machine() = default;

  // motion commands; each returns "" when accepted, or the host's fault text (its safety check
  // refusing the command: out of range, too fast, protective stop), which stops the program
  // with that text as the runtime error
  //
  // movej to joint positions q (target_is_pose = false) or to a tool pose (x, y, z [m], rx, ry,
  // rz [rad, axis-angle], base frame; target_is_pose = true: the host solves the IK);
  // a [rad/s^2], v [rad/s], t [s] (0: from a and v), r blend radius [m]
  virtual std::string MoveJ(const Vec6& target, bool target_is_pose, double a, double v, double t,
                            double r) = 0;
  // movel: a straight tool line to a pose (target_is_pose = true) or to the pose of joint
  // positions q (false: the host's forward kinematics); a [m/s^2], v [m/s], t [s], r [m]
  virtual std::string MoveL(const Vec6& target, bool target_is_pose, double a, double v, double t,
                            double r) = 0;
  // servoj: joint target q [rad] to be reached in t [s]; a, v are accepted and unused by the
  // controller; lookahead_time [s] in 0.03..0.2, gain in 100..2000 (checked by the interpreter)
  virtual std::string ServoJ(const Vec6& q, double a, double v, double t, double lookahead_time,
                             double gain) = 0;
  // speedj: joint speeds qd [rad/s], leading-axis acceleration a [rad/s^2]; t [s] the time the
  // call blocks (0: until the speed is reached, MotionDone)
  virtual std::string SpeedJ(const Vec6& qd, double a, double t) = 0;
  // speedl: tool twist xd (m/s, rad/s, base frame), tool acceleration a [m/s^2], t as speedj
  virtual std::string SpeedL(const Vec6& xd, double a, double t) = 0;
  // stopj (linear = false, a [rad/s^2]) / stopl (linear = true, a [m/s^2]): decelerate to rest
  virtual std::string Stop(bool linear, double a) = 0;
  // true when the last movej/movel has arrived, a speedj/speedl without t has reached its speed,
  // or a stop has come to rest
  virtual bool MotionDone() const = 0;

  // measured state
  virtual Vec6 ActualQ() const = 0;        // joint positions [rad]
  virtual Vec6 ActualQd() const = 0;       // joint speeds [rad/s]
  virtual Vec6 ActualTcpPose() const = 0;  // tool pose x, y, z [m], rx, ry, rz [rad], base frame
  // the controller's setpoint of this cycle (what RTDE calls target_q, target_qd, target_TCP_pose)
  virtual Vec6 TargetQ() const = 0;
  virtual Vec6 TargetQd() const = 0;
  virtual Vec6 TargetTcpPose() const = 0;

  // kinematics of the arm: the tool pose of joint positions q with the TCP offset tcp (a pose in
  // the flange frame; null: the active TCP)
  virtual Vec6 ForwardKin(const Vec6& q, const Vec6* tcp) const = 0;
  // joint positions reaching tool pose x with TCP tcp (null: the active one), the solution nearest
  // to qnear; "" with *q set, or the reason there is none ("no solution")
  virtual std::string InverseKin(const Vec6& x, const Vec6& qnear, const Vec6* tcp, Vec6* q) const = 0;

  // set_tcp: makes tcp (a pose in the flange frame: x, y, z [m], rx, ry, rz [rad]) the active
  // TCP, which the next movel moves on its line and get_actual_tcp_pose, the target TCP pose and
  // RTDE's actual_TCP_pose report; "" when accepted, or the host's fault text
  virtual std::string SetTcp(const Vec6& tcp) = 0;
  // get_tcp_offset: the active TCP (flange frame)
  virtual Vec6 TcpOffset() const = 0;

  // the register file (shared with RTDE); the interpreter checks the address range first
  // (int and float registers 0..47, bool registers 0..127)
  virtual int32_t ReadInputInt(int address) const = 0;
  virtual double ReadInputDouble(int address) const = 0;
  virtual bool ReadInputBool(int address) const = 0;
  virtual int32_t ReadOutputInt(int address) const = 0;
  virtual double ReadOutputDouble(int address) const = 0;
  virtual bool ReadOutputBool(int address) const = 0;
  virtual void WriteOutputInt(int address, int32_t value) = 0;
  virtual void WriteOutputDouble(int address, double value) = 0;
  virtual void WriteOutputBool(int address, bool value) = 0;

  // textmsg/popup text, for the primary interface's text messages and the log
  virtual void TextMessage(const std::string& text) = 0;
};

}  // namespace teletwin::urscript
