// Skin by texture-space diffusion (docs/skin.md, techniques.md section 1). For every skin surface
// in turn: facial shadow -> texture-space lighting (+ stretch) -> six separable blur steps ->
// screen-space composite into frame.hdr. Every surface uses logical images of the same names and
// shapes with disjoint lifetimes, so the graph's pool gives all of them one set of targets.
//
// Pass names (the bench sums every "skin-" pass but "skin-composite" as texture-space time):
//   skin-shadow/<surface>, skin-light/<surface>, skin-blur<i>-h/<surface>, skin-blur<i>-v/<surface>
//   (i = 1..6), skin-composite/<surface>; <surface> is the object's name.
// Images: skin/shadow, skin/irradiance, skin/stretch, skin/temp, skin/blur<i>, each "/<surface>".
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "frame_view.h"
#include "skin_lut.h"

namespace medusa {

class BumpSets;
class SkinShadowPass;
class SkinLightingPass;
class SkinBlurPass;
class SkinCompositePass;
struct SkinShared;

// Bytes of the pool images holding the last frame's skin texture-space targets.
VkDeviceSize texture_space_bytes(const FrameGraph& graph);

class SkinPasses {
public:
    static constexpr uint32_t kTextureSize = 1024;

    SkinPasses(Context& context, FrameGraph& graph, const GpuScene& scene);
    ~SkinPasses();
    void add(FrameGraph& graph, const FrameView& frame);

    // The frame's skinDetailScale (renderer): --detail-scale, else the shot's, else automatic
    // from the skin surfaces' projected bounding spheres (engine/detail_scale.h).
    static float choose_detail_scale(const FrameOptions& options, const GpuScene& scene, const Camera& camera,
                                     uint32_t height);

    // Test and documentation switches.
    void set_texture_size(uint32_t size) { size_ = size; }  // side of every texture-space target
    void set_kernel(KernelKind kind) { kernel_ = kind; }

    struct Surface {
        std::string name;
        const GpuObject* object = nullptr;
        SkinParams params;
        uint32_t texels = 0;  // used texels a side
        ImageRef shadow, irradiance, stretch, temp;
        std::array<ImageRef, 6> blurs;
    };
    // The surfaces of the last add(), in processing order.
    const std::vector<Surface>& surfaces() const { return surfaces_; }

private:
    const GpuScene& scene_;
    std::unique_ptr<BumpSets> bump_;
    Image beckmann_, rhod_;
    std::unique_ptr<SkinShared> shared_;
    std::unique_ptr<SkinShadowPass> shadow_;
    std::unique_ptr<SkinLightingPass> lighting_;
    std::unique_ptr<SkinBlurPass> blur_;
    std::unique_ptr<SkinCompositePass> composite_;
    std::vector<SkinParams> params_;  // per skin object, validated once
    uint32_t size_ = kTextureSize;
    KernelKind kernel_ = KernelKind::ExactGaussian;
    std::vector<Surface> surfaces_;
};

}  // namespace medusa
