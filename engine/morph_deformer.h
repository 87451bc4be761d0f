// Morph targets on the GPU: a compute pass writes a mesh's vertices with its targets' offsets
// added in proportion to the weights of the frame, into a buffer that the frame's drawing passes
// read as their vertex buffer (the frame graph orders them, FrameView::geometry).
#pragma once

#include <string>

#include "frame_graph.h"
#include "pipeline.h"
#include "resources.h"

namespace medusa {

struct GpuMesh;

// The bench group of the scene's morph passes (the renderer's own, see frame_info()).
inline constexpr const char* kMorphGroup = "frame.morph";

struct DeformJob {
    const GpuMesh* mesh = nullptr;      // with targets (GpuMesh::targetCount > 0)
    VkBuffer weights = VK_NULL_HANDLE;  // one float per target, written by the host for this frame
    BufferRef output;                   // imported into the frame; written as Vertex
    std::string group;                  // the bench group the pass counts towards
};

class MorphDeformer {
public:
    explicit MorphDeformer(Context& context);
    // Declares the compute pass `name` that writes `job.output`.
    void declare(FrameGraph& graph, const std::string& name, const DeformJob& job) const;

private:
    DescriptorSetLayoutHandle setLayout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
};

}  // namespace medusa
