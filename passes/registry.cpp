#include "registry.h"

#include "base/forward.h"
#include "base/shadow.h"
#include "base/sky.h"
#include "base/tonemap.h"
#include "boa/boa.h"
#include "bump/bump.h"
#include "crystal/crystal.h"
#include "skin/skin.h"

namespace medusa {

// A frame runs the techniques' passes in this order: the shadow map first, then every technique
// that shades into the HDR and depth targets (the first to draw clears them), the sky behind
// everything, and the tone mapping into the display image last. The standard materials come last
// of the opaque techniques: the floor lies behind most of the rest, and on lavapipe a fragment
// that fails the early depth test is not shaded (docs/benchmark.md). A new technique is one line
// here, before the standard materials.
const TechniqueList& technique_registry()
{
    static const TechniqueList list = {
        &shadow_technique(),  &bump_technique(),     &skin_technique(), &boa_technique(),
        &crystal_technique(), &standard_technique(), &sky_technique(),  &tonemap_technique(),
    };
    return list;
}

}  // namespace medusa
