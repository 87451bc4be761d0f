#version 460
// The surface point of every used texel of a skin surface, for the texture-space lighting
// (skin_lighting.frag): world position (alpha 1 marks covered texels, the seam mask), the
// interpolated and the shading normal, the albedo, and the stretch map (texture-space units per
// world unit along u and v). None of them depends on the view or the lights, so a surface keeps
// them across frames (passes/skin/skin_geometry_pass.h).
// A full-screen pass over the used texels, after skin_triangles.frag has recorded which triangle
// covers each: a texel rebuilds its surface point from that triangle's three vertices as the
// rasterizer would have interpolated them (texture space has w = 1, so plain barycentrics), and its
// derivatives from the triangle's plane, which is what a quad of that triangle would have given.
// Texture space: one pixel is one texel along u and one along v, an isotropic footprint.
#include "skin_common.glsl"

// engine/scene.h's Vertex as three vec4 (lavapipe loads a vec4 at a time: fewer, wider gathers):
// position xyz and normal x, normal yz and uv, tangent xyzw.
struct PackedVertex {
    vec4 q[3];
};

layout(set = SKIN_TRIANGLE_SET, binding = SKIN_TRIANGLE_BINDING_IDS) uniform usampler2D triangleIds;
layout(std430, set = SKIN_TRIANGLE_SET, binding = SKIN_TRIANGLE_BINDING_VERTICES) readonly buffer MeshVertices {
    PackedVertex meshVertices[];
};
layout(std430, set = SKIN_TRIANGLE_SET, binding = SKIN_TRIANGLE_BINDING_INDICES) readonly buffer MeshIndices {
    uint meshIndices[];
};
layout(std430, set = SKIN_TRIANGLE_SET, binding = SKIN_TRIANGLE_BINDING_COPY_SOURCE) readonly buffer CopySource {
    uint copySource[];
};
layout(std430, set = SKIN_TRIANGLE_SET, binding = SKIN_TRIANGLE_BINDING_COPY_TEXSPACE) readonly buffer CopyTexspace {
    PackedVertex copyTexspace[];
};

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormals;
layout(location = 2) out vec4 outAlbedo;
layout(location = 3) out vec2 outStretch;

// One corner of the triangle: its attributes as skin_texspace.vert and mesh.vert see them, in
// world space, and where it lands in the target (pixels).
struct Corner {
    vec3 position, normal;
    vec2 uv;
    vec4 tangent;
    vec2 pixel;
};

Corner corner(PackedVertex v, vec2 texspaceUV)
{
    Corner c;
    c.position = (object.model * vec4(v.q[0].xyz, 1.0)).xyz;
    c.normal = normalize(mat3(object.normalMatrix) * vec3(v.q[0].w, v.q[1].xy));
    c.uv = v.q[1].zw;
    c.tangent = vec4(normalize(mat3(object.model) * v.q[2].xyz), v.q[2].w);
    c.pixel = skin_texspace(texspaceUV, skin.texspaceBorder) * float(skin.texels);
    return c;
}

// A seam copy is a mesh triangle drawn elsewhere in texture space: its corners are mesh vertices
// (so they move with the morphed mesh), only where they land differs. One vertex read either way
// (lavapipe evaluates both sides of a branch that differs between pixels).
Corner triangle_corner(uint triangle, bool seamCopy, uint k)
{
    uint i = 3u * triangle + k;
    PackedVertex v = meshVertices[seamCopy ? copySource[i] : meshIndices[i]];
    return corner(v, seamCopy ? copyTexspace[i].q[1].zw : v.q[1].zw);
}

// Barycentric weights of `p` in the triangle and their change per pixel along x and y.
void barycentrics(Corner c0, Corner c1, Corner c2, vec2 p, out vec3 b, out vec3 dbdx, out vec3 dbdy)
{
    vec2 e1 = c1.pixel - c0.pixel, e2 = c2.pixel - c0.pixel, r = p - c0.pixel;
    float area = e1.x * e2.y - e1.y * e2.x;
    float inv = area != 0.0 ? 1.0 / area : 0.0;
    float b1 = (r.x * e2.y - r.y * e2.x) * inv, b2 = (e1.x * r.y - e1.y * r.x) * inv;
    b = vec3(1.0 - b1 - b2, b1, b2);
    dbdx = vec3(e1.y - e2.y, e2.y, -e1.y) * inv;
    dbdy = vec3(e2.x - e1.x, -e2.x, e1.x) * inv;
}

void main()
{
    uint id = texelFetch(triangleIds, ivec2(gl_FragCoord.xy), 0).r;
    bool covered = id != 0u;
    // An uncovered texel takes triangle 0 at its first corner (finite values throughout, uniform
    // control flow) and writes zeros.
    uint triangle = covered ? (id - 1u) >> 1 : 0u;
    bool seamCopy = covered && (id - 1u & 1u) != 0u;
    Corner c0 = triangle_corner(triangle, seamCopy, 0u);
    Corner c1 = triangle_corner(triangle, seamCopy, 1u);
    Corner c2 = triangle_corner(triangle, seamCopy, 2u);
    vec3 b, dbdx, dbdy;
    barycentrics(c0, c1, c2, covered ? gl_FragCoord.xy : c0.pixel, b, dbdx, dbdy);

    mat3 positions = mat3(c0.position, c1.position, c2.position);
    vec3 worldPos = positions * b, dPdx = positions * dbdx, dPdy = positions * dbdy;
    mat3x2 uvs = mat3x2(c0.uv, c1.uv, c2.uv);
    vec2 uv = uvs * b, duvdx = uvs * dbdx, duvdy = uvs * dbdy;
    vec3 worldNormal = mat3(c0.normal, c1.normal, c2.normal) * b;
    vec4 worldTangent = mat3x4(c0.tangent, c1.tangent, c2.tangent) * b;

    // One texel is 1 / texels of texture space, so |dP/dx| * texels is the world length of one unit.
    float texels = float(skin.texels);
    vec2 stretch = vec2(1.0 / max(length(dPdx) * texels, 1e-20), 1.0 / max(length(dPdy) * texels, 1e-20));

    vec3 N = skin_normal_grad(uv, duvdx, duvdy, dPdx, dPdy, worldNormal, worldTangent);
    vec3 albedo = MATERIAL_ALBEDO(textureGrad(baseColorTexture, uv, duvdx, duvdy));
    outPosition = covered ? vec4(worldPos, 1.0) : vec4(0.0);
    outNormals = covered ? vec4(oct_encode(normalize(worldNormal)), oct_encode(N)) : vec4(0.0);
    outAlbedo = covered ? vec4(albedo, 1.0) : vec4(0.0);
    outStretch = covered ? stretch : vec2(0.0);
}
