// The key light's shadow map: the depth of every shadow caster seen from the key light (the first
// shadow-casting light), into frame.shadowMap. Every lit pass samples it.
#pragma once

#include "engine/technique.h"

namespace medusa {

const TechniqueInfo& shadow_technique();

}  // namespace medusa
