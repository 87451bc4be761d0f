// The environment behind the scene: a full-screen triangle at the far plane, depth-tested so that
// it only covers pixels nothing else drew. Declared after every technique that draws geometry.
#pragma once

#include "engine/technique.h"

namespace medusa {

const TechniqueInfo& sky_technique();

}  // namespace medusa
