// Texture-space lighting of one skin surface: the mesh rasterized at its UVs into the used
// sub-rectangle of "skin/irradiance/<surface>" (RGBA16F: irradiance from every light, shadowed by
// the facial shadow map, times 1 - rho_s rhodTex(N.L), times the pre-scatter albedo; alpha 1 on
// covered texels) and "skin/stretch/<surface>" (RG16F: UV units per world unit along u and v).
#pragma once

#include "engine/frame_view.h"
#include "glsl/skin/skin_shared.h"
#include "passes/bump/bump_sets.h"

namespace medusa {

using SkinPush = glsl::SkinPush;
static_assert(sizeof(SkinPush) == 128, "glsl/skin/skin_shared.h: SkinPush layout (128 bytes: the push-constant minimum)");

// What the lighting and composite passes share: the bump sets and the lookup tables.
struct SkinShared {
    const BumpSets& bump;
    const Image& beckmann;
    const Image& rhod;
};

// The set-3 bindings both passes start with: the facial shadow (compare and raw) and the tables.
struct SkinTables {
    VkImageView beckmann, rhod;
    VkSampler compare, nearest, linear;
};
SkinTables skin_tables(const SkinShared& shared, const GpuScene& scene);
void write_skin_tables(DescriptorWriter& writer, const SkinTables& tables, VkImageView facialShadow);

class SkinLightingPass {
public:
    SkinLightingPass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    struct Output {
        ImageRef irradiance, stretch;
    };
    // Declares "skin-light/<surface>"; `facialShadow` is the surface's facial shadow map (or any
    // depth image when the scene has no key light, push.facialShadowPresent = 0).
    Output add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
               ImageRef facialShadow, const SkinPush& push, uint32_t size);

private:
    const GpuScene& scene_;
    SkinShared shared_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
