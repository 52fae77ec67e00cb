// The experiments `teletwin experiment` can run; each seed's experiment registers here.

#include "scenario/experiment.h"

namespace teletwin {

void RegisterBuiltinExperiments() {
  static bool done = false;
  if (done) return;
  done = true;
  // seed experiments are added here, one line each, e.g.
  //   RegisterExperiment(VmsPositioningExperiment());
  ExperimentInfo VmsPositioningExperiment(); RegisterExperiment(VmsPositioningExperiment());  // scenario/vms_experiment.cpp
}

}  // namespace teletwin
