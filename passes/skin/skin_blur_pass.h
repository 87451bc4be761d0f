// The skin blur chain: six separable Gaussian steps, blur i from blur i-1 with the variance
// difference v_i - v_(i-1) (the first from the irradiance with v_1), each a horizontal pass into
// "skin/temp/<surface>" and a vertical pass into "skin/blur<i>/<surface>". Taps are spaced by the
// step's sigma in millimetres over mmPerUnit times the stretch map, so the width is constant on
// the surface at every detail scale; they are clamped to the used sub-rectangle.
#pragma once

#include <array>

#include "engine/frame_view.h"
#include "skin_profile.h"

namespace medusa {

class SkinBlurPass {
public:
    SkinBlurPass(Context& context, FrameGraph& graph, const GpuScene& scene);

    struct Chain {
        ImageRef temp;
        std::array<ImageRef, SKIN_GAUSSIANS> blurs;
    };
    // Declares "skin-blur<i>-h/<surface>" and "skin-blur<i>-v/<surface>" for i = 1..6 on targets
    // of `size` texels a side, of which the top-left `texels` are used.
    Chain add(FrameGraph& graph, ImageRef irradiance, ImageRef stretch, const std::string& surface, float mmPerUnit,
              uint32_t size, uint32_t texels, KernelKind kernel = KernelKind::ExactGaussian);

private:
    void add_direction(FrameGraph& graph, const std::string& name, ImageRef source, ImageRef stretch, ImageRef target,
                       const glsl::SkinBlurPush& push, uint32_t texels);

    const GpuScene& scene_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
