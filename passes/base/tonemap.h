// HDR radiance to the display image (an sRGB format): the scene's exposure and a filmic curve
// (Narkowicz's fit of ACES). It shows another image of the frame unchanged instead when the frame
// asks for one (frame.shownImage: the demo's image viewer). The last technique of a frame.
#pragma once

#include "engine/technique.h"

namespace medusa {

const TechniqueInfo& tonemap_technique();

}  // namespace medusa
