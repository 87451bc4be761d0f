#version 460
// Morph targets on the GPU, once per frame: every pass that draws the mesh (shadow, texture
// space, composite) reads the same deformed vertices. Position, normal and tangent get the
// weighted sum of the targets' offsets; the tangent is then made orthogonal to the new normal.
#include "deform_shared.h"

layout(local_size_x = DEFORM_GROUP_SIZE) in;

struct PackedVertex {
    float p[12];  // position xyz, normal xyz, uv, tangent xyzw (engine/scene.h, Vertex)
};
struct TargetOffset {
    vec4 position;
    vec4 normal;
    vec4 tangent;
};

layout(std430, set = 0, binding = DEFORM_BINDING_BASE) readonly buffer Base { PackedVertex base[]; };
layout(std430, set = 0, binding = DEFORM_BINDING_TARGETS) readonly buffer Targets { TargetOffset offsets[]; };
layout(std430, set = 0, binding = DEFORM_BINDING_WEIGHTS) readonly buffer Weights { float weights[]; };
layout(std430, set = 0, binding = DEFORM_BINDING_OUTPUT) writeonly buffer Output { PackedVertex outputs[]; };
layout(push_constant) uniform DeformPushBlock { DeformPush push; };

void main()
{
    uint v = gl_GlobalInvocationID.x;
    if (v >= push.vertexCount) return;
    PackedVertex vertex = base[v];
    vec3 position = vec3(vertex.p[0], vertex.p[1], vertex.p[2]);
    vec3 normal = vec3(vertex.p[3], vertex.p[4], vertex.p[5]);
    vec3 tangent = vec3(vertex.p[8], vertex.p[9], vertex.p[10]);
    for (uint k = 0u; k < push.targetCount; ++k) {
        float w = weights[k];
        if (w == 0.0) continue;
        TargetOffset o = offsets[k * push.vertexCount + v];
        position += w * o.position.xyz;
        normal += w * o.normal.xyz;
        tangent += w * o.tangent.xyz;
    }
    normal = normalize(normal);
    vec3 t = tangent - normal * dot(normal, tangent);
    tangent = dot(t, t) > 1e-12 ? normalize(t) : tangent;
    vertex.p[0] = position.x;
    vertex.p[1] = position.y;
    vertex.p[2] = position.z;
    vertex.p[3] = normal.x;
    vertex.p[4] = normal.y;
    vertex.p[5] = normal.z;
    vertex.p[8] = tangent.x;
    vertex.p[9] = tangent.y;
    vertex.p[10] = tangent.z;
    outputs[v] = vertex;
}
