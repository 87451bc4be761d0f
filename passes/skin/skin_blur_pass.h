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

// How far a surface's texture space is stretched (UV units per world unit, the larger of
// 1 / |dP/du| and 1 / |dP/dv| of each triangle), by area: `densest`, the 99th percentile, decides
// whether blur 1 can be skipped; `typical`, the 75th, which steps take glsl/skin/skin_blur.frag's
// SKIN_BLUR_SKIP_OUTER form (a step whose sigma is below one texel there). 0: unknown.
struct SurfaceStretch {
    float densest = 0.0f;
    float typical = 0.0f;
};
SurfaceStretch surface_stretch(const Object& object);

class SkinBlurPass {
public:
    SkinBlurPass(Context& context, FrameGraph& graph, const GpuScene& scene);

    struct Chain {
        ImageRef temp;
        std::array<ImageRef, SKIN_GAUSSIANS> blurs;
    };
    // Declares "skin-blur<i>-h/<surface>" and "skin-blur<i>-v/<surface>" for i = 1..6 on targets
    // of `size` texels a side, of which the top-left `texels` are used. `surfaceStretch` is the
    // surface's surface_stretch() in texture-space units (zeros: unknown, blur 1 always runs and
    // no step skips its outer taps).
    Chain add(FrameGraph& graph, ImageRef irradiance, ImageRef stretch, const std::string& surface, float mmPerUnit,
              SurfaceStretch surfaceStretch, uint32_t size, uint32_t texels,
              KernelKind kernel = KernelKind::ExactGaussian);

private:
    // One direction's images, the kernel whose spacing table it reads, and whether its texels
    // are expected narrow (sigma below one texel) nearly everywhere: glsl/skin/skin_blur.frag's
    // SKIN_BLUR_SKIP_OUTER.
    struct Direction {
        ImageRef source, stretch, target;
        KernelKind kind;
        bool narrow;
    };
    void add_direction(FrameGraph& graph, const std::string& name, const Direction& images,
                       const glsl::SkinBlurPush& push, uint32_t texels);

    const GpuScene& scene_;
    std::array<Buffer, 2> spacing_;  // the spacing tables of KernelKind::ExactGaussian and Reference7Tap
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    std::array<PipelineHandle, 2> pipelines_;  // SKIN_BLUR_SKIP_OUTER 0 and 1
};

}  // namespace medusa
