// Bump mapping is a building block of the skin and boa materials (glsl/bump/bump.glsl, BumpSets),
// not a material of its own. As a technique it declares what they share: the --bump-form option
// (screen-space, surface-gradient or normal-map, switchable per frame) and its bench sweep.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/technique.h"
#include "glsl/bump/bump_shared.h"

namespace medusa {

enum class BumpForm : uint32_t {
    ScreenSpace = BUMP_SCREEN_SPACE,
    SurfaceGradient = BUMP_SURFACE_GRADIENT,
    NormalMap = BUMP_NORMAL_MAP,
};

const Option& bump_form_option();
// The frame's form.
BumpForm bump_form(const OptionValues& options);
// The defines that fix glsl/bump/bump.glsl's form and number of displacement maps (0-2) in a
// pipeline ("BUMP_FORM=0u", "BUMP_MAPS=2u"), for PipelineVariants / ScenePipeline.
std::vector<std::string> bump_defines(BumpForm form, uint32_t mapCount);
// One such pair, for checking at start that a bumping shader compiles (PipelineVariants::check).
inline std::vector<std::string> bump_check_defines()
{
    return bump_defines(BumpForm::ScreenSpace, 2);
}
// The option's value for `form` ("screen-space", ...).
const std::string& bump_form_name(BumpForm form);

const TechniqueInfo& bump_technique();

}  // namespace medusa
