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

// A frame runs the techniques' passes in this order: the shadow map first, the standard
// materials next (they clear the HDR and depth targets), then every technique that shades into
// them, the sky behind everything, and the tone mapping into the display image last. A new
// technique is one line here, before the sky.
const TechniqueList& technique_registry()
{
    static const TechniqueList list = {
        &shadow_technique(), &standard_technique(), &bump_technique(), &skin_technique(),
        &boa_technique(),    &crystal_technique(),  &sky_technique(),  &tonemap_technique(),
    };
    return list;
}

}  // namespace medusa
