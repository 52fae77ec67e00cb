#include "seeds/seed000/vms_scene_view.h"

namespace teletwin::vms {
namespace {
const char* const kSide[2] = {"left", "right"};
}

void VmsSceneChannels::Declare(OperatorFeedback& fb) {
  valid = fb.Declare("vms.valid");
  stamp = fb.Declare("vms.stamp_s");
  tcp_virtual = fb.Declare3("vms.tcp_virtual");
  tcp_measured = fb.Declare3("vms.tcp_measured");
  v_tcp_virtual = fb.Declare3("vms.v_tcp_virtual");
  hand_scale = fb.Declare("vms.hand_scale");
  for (int i = 0; i < 9; ++i) {
    const int k = fb.Declare("vms.R_world_view." + std::to_string(i / 3) + std::to_string(i % 3));
    if (i == 0) R = k;
  }
  for (int h = 0; h < 2; ++h) {
    const std::string side = kSide[h];
    hand[h] = fb.Declare3("vms.hand_" + side);
    action[h] = fb.Declare("vms.action_" + side);
    in_selection[h] = fb.Declare("vms.in_selection_" + side);
    hand_init[h] = fb.Declare3("vms.hand_init_" + side);
    tracker_init[h] = fb.Declare3("vms.tracker_init_" + side);
  }
}

bool VmsSceneChannels::Bind(const OperatorFeedback& fb) {
  valid = fb.Find("vms.valid");
  if (valid < 0) return false;
  stamp = fb.Find("vms.stamp_s");
  tcp_virtual = fb.Find3("vms.tcp_virtual");
  tcp_measured = fb.Find3("vms.tcp_measured");
  v_tcp_virtual = fb.Find3("vms.v_tcp_virtual");
  hand_scale = fb.Find("vms.hand_scale");
  R = fb.Find("vms.R_world_view.00");
  for (int h = 0; h < 2; ++h) {
    const std::string side = kSide[h];
    hand[h] = fb.Find3("vms.hand_" + side);
    action[h] = fb.Find("vms.action_" + side);
    in_selection[h] = fb.Find("vms.in_selection_" + side);
    hand_init[h] = fb.Find3("vms.hand_init_" + side);
    tracker_init[h] = fb.Find3("vms.tracker_init_" + side);
  }
  return true;
}

void VmsSceneChannels::Write(const VmsSceneView& s, OperatorFeedback& fb) const {
  fb.Set(valid, s.valid ? 1 : 0);
  fb.Set(stamp, s.stamp_s);
  fb.Set3(tcp_virtual, s.p_World_tcp_virtual_m);
  fb.Set3(tcp_measured, s.p_World_tcp_measured_m);
  fb.Set3(v_tcp_virtual, s.v_World_tcp_virtual_m_s);
  fb.Set(hand_scale, s.hand_scale);
  for (int i = 0; i < 9; ++i) fb.Set(R + i, s.R_World_View(i / 3, i % 3));
  for (int h = 0; h < 2; ++h) {
    fb.Set3(hand[h], s.p_World_hand_m[h]);
    fb.Set(action[h], s.action[h]);
    fb.Set(in_selection[h], s.in_selection[h] ? 1 : 0);
    fb.Set3(hand_init[h], s.p_World_hand_init_m[h]);
    fb.Set3(tracker_init[h], s.p_Tracker_hand_init_m[h]);
  }
}

void VmsSceneChannels::Read(const OperatorFeedback& fb, VmsSceneView& s) const {
  s.valid = fb.Get(valid) != 0;
  s.stamp_s = fb.Get(stamp);
  s.p_World_tcp_virtual_m = fb.Get3(tcp_virtual);
  s.p_World_tcp_measured_m = fb.Get3(tcp_measured);
  s.v_World_tcp_virtual_m_s = fb.Get3(v_tcp_virtual);
  s.hand_scale = fb.Get(hand_scale);
  for (int i = 0; i < 9; ++i) s.R_World_View(i / 3, i % 3) = fb.Get(R + i);
  for (int h = 0; h < 2; ++h) {
    s.p_World_hand_m[h] = fb.Get3(hand[h]);
    s.action[h] = static_cast<int8_t>(fb.Get(action[h]));
    s.in_selection[h] = fb.Get(in_selection[h]) != 0;
    s.p_World_hand_init_m[h] = fb.Get3(hand_init[h]);
    s.p_Tracker_hand_init_m[h] = fb.Get3(tracker_init[h]);
  }
}

}  // namespace teletwin::vms
