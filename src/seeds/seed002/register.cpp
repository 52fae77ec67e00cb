// Seed 002 (VR ball catching, KUKA KR6): the module's one registration function.

#include "seeds/seed002/catching_factories.h"

namespace teletwin {

void Register_seed002(Registry& registry) { RegisterCatching(registry); }

}  // namespace teletwin
