// Chains the frame's passes: shadow, forward, the technique passes, sky and tonemap. One core for
// the three entry points; they differ only in the output image and what they do with it.
#pragma once

#include <memory>
#include <optional>

#include "frame_view.h"

namespace medusa {

class ShadowPass;
class ForwardPass;
class SkyPass;
class TonemapPass;
class SkinPasses;
class BoaPass;
class CrystalPass;

// The per-frame uniforms for `camera` and a `width` x `height` target: matrices, lights and the
// key light's shadow matrix. Tests that build frames from single passes use it too.
FrameUniforms make_frame_uniforms(const GpuScene& scene, const Camera& camera, uint32_t width, uint32_t height);

class Renderer {
public:
    Renderer(Context& context, FrameGraph& graph, GpuScene& scene, VkFormat outputFormat);
    ~Renderer();

    // Declares every pass of one frame, ending with the tonemap into `output`. The FrameView it
    // builds stays valid until the next call.
    void build_frame(FrameGraph& graph, const Camera& camera, uint32_t width, uint32_t height, ImageRef output,
                     const FrameOptions& options);

    const FrameView& frame() const { return *frame_; }
    bool frame_count() const { return frame_ != nullptr; }

private:
    Context& context_;
    GpuScene& scene_;
    std::unique_ptr<ShadowPass> shadow_;
    std::unique_ptr<ForwardPass> forward_;
    std::unique_ptr<SkyPass> sky_;
    std::unique_ptr<SkinPasses> skin_;
    std::unique_ptr<BoaPass> boa_;
    std::unique_ptr<CrystalPass> crystal_;
    std::unique_ptr<TonemapPass> tonemap_;
    std::unique_ptr<FrameView> frame_;
};

}  // namespace medusa
