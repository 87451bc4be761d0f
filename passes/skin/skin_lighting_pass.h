// Texture-space lighting of one skin surface: the mesh rasterized at its UVs into the used
// sub-rectangle of "skin/irradiance/<surface>" (RGBA16F: irradiance from every light, shadowed by
// the facial shadow map, times 1 - rho_s rhodTex(N.L), times the pre-scatter albedo; alpha 1 on
// covered texels) and "skin/stretch/<surface>" (RG16F: UV units per world unit along u and v).
#pragma once

#include "skin_surface.h"

namespace medusa {

class SkinLightingPass : SkinSurfacePass {
public:
    SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    struct Output {
        ImageRef irradiance, stretch;
    };
    // Declares "skin-light/<surface>"; `facial` holds the surface's facial maps (cleared ones when
    // the scene has no key light, push.facialShadowPresent = 0).
    Output add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
               const FacialMaps& facial, const SkinPush& push, uint32_t size);

private:
    PipelineHandle pipeline_;
};

}  // namespace medusa
