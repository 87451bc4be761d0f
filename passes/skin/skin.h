// Skin by texture-space diffusion (docs/skin.md, docs/techniques.md section 1). For every "skin"
// object in turn: facial shadow -> texture-space geometry (+ stretch) -> texture-space lighting ->
// six separable blur steps -> screen-space composite into frame.hdr. Every surface uses logical
// images of the same names and shapes with disjoint lifetimes, so the graph's pool gives all of
// them one set of targets; the facial maps and the geometry are the surface's own, kept across
// frames.
//
// Pass names: skin-shadow/<surface>, skin-triangles/<surface>, skin-geometry/<surface>,
// skin-light/<surface>, skin-blur<i>-h/<surface>, skin-blur<i>-v/<surface> (i = 1..6) in bench
// group "skin.texture-space", and skin-composite/<surface> in "skin.composite"; <surface> is the
// object's name.
// Images: skin/shadow, skin/entry, skin/triangles, skin/position, skin/normals, skin/albedo,
// skin/stretch, skin/irradiance, skin/temp, skin/blur<i>, each "/<surface>".
// Options: --detail-scale (skinDetailScale; a shot may set it as "skinDetailScale"), --seam-mask,
// --seam-gutter, --skin-method (texture: the above; screen: facial shadow -> screen-space
// irradiance -> two screen-space blur passes -> the same composite, docs/skin.md "Screen-space
// diffusion") and --sss-samples (the screen method's kernel taps).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/technique.h"
#include "skin_blur_pass.h"
#include "skin_lighting_pass.h"
#include "skin_profile.h"
#include "skin_surface.h"

namespace medusa {

class BumpSets;
class SkinShadowPass;
class SkinGeometryPass;
class SkinLightingPass;
class SkinCompositePass;
class SkinScreenLightPass;
class SkinScreenBlurPass;
class SkinScreenCompositePass;
struct SkinShared;
struct FacialLight;

const Option& detail_scale_option();
const Option& seam_mask_option();
const Option& seam_gutter_option();
const Option& skin_method_option();
const Option& sss_samples_option();
const TechniqueInfo& skin_technique();

class SkinTechnique final : public Technique {
public:
    explicit SkinTechnique(const TechniqueSetup& setup);
    ~SkinTechnique() override;

    void declare(FrameGraph& graph, const FrameView& frame) override;
    // skinDetailScale of each surface, the skin surfaces and the bytes of their texture-space targets.
    std::vector<ReportLine> report(const FrameGraph& graph) const override;

    // A surface's skinDetailScale this frame: the detail-scale option's value (for every surface),
    // else automatic from that surface's own projected bounding sphere (passes/skin/detail_scale.h).
    float choose_detail_scale(const FrameView& frame, const GpuObject& object) const;
    // Bytes of the pool images holding the last frame's texture-space targets, and those of the
    // screen method's targets (0 where the other method ran).
    VkDeviceSize texture_space_bytes(const FrameGraph& graph) const;
    VkDeviceSize screen_space_bytes(const FrameGraph& graph) const;
    // Bytes of the images each surface keeps across frames, outside the shared targets above:
    // its facial maps (skin_shadow_pass.h) and, once the texture method has lit it, its
    // triangle ids, geometry and stretch map (skin_geometry_pass.h).
    VkDeviceSize kept_bytes() const;
    // The last frame's scale of the surface named `surface`, or the largest over the surfaces.
    float last_detail_scale(const std::string& surface = "") const;

    // Test and documentation switches.
    // Side of every texture-space target; before the first frame (the images a surface keeps
    // across frames are made at the size of their first frame).
    void set_texture_size(uint32_t size) { size_ = size; }
    float surface_border(size_t surface) const
    {
        return borders_.at(surface);
    }  // texture-space border of skin object `surface`
    void set_kernel(KernelKind kind) { kernel_ = kind; }

private:
    struct Surface {
        std::string name;
        const GpuObject* object = nullptr;
        float detailScale = 1.0f;
        FacialMaps facial;
        ImageRef irradiance, stretch, temp;  // texture method
        std::array<ImageRef, SKIN_GAUSSIANS> blurs;
        std::vector<ImageRef> screenImages;  // screen method: its targets, the blurred irradiance last
    };
    SkinPush surface_push(const FrameView& frame, const GpuObject& object, const SkinParams& params,
                          const FacialLight& light, uint32_t texels, float border) const;
    bool stitched(const FrameView& frame, size_t i) const;  // the surface's seam copies are drawn
    Surface add_surface(FrameGraph& graph, const FrameView& frame, size_t i);
    void add_texture_space(FrameGraph& graph, const FrameView& frame, size_t i, Surface& s, const SkinPush& push);
    void add_screen_space(FrameGraph& graph, const FrameView& frame, size_t i, Surface& s, const SkinPush& push);

    const GpuScene& scene_;
    std::vector<const GpuObject*> objects_;
    std::vector<SkinParams> params_;       // per skin object, validated once
    std::vector<SurfaceStretch> stretch_;  // per skin object (SkinBlurPass), in UV units
    std::vector<GutterMesh> gutters_;      // per skin object: its seam copies
    std::vector<float> borders_;           // per skin object: the texture-space border its copies need
    std::unique_ptr<BumpSets> bump_;
    Image beckmann_, rhod_;
    std::unique_ptr<SkinShared> shared_;
    std::unique_ptr<SkinShadowPass> shadow_;
    std::unique_ptr<SkinGeometryPass> geometry_;
    std::unique_ptr<SkinLightingPass> lighting_;
    std::unique_ptr<SkinBlurPass> blur_;
    std::unique_ptr<SkinCompositePass> composite_;
    std::unique_ptr<SkinScreenLightPass> screenLight_;
    std::unique_ptr<SkinScreenBlurPass> screenBlur_;
    std::unique_ptr<SkinScreenCompositePass> screenComposite_;
    uint32_t size_;
    KernelKind kernel_ = KernelKind::ExactGaussian;
    std::vector<Surface> surfaces_;
};

}  // namespace medusa
