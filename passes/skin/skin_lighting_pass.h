// "skin-light/<surface>": the texture-space lighting of one skin surface, every frame. A
// full-screen pass over the used sub-rectangle that lights each texel's surface point (from
// skin_geometry_pass.h) into "skin/irradiance/<surface>" (RGBA16F: irradiance from every light,
// shadowed by the facial shadow map, times 1 - rho_s rhodTex(N.L), times the pre-scatter albedo;
// alpha 1 on covered texels).
#pragma once

#include "skin_geometry_pass.h"
#include "skin_surface.h"

namespace medusa {

class SkinLightingPass : SkinSurfacePass {
public:
    SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    // `facial` holds the surface's facial maps (cleared ones when the scene has no key light,
    // push.facialShadowPresent = 0). Returns the irradiance.
    ImageRef add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
                 const FacialMaps& facial, const SurfaceGeometry& geometry, const SkinPush& push, uint32_t size);

private:
    DescriptorSetLayoutHandle geometrySetLayout_;
    PipelineLayoutHandle lightingLayout_;
    PipelineHandle lightingPipeline_;
};

}  // namespace medusa
