#pragma once
// The loop's output to the operator end: once per robot cycle, first in the tick (stage
// kOperator), every FeedbackSource publishes what it showed after the previous cycle and the
// operator device (and its recording) receives it through OperatorDevice::Feedback. An operator
// model thus perceives the scene as it was before any commander acts on this tick.

#include <string>
#include <vector>

#include "devices/operator_device.h"
#include "devices/operator_feedback.h"
#include "twin/plugin.h"

namespace teletwin {

class FeedbackDelivery : public Plugin {
 public:
  // borrows the sources, the channel and the device
  FeedbackDelivery(std::vector<FeedbackSource*> sources, OperatorFeedback* feedback, OperatorDevice* device, double period_s)
      : sources_(std::move(sources)), feedback_(feedback), device_(device), period_s_(period_s) {}
  std::string Name() const override { return "operator_feedback"; }
  double PeriodS() const override { return period_s_; }
  PluginStatus Update(TickContext& ctx) override {
    for (const FeedbackSource* s : sources_) s->PublishFeedback(ctx.time_s, *feedback_);
    feedback_->stamp_s = ctx.time_s;
    device_->Feedback(ctx.time_s, *feedback_);
    return PluginStatus::kContinue;
  }

 private:
  std::vector<FeedbackSource*> sources_;
  OperatorFeedback* feedback_;
  OperatorDevice* device_;
  double period_s_;
};

}  // namespace teletwin
