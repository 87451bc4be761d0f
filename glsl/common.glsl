// Shared declarations: the per-frame set (0) and the per-object material set (1).
// Must match FrameUniforms and ObjectUniforms in engine/gpu_scene.h.
#ifndef MEDUSA_COMMON_GLSL
#define MEDUSA_COMMON_GLSL

#define MAX_LIGHTS 4
const float PI = 3.14159265358979;

struct Light {
    vec4 positionType;  // xyz position (spot), w: 0 directional, 1 spot
    vec4 directionCos;  // xyz direction the light travels, w: cos(cone half-angle)
    vec4 color;         // rgb radiance scale, w: 1 for the shadowed key light
};

layout(set = 0, binding = 0) uniform Frame {
    mat4 view;
    mat4 proj;
    mat4 viewProj;
    mat4 invViewProj;
    mat4 shadowViewProj;
    vec4 cameraPosition;
    vec4 viewport;        // width, height, 1/width, 1/height
    vec4 shadowInfo;      // x 1/size, y shadow present, z key light index, w depth range
    vec4 environmentInfo; // x intensity, y mip levels
    ivec4 lightCount;
    Light lights[MAX_LIGHTS];
    vec4 irradianceSH[9];  // the environment's irradiance as order-2 SH (rgb)
} frame;
layout(set = 0, binding = 1) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = 2) uniform samplerCube environment;
layout(set = 0, binding = 3) uniform sampler2D shadowDepth;

layout(set = 1, binding = 0) uniform Object {
    mat4 model;
    mat4 normalMatrix;
    vec4 baseColor;  // rgb, w roughness
    vec4 material;   // x specular F0, y displacement count, z normal map present
} object;
layout(set = 1, binding = 1) uniform sampler2D baseColorTexture;
layout(set = 1, binding = 2) uniform sampler2D normalTexture;
layout(set = 1, binding = 3) uniform sampler2D displacement0;
layout(set = 1, binding = 4) uniform sampler2D displacement1;
// The same maps through a trilinear sampler without anisotropy, for passes whose footprint is
// isotropic by construction (texture space), where lavapipe's anisotropic path only costs time.
layout(set = 1, binding = 5) uniform sampler2D displacement0Trilinear;
layout(set = 1, binding = 6) uniform sampler2D displacement1Trilinear;

// Direction towards the light and its unshadowed irradiance scale at `p`.
void light_at(int i, vec3 p, out vec3 L, out vec3 radiance)
{
    Light light = frame.lights[i];
    if (light.positionType.w < 0.5) {
        L = -light.directionCos.xyz;
        radiance = light.color.rgb;
        return;
    }
    vec3 toLight = light.positionType.xyz - p;
    float d = length(toLight);
    L = toLight / d;
    float cosAngle = dot(-L, light.directionCos.xyz);
    float cone = smoothstep(light.directionCos.w, mix(light.directionCos.w, 1.0, 0.2), cosAngle);
    radiance = light.color.rgb * cone / max(d * d, 1e-4);
}

// (2r+1)^2 PCF with the hardware (bilinear) comparison sampler; 1 = lit.
float shadow_pcf(vec3 worldPos, vec3 N, int r)
{
    if (frame.shadowInfo.y < 0.5) return 1.0;
    vec3 offsetPos = worldPos + N * 0.004;
    vec4 clip = frame.shadowViewProj * vec4(offsetPos, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
    float texel = frame.shadowInfo.x;
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            sum += texture(shadowMap, vec3(uv + vec2(x, y) * texel, ndc.z));
    return sum / float((2 * r + 1) * (2 * r + 1));
}

float shadow_at(vec3 worldPos, vec3 N) { return shadow_pcf(worldPos, N, 1); }

float light_shadow(int i, vec3 worldPos, vec3 N)
{
    return frame.lights[i].color.w > 0.5 ? shadow_at(worldPos, N) : 1.0;
}

float fresnel_schlick(float cosTheta, float F0)
{
    float base = 1.0 - clamp(cosTheta, 0.0, 1.0);
    float e = base * base * base * base * base;
    return e + F0 * (1.0 - e);
}

// Pre-filtered environment radiance along `dir` for a lobe of roughness `roughness` in [0, 1].
vec3 environment_radiance(vec3 dir, float roughness)
{
    float lod = roughness * (frame.environmentInfo.y - 1.0);
    return textureLod(environment, dir, lod).rgb * frame.environmentInfo.x;
}

// Cosine-weighted average environment radiance around N (irradiance / pi), from the SH: the
// diffuse ambient. One cube-map lookup at the top mip costs several times this on lavapipe.
vec3 environment_diffuse(vec3 N)
{
    vec3 e = frame.irradianceSH[0].rgb * 0.282095
           + frame.irradianceSH[1].rgb * 0.488603 * N.y + frame.irradianceSH[2].rgb * 0.488603 * N.z
           + frame.irradianceSH[3].rgb * 0.488603 * N.x
           + frame.irradianceSH[4].rgb * 1.092548 * N.x * N.y + frame.irradianceSH[5].rgb * 1.092548 * N.y * N.z
           + frame.irradianceSH[6].rgb * 0.315392 * (3.0 * N.z * N.z - 1.0)
           + frame.irradianceSH[7].rgb * 1.092548 * N.x * N.z
           + frame.irradianceSH[8].rgb * 0.546274 * (N.x * N.x - N.y * N.y);
    return max(e, vec3(0.0)) / PI * frame.environmentInfo.x;
}

#endif
