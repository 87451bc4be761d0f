// Bump-mapping inputs shared by every pass that includes glsl/bump/bump.glsl:
//  - slope_map_from_height(): the tangent-space normal map derived on the CPU from a height map,
//    stored as its slopes, so that the normal-map form can be compared with the two height-based
//    forms in one run;
//  - BumpSets: descriptor set BUMP_SET (2 by default) of glsl/bump/bump.glsl for each object with
//    displacement maps: the height maps (two of one size summed into one: half the taps), the
//    bump uniforms (world displacement per map, mean world size of one UV unit) and the derived
//    slope maps.
// Material keys (read by read_bump_params, through the technique's ParamReader):
//   "bumpHeight": world displacement of a height of 1, a number or one number per displacement map;
//   "uvScale":    world size of one UV unit, a number or [u, v]; default: measured on the mesh.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu_scene.h"
#include "engine/params.h"
#include "glsl/bump/bump_shared.h"
#include "passes/bump/bump.h"

namespace medusa {

// The tangent-space normal map of `height` (one channel, tiling) displaced by `heightWorld` world
// units per unit height, as its slopes per UV unit: (-k dh/du, +k dh/dv) with k = heightWorld, in
// the glTF frame (T along +u, B along -v), two channels (uploaded as RG16F). Each slope is the
// forward difference to the next texel, so it belongs half a texel further along its axis (the
// shader samples it there). The normal at a pixel is
// normalize(s.x / |dP/du| T + s.y / |dP/dv| B + N) with that pixel's UV-to-world scale: a
// two-channel normal map that filters linearly and needs no per-object scale.
ImageData slope_map_from_height(const ImageData& height, float heightWorld);

using BumpUniforms = glsl::BumpUniforms;
static_assert(sizeof(BumpUniforms) == 32, "glsl/bump/bump_shared.h: BumpUniforms layout");

// Area-weighted mean world length of dP/du and dP/dv over the object's triangles.
glm::vec2 measure_uv_world_size(const Object& object);

// Reads (and so validates) the bump keys of the reader's material; `defaultHeight` is the world
// displacement of a height of 1 when "bumpHeight" is absent.
BumpUniforms read_bump_params(const ParamReader& reader, float defaultHeight);

class BumpSets {
public:
    BumpSets(Context& context, const GpuScene& scene, const std::vector<const GpuObject*>& objects,
             float defaultHeight);
    BumpSets(const BumpSets&) = delete;
    BumpSets& operator=(const BumpSets&) = delete;

    VkDescriptorSetLayout layout() const { return layout_; }
    VkDescriptorSet set(const GpuObject& object, TextureFilter filter = TextureFilter::Anisotropic) const
    {
        return sets_.at({&object, filter});
    }
    const BumpUniforms& uniforms(const GpuObject& object) const { return uniforms_.at(&object); }
    // The pipeline defines for `object` drawn in `form` (bump_defines with its map count).
    std::vector<std::string> defines(const GpuObject& object, BumpForm form) const
    {
        return bump_defines(form, uniforms(object).mapCount);
    }
    // Storage of the maps each form reads, mips included: R16 heights (2 B/texel) and the
    // derived RG16F slope maps (4 B/texel, as an RGBA8 normal map).
    VkDeviceSize height_bytes() const { return heightBytes_; }
    VkDeviceSize normal_map_bytes() const { return normalBytes_; }

private:
    // One height map on the GPU and the slope map derived from it.
    struct MapImages {
        const Image* height;
        const Image* slopes;
    };
    // What the construction looks up, so that objects sharing a map share its images; dropped
    // when the sets are built (the summed maps' CPU copies with it).
    struct Uploads {
        std::map<const ImageData*, const Image*> heights;
        std::map<std::pair<const ImageData*, float>, const Image*> slopes;
        std::map<std::tuple<const ImageData*, const ImageData*, float, float>, std::unique_ptr<ImageData>> summed;
    };
    // The object's maps (two of one size summed into one, `u` updated to match), flat where absent.
    std::array<MapImages, 2> upload_maps(const std::vector<std::shared_ptr<ImageData>>& maps, BumpUniforms& u,
                                         Uploads& uploads);
    const Image& height_image(const ImageData& height, Uploads& uploads);
    const Image& slope_image(const ImageData& height, float heightWorld, Uploads& uploads);

    Context& context_;
    DescriptorSetLayoutHandle layout_;
    DescriptorPoolHandle pool_;
    Buffer uniformBuffer_;
    std::vector<std::unique_ptr<Image>> maps_;  // every height and slope map uploaded
    Image flatSlopes_, flatHeight_;
    std::map<std::pair<const GpuObject*, TextureFilter>, VkDescriptorSet> sets_;
    std::map<const GpuObject*, BumpUniforms> uniforms_;
    VkDeviceSize heightBytes_ = 0, normalBytes_ = 0;
};

}  // namespace medusa
