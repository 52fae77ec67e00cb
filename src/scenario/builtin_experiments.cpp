// The experiments `teletwin experiment` can run; each seed's experiment registers here.

#include "scenario/experiment.h"

namespace teletwin {

void RegisterBuiltinExperiments() {
  static bool done = false;
  if (done) return;
  done = true;
  // seed experiments are added here, one line each, e.g.
  //   RegisterExperiment(VmsPositioningExperiment());
  { void RegisterVrPickPlaceExperiment(); RegisterVrPickPlaceExperiment(); }  // seed 003 (scenario/vr_pick_place.cpp)
}

}  // namespace teletwin
