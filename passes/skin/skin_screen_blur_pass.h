// The screen method's diffusion of one skin surface: its screen irradiance blurred by the
// profile's kernel (skin_screen_kernel.h) along x into "skin/screen-temp/<surface>", then along y
// into "skin/screen-diffuse/<surface>" (skin_screen_blur.frag). Both passes depth-test against the
// surface's own depth buffer, so only its pixels are shaded.
#pragma once

#include <array>
#include <string>

#include "engine/frame_view.h"
#include "glsl/skin/skin_shared.h"
#include "skin_screen_light_pass.h"

namespace medusa {

class SkinScreenBlurPass {
public:
    SkinScreenBlurPass(Context& context, FrameGraph& graph, const GpuScene& scene);

    struct Output {
        ImageRef temp, diffuse;  // diffuse: the blurred irradiance
    };
    // With a kernel of `taps` taps (one of kScreenKernelTapChoices).
    Output add(FrameGraph& graph, const FrameView& frame, const SkinScreenLightPass::Output& lit,
               const std::string& surface, float mmPerUnit, int taps);

private:
    const Buffer& kernel_buffer(int taps) const;

    const GpuScene& scene_;
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
    std::array<Buffer, 3> kernels_;  // one uniform buffer per kScreenKernelTapChoices entry
};

}  // namespace medusa
