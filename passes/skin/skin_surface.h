// What the two passes that draw a skin surface with sets 0-3 share (the texture-space lighting
// and the screen-space composite): their push constants, the bump sets and tables they read, the
// set-3 layout, and how they bind and draw.
#pragma once

#include "engine/frame_view.h"
#include "engine/kept_image.h"
#include "glsl/skin/skin_shared.h"
#include "passes/bump/bump_sets.h"

namespace medusa {

using SkinPush = glsl::SkinPush;
static_assert(sizeof(SkinPush) == 128, "glsl/skin/skin_shared.h: SkinPush (128 bytes: the push-constant minimum)");

// The inputs both passes read: the bump sets and the specular lookup tables.
struct SkinShared {
    const BumpSets& bump;
    const Image& beckmann;
    const Image& rhod;
};

// The facial shadow pass's outputs (skin_shadow_pass.h).
struct FacialMaps {
    ImageRef depth;  // the key light's depth of the surface
    ImageRef entry;  // N.L where the key light enters the surface
};

// The table views and the samplers of set 3.
struct SkinTables {
    VkImageView beckmann, rhod;
    VkSampler compare, nearest, linear;
};

// Every skin pass reads the skin's textures (albedo, bump slopes) trilinear. In texture space the
// footprint is round; in the screen passes anisotropic filtering was measured to change nothing
// visible and to cost x2.2 the composite on lavapipe (docs/skin.md, "Texture filtering").
constexpr TextureFilter kSkinTextureFilter = TextureFilter::Trilinear;

// What the passes record with: one skin surface drawn with sets 0-3.
struct SkinSurfaceDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    VkDescriptorSetLayout setLayout;
    SkinTables tables;
    const GpuScene* scene;
    const GpuObject* object;
    VkDescriptorSet bumpSet;
    ImageRef shadowMap;
    FacialMaps facial;
    SkinPush push;
};
// A set 3 of `draw.setLayout` with the facial shadow and the tables written (more may be added).
DescriptorWriter skin_set_writer(PassContext& ctx, const SkinSurfaceDraw& draw);
// Binds the pipeline and sets 0 (frame), 2 (bump) and 3 (`skinSet`), and pushes the constants.
void bind_skin_surface(PassContext& ctx, const SkinSurfaceDraw& draw, VkDescriptorSet skinSet);
// bind_skin_surface, then draws the surface (binding its mesh and material set).
void draw_skin_surface(PassContext& ctx, const SkinSurfaceDraw& draw, VkDescriptorSet skinSet);
// The images a pass that binds set 3 samples: the frame's shadow map and the surface's facial maps.
void declare_skin_maps(PassBuilder& pass, const FrameView& frame, const FacialMaps& facial);
// declare_skin_maps, and the frame's morphed vertices as vertex input (a pass that draws meshes).
void declare_skin_inputs(PassBuilder& pass, const FrameView& frame, const FacialMaps& facial);

// The common part of the two pass objects: set 3 has `set3Samplers` samplers from binding 0 on
// (the facial maps, the two tables, and what the pass adds); the derived pass creates its pipeline
// against layout_. Both passes declare the facial maps as sampled (declare_facial_maps).
class SkinSurfacePass {
protected:
    SkinSurfacePass(Context& context, const GpuScene& scene, const SkinShared& shared, uint32_t set3Samplers);
    SkinSurfaceDraw surface_draw(VkPipeline pipeline, const FrameView& frame, const GpuObject& object,
                                 const FacialMaps& facial, const SkinPush& push) const;
    // The defines of the surface's pipeline: the frame's bump form, the surface's map count and
    // its material's (material_defines).
    std::vector<std::string> surface_defines(const FrameView& frame, const GpuObject& object) const
    {
        return joined_defines(shared_.bump.defines(object, bump_form(frame.options)), material_defines(object));
    }
    // What the passes' PipelineVariants::check compiles at start.
    static std::vector<std::string> surface_check_defines()
    {
        return joined_defines(bump_check_defines(), material_check_defines());
    }

    const GpuScene& scene_;
    SkinShared shared_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
};

}  // namespace medusa
