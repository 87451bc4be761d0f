// GPU texels to linear float pixels: what readbacks, pass dumps and screenshots decode.
#pragma once

#include <string>

#include "resources.h"
#include "scene.h"

namespace medusa {

// Tightly packed texels of mip 0 (as copied to a buffer) to linear float pixels; sRGB formats are
// decoded. Supports the formats the passes render to; throws std::logic_error for others.
ImageData decode_texels(const void* data, const ImageDesc& desc, const std::string& name);

}  // namespace medusa
