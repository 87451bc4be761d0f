// The facial shadow pass: the key light's depth map of one skin surface, with the light's frustum
// fitted to the surface's bounding sphere, drawn into the used sub-rectangle (skinDetailScale) of
// its own depth target, with the cosine of the light where it enters the surface beside it. The
// lighting pass reads them for shadows and for the light let through thin parts (the thickness
// from the depth difference, the entering irradiance from the cosine).
#pragma once

#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "skin_surface.h"

namespace medusa {

struct FacialLight {
    bool present = false;  // the scene has a shadow-casting (key) light
    glm::mat4 viewProj{1.0f};
    float nearPlane = 0.0f, farPlane = 1.0f;  // light-space depth range, world units
    bool orthographic = true;                 // directional key light
};

class SkinShadowPass {
public:
    SkinShadowPass(Context& context, FrameGraph& graph, const GpuScene& scene);

    // The key light (the first shadow-casting light) fitted to `bounds`.
    static FacialLight facial_light(const Scene& scene, const Sphere& bounds);

    // Declares "skin-shadow/<surface>" writing "skin/shadow/<surface>" (D32) and
    // "skin/entry/<surface>" (R16F), size^2, in their top-left texels^2. The surface keeps both
    // maps across frames: the pass runs only in a frame whose light, pose (transform and morph
    // weights) or used texels differ from those they were last drawn with.
    FacialMaps add(FrameGraph& graph, const FrameView& frame, const GpuObject& object, const std::string& surface,
                   const FacialLight& light, uint32_t size, uint32_t texels);

    // Bytes of the surfaces' facial maps (kept across frames, two per surface).
    VkDeviceSize kept_bytes() const;

private:
    struct FacialKey {
        bool present = false;
        glm::mat4 viewProj{0.0f}, transform{0.0f};
        std::vector<float> weights;
        uint32_t texels = 0;  // 0: not drawn yet
        bool operator==(const FacialKey&) const = default;
    };
    struct FacialCache {
        Image depth, entry;
        FacialKey drawn;
    };
    Context& context_;
    std::map<const GpuObject*, FacialCache> caches_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
