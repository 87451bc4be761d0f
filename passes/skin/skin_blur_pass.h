// The skin blur chain: six separable Gaussian steps, blur i from blur i-1 with the variance
// difference v_i - v_(i-1) (the first from the irradiance with v_1), each a horizontal pass into
// "skin/temp/<surface>" and a vertical pass into "skin/blur<i>/<surface>". A step's sigma is its
// width in millimetres over mmPerUnit times the stretch map, so the width is constant on the
// surface at every detail scale; glsl/skin/skin_blur.frag gives each step exactly its variance
// at any texel size. When blur 1's variance is below kSubTexelVariance everywhere on the surface
// (texels wider than about 0.35 mm), blur 1 is the irradiance itself, as in GPU Gems 3, and
// blur 2 adds all of v_2.
#pragma once

#include <array>

#include "engine/frame_view.h"
#include "skin_profile.h"

namespace medusa {

// Below this variance (texels^2) a Gaussian changes a texel by less than the test tolerance
// allows (docs/skin.md): blur 1 is then skipped. A texel's own footprint has 1/12.
inline constexpr float kSubTexelVariance = 0.05f;

// The stretch (UV units per world unit) at the surface's densest texels: the 99th percentile by
// area over its triangles of 1 / |dP/du| and 1 / |dP/dv|. Decides whether blur 1 can be skipped.
float densest_stretch(const Object& object);

class SkinBlurPass {
public:
    SkinBlurPass(Context& context, FrameGraph& graph, const GpuScene& scene);

    struct Chain {
        ImageRef temp;
        std::array<ImageRef, SKIN_GAUSSIANS> blurs;
    };
    // Declares "skin-blur<i>-h/<surface>" and "skin-blur<i>-v/<surface>" for i = 1..6 on targets
    // of `size` texels a side, of which the top-left `texels` are used. `densestStretch` is the
    // surface's densest_stretch() (0: unknown, blur 1 always runs).
    Chain add(FrameGraph& graph, ImageRef irradiance, ImageRef stretch, const std::string& surface, float mmPerUnit,
              float densestStretch, uint32_t size, uint32_t texels, KernelKind kernel = KernelKind::ExactGaussian);

private:
    // One direction's images and the kernel whose spacing table it reads.
    struct Direction {
        ImageRef source, stretch, target;
        KernelKind kind;
    };
    void add_direction(FrameGraph& graph, const std::string& name, const Direction& images,
                       const glsl::SkinBlurPush& push, uint32_t texels);

    const GpuScene& scene_;
    std::array<Buffer, 2> spacing_;  // the spacing tables of KernelKind::ExactGaussian and Reference7Tap
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
