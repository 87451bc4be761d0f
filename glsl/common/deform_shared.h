// The morph-target deformation (engine/morph_deformer.h, glsl/common/deform.comp): what C++ and
// GLSL share.
#ifndef MEDUSA_DEFORM_SHARED_H
#define MEDUSA_DEFORM_SHARED_H

#include "../shared_types.h"

#define DEFORM_BINDING_BASE 0     // the mesh's rest vertices (Vertex, 12 floats each)
#define DEFORM_BINDING_TARGETS 1  // offsets: target k, vertex v at [k * vertexCount + v], position, normal, tangent
#define DEFORM_BINDING_WEIGHTS 2  // one float per target
#define DEFORM_BINDING_OUTPUT 3   // the deformed vertices (Vertex)
#define DEFORM_GROUP_SIZE 64

GPU_SHARED_BEGIN

struct DeformPush {
    uint vertexCount;  // vertices of the mesh: written, and the stride of the offsets
    uint targetCount;
    uint pad0;
    uint pad1;
};

GPU_SHARED_END

#endif
