// The techniques this program has, in the order a frame declares them.
#pragma once

#include "engine/technique.h"

namespace medusa {

const TechniqueList& technique_registry();

}  // namespace medusa
