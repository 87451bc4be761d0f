// Texture-space lighting of one skin surface: the mesh rasterized at its UVs into the used
// sub-rectangle of "skin/irradiance/<surface>" (RGBA16F: irradiance from every light, shadowed by
// the facial shadow map, times 1 - rho_s rhodTex(N.L), times the pre-scatter albedo; alpha 1 on
// covered texels) and "skin/stretch/<surface>" (RG16F: UV units per world unit along u and v).
#pragma once

#include <glm/glm.hpp>

#include "frame_view.h"
#include "normal_from_height.h"

namespace medusa {

// Push constants of the lighting and composite shaders (SkinPush in glsl/skin_common.glsl).
struct SkinPush {
    glm::mat4 facialViewProj{1.0f};
    glm::vec4 material{0.0f};  // mmPerUnit, mixRatio, roughness m, rhoS
    glm::vec4 facial{0.0f};    // translucency, detail scale, light near, light far
    glm::vec4 info{0.0f};      // orthographic light, facial shadow present, bump form, texels used
    glm::vec4 extra{0.0f};     // normal offset (world), target size, seam mask on
};
static_assert(sizeof(SkinPush) <= 128, "push constants are limited to 128 bytes");

// What the lighting and composite passes share: the bump sets and the lookup tables.
struct SkinShared {
    const BumpSets& bump;
    const Image& beckmann;
    const Image& rhod;
};

class SkinLightingPass {
public:
    SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    struct Output {
        ImageRef irradiance, stretch;
    };
    // Declares "skin-light/<surface>"; `facialShadow` is the surface's facial shadow map (or any
    // depth image when the scene has no key light, push.info.y = 0).
    Output add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
               ImageRef facialShadow, const SkinPush& push, uint32_t size);

private:
    Context& context_;
    const GpuScene& scene_;
    SkinShared shared_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
