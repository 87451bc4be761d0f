// The skin in screen space: the mesh drawn normally into frame.hdr (depth-tested against
// frame.depth, loaded), reading the six blurred targets in the used sub-rectangle (uv * scale).
// SkinScreenCompositePass: the same shader for the screen method, reading the screen-space blurred
// irradiance at its pixel (skin_composite.frag with SKIN_SCREEN_DIFFUSE).
#pragma once

#include <array>

#include "skin_surface.h"

namespace medusa {

class SkinCompositePass : SkinSurfacePass {
public:
    SkinCompositePass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    // Declares "skin-composite/<surface>".
    void add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
             const FacialMaps& facial, const std::array<ImageRef, SKIN_GAUSSIANS>& blurs, const SkinPush& push);

private:
    ScenePipeline pipeline_;
};

class SkinScreenCompositePass : SkinSurfacePass {
public:
    SkinScreenCompositePass(Context& context, FrameGraph& graph, const GpuScene& scene, const SkinShared& shared);

    // Declares "skin-composite/<surface>": `diffuse` is skin_screen_blur_pass's output, `viewDepth`
    // the screen light pass's.
    void add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
             const FacialMaps& facial, ImageRef diffuse, ImageRef viewDepth, const SkinPush& push);

private:
    ScenePipeline pipeline_;
};

}  // namespace medusa
