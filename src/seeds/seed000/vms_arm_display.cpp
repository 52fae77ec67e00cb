#include "seeds/seed000/vms_arm_display.h"

#include <stdexcept>
#include <string>

namespace teletwin::vms {

VmsArmDisplay::VmsArmDisplay(std::string name, VmsPluginConfig config, const mjModel* m, RobotPort* port,
                             OperatorDevice* op, const VecX& q0_rad)
    : VmsPlugin(std::move(name), std::move(config), m, port, op, q0_rad) {
  if (static_cast<int>(Kinematics().LinkPoses().size()) > kArmViewLinks)
    throw std::invalid_argument("the VMS display shows at most " + std::to_string(kArmViewLinks - 1) + " links, the arm has " +
                                std::to_string(Kinematics().LinkPoses().size() - 1));
}

void VmsArmDisplay::DeclareFeedback(OperatorFeedback& feedback) {
  VmsPlugin::DeclareFeedback(feedback);
  arm_channels_.Declare(feedback);
}

void VmsArmDisplay::PublishFeedback(double now_s, OperatorFeedback& feedback) const {
  VmsPlugin::PublishFeedback(now_s, feedback);
  // the kinematic copy is at the theta_d of the last update, as the scene's tcp; the hands'
  // lines as the master drew them then (none before the first update)
  std::array<HandState, 2> hands;
  if (State().cycles > 0) hands = Master().Output().hands;
  arm_channels_.Write(ArmViewOf(Kinematics().LinkPoses(), hands), feedback);
}

}  // namespace teletwin::vms
