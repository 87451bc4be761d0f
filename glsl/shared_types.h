// Lets one header declare a GPU-visible struct, its constants and its binding numbers for both
// GLSL and C++, so that the two sides cannot drift apart (the pattern of niagara's mesh.h).
//
// A shared header includes this file, then writes GLSL between GPU_SHARED_BEGIN and
// GPU_SHARED_END. In C++ the struct lands in namespace medusa::glsl with glm types.
// Rules that keep the C++ and GLSL layouts identical (std140 and std430 alike):
//  - members are float, int, uint, vec4 and mat4, or a vec3 followed by one 4-byte scalar;
//  - no vec2, no bool (use uint 0/1), no arrays of scalars (std140 pads their elements to 16);
//  - a struct's size is a multiple of 16 bytes (checked by static_assert in the C++ user).
// Binding numbers and sets are #defines, usable in GLSL layout qualifiers and in C++ alike.
#ifndef MEDUSA_SHARED_TYPES_H
#define MEDUSA_SHARED_TYPES_H

#ifdef __cplusplus
#include <cstdint>

#include <glm/glm.hpp>

namespace medusa::glsl {
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uint = uint32_t;
}  // namespace medusa::glsl
#define GPU_SHARED_BEGIN namespace medusa::glsl {
#define GPU_SHARED_END }
#define GPU_CONST inline constexpr
#else
#define GPU_SHARED_BEGIN
#define GPU_SHARED_END
#define GPU_CONST const
#endif

#endif
