// The standard material: opaque objects lit by every light, shadowed by the key light, into the
// HDR target. Its pass runs after the other opaque techniques (passes/registry.cpp), so that the
// floor is not shaded where they cover it. The material takes no technique parameters (only the
// common ones: baseColor, roughness, specular and the textures).
#pragma once

#include "engine/technique.h"

namespace medusa {

const TechniqueInfo& standard_technique();

}  // namespace medusa
