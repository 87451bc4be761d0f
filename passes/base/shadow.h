// The key light's shadow map: the depth of every shadow caster seen from the key light (the first
// shadow-casting light), into frame.shadowMap. Every lit pass samples it.
//
// Passes: "shadow-still" draws the casters whose pose (transform, morph weights) is the same as in
// the frame before into a map kept across frames, in a frame where that set, a pose in it or the
// light changed; "shadow-copy" copies the kept map into frame.shadowMap; "shadow" draws the casters
// that moved over it (or every caster, cleared first, when none stands still).
#pragma once

#include "engine/technique.h"

namespace medusa {

const TechniqueInfo& shadow_technique();

}  // namespace medusa
