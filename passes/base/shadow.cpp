#include "shadow.h"

#include <algorithm>
#include <optional>

#include "engine/frame_uniforms.h"
#include "engine/kept_image.h"

namespace medusa {

namespace {

struct ShadowDraw {
    VkPipeline pipeline;
    VkPipelineLayout layout;
    const GpuScene* scene;
    std::vector<const GpuObject*> casters;
};

void record_shadow(PassContext& ctx, const ShadowDraw& draw)
{
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.pipeline);
    const VkDescriptorSet set = draw.scene->frame_set_without_shadow(ctx);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.layout, FRAME_SET, 1, &set, 0, nullptr);
    for (const GpuObject* object : draw.casters) draw.scene->draw(ctx.cmd, *object, draw.layout);
}

// What a caster's depth in the map depends on besides the light.
struct CasterPose {
    const GpuObject* object = nullptr;
    glm::mat4 transform{1.0f};
    std::vector<float> weights;  // morph weights
    bool operator==(const CasterPose&) const = default;
};

std::vector<CasterPose> caster_poses(const GpuScene& scene)
{
    std::vector<CasterPose> poses;
    for (const GpuObject& object : scene.objects())
        if (object.object->castsShadow) poses.push_back({&object, object.transform, object.poseWeights});
    return poses;
}

// What the kept map of the still casters was drawn from.
struct StillKey {
    std::optional<glm::mat4> light;
    std::vector<CasterPose> casters;
    bool operator==(const StillKey&) const = default;
};

// The casters whose pose is the same as in the frame before are drawn once into a kept map, which
// each frame copies into frame.shadowMap before the casters that move are drawn over it. A texel's
// depth is the nearest caster's whatever the order they are drawn in, so the map is the one that
// drawing every caster gives. In the default scene the crystals turn and the rest stands still:
// the snakes, the bust, the orb and the floor, nearly all the triangles; the copy costs far less.
class ShadowPass final : public Technique {
public:
    explicit ShadowPass(const TechniqueSetup& setup) : context_(setup.context)
    {
        layout_ = create_pipeline_layout(setup.context, {setup.scene.frame_layout(), setup.scene.material_layout()});
        GraphicsPipelineDesc desc;
        desc.vertexShader = "base/shadow.vert";
        desc.fragmentShader = "common/empty.frag";
        desc.layout = layout_;
        desc.renderPass = setup.graph.compatible_render_pass({}, kDepthFormat);
        desc.colorAttachments = 0;
        desc.vertexAttributes = kVertexPosition;
        desc.cull = VK_CULL_MODE_NONE;  // the light's projection is not y-flipped, so winding flips
        desc.depthBias = true;
        desc.depthClamp = true;  // casters in front of the near plane still cast
        pipeline_ = create_graphics_pipeline(setup.context, desc);
    }

    void declare(FrameGraph& graph, const FrameView& frame) override
    {
        std::vector<CasterPose> poses = caster_poses(*frame.scene);
        StillKey still{key_light_view_proj(*frame.scene), {}};
        std::vector<const GpuObject*> moving;
        const bool keep = keeps_across_frames(frame.options);
        for (const CasterPose& pose : poses) {
            // On the first frame every caster counts as still; without keeping, none does.
            const bool moved = !keep || (!lastPoses_.empty() &&
                                         std::find(lastPoses_.begin(), lastPoses_.end(), pose) == lastPoses_.end());
            if (moved)
                moving.push_back(pose.object);
            else
                still.casters.push_back(pose);
        }
        lastPoses_ = std::move(poses);
        if (still.casters.empty()) {
            draw_casters(graph, frame, "shadow", frame.shadowMap, LoadOp::Clear, std::move(moving));
            return;
        }
        copy_still_casters(graph, frame, still);
        if (!moving.empty()) draw_casters(graph, frame, "shadow", frame.shadowMap, LoadOp::Load, std::move(moving));
    }

private:
    void draw_casters(FrameGraph& graph, const FrameView& frame, const std::string& name, ImageRef map, LoadOp load,
                      std::vector<const GpuObject*> casters) const
    {
        PassBuilder pass = graph.add_pass(name);
        pass.depth(map, load, 1.0f);
        read_geometry(pass, frame)
            .record(ShadowDraw{pipeline_, layout_, frame.scene, std::move(casters)}, record_shadow);
    }

    // "shadow-still" redraws the kept map where its key changed; "shadow-copy" copies it into the frame's.
    void copy_still_casters(FrameGraph& graph, const FrameView& frame, const StillKey& still)
    {
        if (stillMap_.get() == VK_NULL_HANDLE)
            stillMap_ = kept_image(context_, kDepthFormat, kShadowMapSize, "shadow-map/still");
        const bool current = drawn_ && *drawn_ == still;
        const ImageRef map = import_kept_image(graph, stillMap_, current);
        if (!current) {
            std::vector<const GpuObject*> casters;
            for (const CasterPose& pose : still.casters) casters.push_back(pose.object);
            draw_casters(graph, frame, "shadow-still", map, LoadOp::Clear, std::move(casters));
            drawn_ = still;
        }
        graph.add_pass("shadow-copy")
            .transfer_src(map)
            .transfer_dst(frame.shadowMap)
            .record(ImageToImageCopy{map, frame.shadowMap}, record_image_to_image_copy);
    }

    Context& context_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
    std::vector<CasterPose> lastPoses_;  // the casters' poses in the last frame declared
    Image stillMap_;
    std::optional<StillKey> drawn_;  // what stillMap_ holds
};

}  // namespace

const TechniqueInfo& shadow_technique()
{
    static const TechniqueInfo info{
        .name = "shadow",
        .benchGroups = {{"shadow", "key light shadow map"}},
        .create = [](const TechniqueSetup& setup) -> std::unique_ptr<Technique> {
            return std::make_unique<ShadowPass>(setup);
        },
    };
    return info;
}

}  // namespace medusa
