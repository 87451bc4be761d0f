// Rainbow boa scales: every "boa" object, shaded by glsl/boa/boa.frag (Stam's diffraction grating
// plus diffuse and specular) on a normal bumped by its scale displacement maps in the frame's
// bump form, into the HDR and depth targets. Material keys: gratingSpacingNm (d, default 1600),
// roughness (specular lobe; Stam's r = 1 / roughness, default 0.3), orders (N, default 3),
// diffractionStrength (default 1), and bumpHeight / uvScale (passes/bump/bump_sets.h; bumpHeight
// default 0.002 world units). docs/boa.md.
#pragma once

#include "engine/technique.h"
#include "glsl/boa/boa_shared.h"

namespace medusa {

using BoaPush = glsl::BoaPush;
static_assert(sizeof(BoaPush) == 40, "glsl/boa/boa_shared.h: BoaPush layout");

// Reads (and so validates) the boa keys of one material; the bump keys are read too.
BoaPush read_boa_params(const ParamReader& reader);

const TechniqueInfo& boa_technique();

}  // namespace medusa
