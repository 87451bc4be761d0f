// The screen method's irradiance of one skin surface (docs/skin.md, "Screen-space diffusion"): the
// texture-space lighting pass's irradiance (the same lights, shadows, energy term, pre-scatter
// albedo and translucency: skin_irradiance() in skin_screen_light.frag) drawn from the camera, one
// sample per pixel, into "skin/screen-irradiance/<surface>" (RGBA16F, alpha 1 on skin) and
// "skin/screen-depth/<surface>" (R32F: view depth in world units, 0 off the skin), over the
// surface's own depth buffer "skin/screen-zbuffer/<surface>", which the blur passes test against
// so that only skin pixels pay.
#pragma once

#include "skin_surface.h"

namespace medusa {

inline constexpr const char* kSkinScreenSpaceGroup = "skin.screen-space";

class SkinScreenLightPass : SkinSurfacePass {
public:
    SkinScreenLightPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    struct Output {
        ImageRef irradiance, viewDepth, zbuffer;
    };
    // Declares "skin-screen-light/<surface>" at the frame's size.
    Output add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
               const FacialMaps& facial, const SkinPush& push);

private:
    PipelineVariants pipelines_;  // one per bump form and map count
};

}  // namespace medusa
