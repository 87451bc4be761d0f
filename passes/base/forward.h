// The standard material: opaque objects lit by every light, shadowed by the key light, into the
// HDR target. Its pass clears the HDR and depth targets: it is the first to draw the scene from
// the camera. The material takes no technique parameters (only the common ones: baseColor,
// roughness, specular and the textures).
#pragma once

#include "engine/technique.h"

namespace medusa {

const TechniqueInfo& standard_technique();

}  // namespace medusa
