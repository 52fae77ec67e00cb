#pragma once
// The seed 000 VMS plugin with the whole virtual arm on the display: VmsPlugin, which publishes
// the scene (VmsSceneView: tip, hands, actions, viewpoint), plus the arm view (VmsArmView: link
// origins and the hands' lines to the robot) on the same feedback channel. The scenario type `vms`
// builds this one.

#include "seeds/seed000/vms_arm_view.h"
#include "seeds/seed000/vms_plugin.h"

namespace teletwin::vms {

// VmsPlugin plus VmsArmView on the feedback channel; everything else is VmsPlugin's. (A subclass
// only so that vms_plugin.* could stay untouched while it was changed elsewhere; the two overrides
// belong in VmsPlugin::DeclareFeedback / PublishFeedback.)
class VmsArmDisplay : public VmsPlugin {
 public:
  // as VmsPlugin; throws std::invalid_argument when the arm has more links than the view shows
  VmsArmDisplay(std::string name, VmsPluginConfig config, const mjModel* m, RobotPort* port, OperatorDevice* op,
                const VecX& q0_rad);
  void DeclareFeedback(OperatorFeedback& feedback) override;
  void PublishFeedback(double now_s, OperatorFeedback& feedback) const override;

 private:
  VmsArmChannels arm_channels_ = MakeVmsArmChannels();
};

}  // namespace teletwin::vms
