// Seed 000 (Virtual Manipulation System, RV-2A): the module's one registration function.

#include "scenario/registry.h"
#include "seeds/seed000/vms_factories.h"

namespace teletwin {

ExperimentInfo VmsPositioningExperiment();  // vms_experiment.cpp

void Register_seed000(Registry& registry) {
  RegisterVms(registry);
  registry.AddExperiment(VmsPositioningExperiment(), "seed000 (src/seeds/seed000)");
}

}  // namespace teletwin
