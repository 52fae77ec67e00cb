// Seed 003 (VR controller teleoperation, UR5): the module's one registration function.

#include "seeds/seed003/vr_pick_place.h"

namespace teletwin {

void Register_seed003(Registry& registry) { RegisterVrPickPlace(registry); }

}  // namespace teletwin
