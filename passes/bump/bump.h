// Bump mapping is a building block of the skin and boa materials (glsl/bump/bump.glsl, BumpSets),
// not a material of its own. As a technique it declares what they share: the --bump-form option
// (screen-space, surface-gradient or normal-map, switchable per frame) and its bench sweep.
#pragma once

#include <cstdint>

#include "engine/technique.h"
#include "glsl/bump/bump_shared.h"

namespace medusa {

enum class BumpForm : uint32_t {
    ScreenSpace = BUMP_SCREEN_SPACE,
    SurfaceGradient = BUMP_SURFACE_GRADIENT,
    NormalMap = BUMP_NORMAL_MAP,
};

const Option& bump_form_option();
// The frame's form (a push constant of every shader that bumps).
BumpForm bump_form(const OptionValues& options);
// The option's value for `form` ("screen-space", ...).
const std::string& bump_form_name(BumpForm form);

const TechniqueInfo& bump_technique();

}  // namespace medusa
