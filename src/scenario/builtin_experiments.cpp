// The experiments `teletwin experiment` can run; each seed's experiment registers here.

#include "scenario/experiment.h"

namespace teletwin {

// each seed's experiment registration, defined in its own scenario/*.cpp
void RegisterVrPickPlaceExperiment();
ExperimentInfo VmsPositioningExperiment();

void RegisterBuiltinExperiments() {
  static bool done = false;
  if (done) return;
  done = true;
  RegisterVrPickPlaceExperiment();  // seed 003 (scenario/vr_pick_place.cpp)
  RegisterExperiment(VmsPositioningExperiment());  // seed 000 (scenario/vms_experiment.cpp)
}

}  // namespace teletwin
