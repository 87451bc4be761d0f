// The C++ and GLSL sides of every shared header lay their structs out alike: each shader's blocks
// (as glslang lays them out, every member) against sizeof and offsetof of the C++ structs.
#include <cstddef>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "engine/gpu_scene.h"
#include "engine/shader.h"
#include "glsl/base/base_shared.h"
#include "glsl/boa/boa_shared.h"
#include "glsl/bump/bump_shared.h"
#include "glsl/common/frame_shared.h"
#include "glsl/crystal/crystal_shared.h"
#include "glsl/skin/skin_shared.h"
#include "passes/bump/bump.h"

using namespace medusa;

namespace {

struct Expected {
    std::string member;  // as glslang names it, e.g. "skin.mmPerUnit"
    size_t offset;
};

// The block `blockName` of `shader`: its size and the offsets of `members`.
void check_block(const std::string& shader, const std::string& blockName, size_t size,
                 const std::vector<Expected>& members)
{
    CAPTURE(shader);
    CAPTURE(blockName);
    // The bump form, map count, normal map, light count and blur form are defines (bump.glsl,
    // material_defines, GpuScene::light_defines, SkinBlurPass); any choice has the same blocks.
    const std::vector<std::string> defines =
        joined_defines(joined_defines(bump_defines(BumpForm::ScreenSpace, 2), material_check_defines()),
                       {"SCENE_LIGHTS=1", "SKIN_BLUR_SKIP_OUTER=1"});
    const std::vector<BlockLayout> blocks = reflect_blocks(shader, defines);
    const BlockLayout* block = nullptr;
    for (const BlockLayout& b : blocks)
        if (b.name == blockName) block = &b;
    REQUIRE(block != nullptr);
    CHECK(size_t(block->size) == size);
    for (const Expected& e : members) {
        CAPTURE(e.member);
        int offset = -1;
        for (const BlockLayout::Member& m : block->members)
            if (m.name == e.member) offset = m.offset;
        CHECK(offset == int(e.offset));
    }
}

#define AT(prefix, type, field)                                                                                        \
    Expected                                                                                                           \
    {                                                                                                                  \
        prefix "." #field, offsetof(glsl::type, field)                                                                 \
    }

}  // namespace

TEST_CASE("shared layouts: the frame and object uniforms")
{
    check_block("base/standard.frag", "FrameBlock", sizeof(glsl::FrameUniforms),
                {AT("frame", FrameUniforms, shadowViewProj), AT("frame", FrameUniforms, cameraPosition),
                 AT("frame", FrameUniforms, shadowTexel), AT("frame", FrameUniforms, environmentMips),
                 AT("frame", FrameUniforms, lightCount), AT("frame", FrameUniforms, irradianceSH)});
    check_block("base/standard.frag", "ObjectBlock", sizeof(glsl::ObjectUniforms),
                {AT("object", ObjectUniforms, baseColor), AT("object", ObjectUniforms, roughness),
                 AT("object", ObjectUniforms, specularF0)});
}

TEST_CASE("shared layouts: the techniques' push constants and uniforms")
{
    check_block("skin/skin_composite.frag", "SkinPushBlock", sizeof(glsl::SkinPush),
                {AT("skin", SkinPush, mmPerUnit), AT("skin", SkinPush, lightFar),
                 AT("skin", SkinPush, lightOrthographic), AT("skin", SkinPush, texels),
                 AT("skin", SkinPush, normalOffset), AT("skin", SkinPush, seamMask)});
    check_block("skin/skin_blur.frag", "SkinBlurPushBlock", sizeof(glsl::SkinBlurPush),
                {AT("blur", SkinBlurPush, directionU), AT("blur", SkinBlurPush, sigmaWorld),
                 AT("blur", SkinBlurPush, invSize)});
    check_block("skin/skin_shadow.vert", "SkinShadowPushBlock", sizeof(glsl::SkinShadowPush), {});
    check_block("bump/bump_probe.frag", "BumpBlock", sizeof(glsl::BumpUniforms),
                {AT("bump", BumpUniforms, height1), AT("bump", BumpUniforms, mapCount),
                 AT("bump", BumpUniforms, uvWorldU), AT("bump", BumpUniforms, uvWorldV)});
    check_block("boa/boa.frag", "BoaPushBlock", sizeof(glsl::BoaPush),
                {AT("pc", BoaPush, orders), AT("pc", BoaPush, roughness), AT("pc", BoaPush, probeLightAngle),
                 AT("pc", BoaPush, probeColumns)});
    check_block("crystal/crystal.frag", "CrystalPushBlock", sizeof(glsl::CrystalPush),
                {AT("push", CrystalPush, sphereRadius), AT("push", CrystalPush, absorption),
                 AT("push", CrystalPush, ior), AT("push", CrystalPush, exactFresnel),
                 AT("push", CrystalPush, highlightExponent)});
    check_block("crystal/crystal_probe.comp", "CrystalProbePushBlock", sizeof(glsl::CrystalProbePush),
                {AT("push", CrystalProbePush, segments)});
    check_block("base/tonemap.frag", "TonemapPushBlock", sizeof(glsl::TonemapPush),
                {AT("params", TonemapPush, showRaw)});
}
