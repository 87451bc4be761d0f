// Scene description: what a scene file (JSON) or a glTF file turns into on the CPU.
// Nothing here touches Vulkan; the renderer uploads it.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace medusa {

// Thrown for every problem with an input file; what() names the file and the line or key.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz tangent, w = bitangent sign
};

struct MeshData {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;  // triangle list
    glm::vec3 boundsMin{0.0f};
    glm::vec3 boundsMax{0.0f};
};

// Linear float pixels, row-major, top row first. `channels` is 1..4.
struct ImageData {
    std::string name;  // file path or generator name, for messages
    int width = 0;
    int height = 0;
    int channels = 4;
    bool srgb = false;  // colour data that was sRGB-encoded in the file (already decoded to linear)
    std::vector<float> pixels;
};

enum class MaterialType { Standard, Skin, Boa, Crystal };

struct Material {
    MaterialType type = MaterialType::Standard;
    glm::vec3 baseColor{0.8f};
    float roughness = 0.5f;                                        // standard: Blinn-Phong-ish lobe width in [0.05, 1]
    float specular = 0.04f;                                        // standard: F0
    std::shared_ptr<ImageData> baseColorTexture;                   // may be null
    std::shared_ptr<ImageData> normalTexture;                      // tangent-space, may be null
    std::vector<std::shared_ptr<ImageData>> displacementTextures;  // one channel each, may be empty
    // Technique parameters (skin, boa, crystal) exactly as written in the scene file's "material"
    // object; each technique reads and validates its own keys.
    nlohmann::json params = nlohmann::json::object();
};

struct Object {
    std::string name;
    std::shared_ptr<MeshData> mesh;
    glm::mat4 transform{1.0f};
    Material material;
    bool castsShadow = true;
};

struct Shot {
    std::string name;
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    float fovYDegrees = 40.0f;
    std::optional<float> skinDetailScale;  // in (0, 1]; unset = chosen per frame
};

enum class LightType { Directional, Spot };

struct Light {
    LightType type = LightType::Directional;
    glm::vec3 position{0.0f, 5.0f, 5.0f};     // spot only
    glm::vec3 direction{0.0f, -1.0f, -1.0f};  // direction the light travels, normalized
    glm::vec3 color{1.0f};
    float intensity = 3.0f;
    float coneDegrees = 30.0f;  // spot: half-angle
    bool castsShadow = false;   // the first shadow-casting light is the key light
};

enum class EnvironmentKind { Sky, CubeFaces, Equirect };

struct Environment {
    EnvironmentKind kind = EnvironmentKind::Sky;
    // Procedural sky
    glm::vec3 zenithColor{0.15f, 0.25f, 0.55f};
    glm::vec3 horizonColor{0.7f, 0.75f, 0.8f};
    glm::vec3 groundColor{0.12f, 0.1f, 0.09f};
    glm::vec3 sunDirection{0.3f, 0.8f, 0.4f};  // towards the sun, normalized
    float sunIntensity = 20.0f;
    // Files: +X, -X, +Y, -Y, +Z, -Z for CubeFaces; one image for Equirect (loaded, linear)
    std::array<std::shared_ptr<ImageData>, 6> faces;
    std::shared_ptr<ImageData> equirect;
    float intensity = 1.0f;
};

struct Scene {
    std::filesystem::path file;
    std::vector<Shot> shots;  // at least one
    std::vector<Light> lights;
    Environment environment;
    std::vector<Object> objects;
    float exposure = 1.0f;  // scale on scene radiance before the tonemap curve
};

// Loads a scene file (.json) or a glTF file (.gltf/.glb, framed by a default shot, light and sky).
// Throws InputError naming the file and the line or key on any problem.
Scene load_scene(const std::filesystem::path& file);

// Parses scene JSON text; `file` is used for messages and to resolve relative paths.
Scene parse_scene(const std::string& text, const std::filesystem::path& file);

// Loads every mesh primitive of a glTF 2.0 file with its node transform and material
// (base colour and normal textures). Tangents are generated when absent.
// Throws InputError when the file is missing or malformed, or a primitive has no normals or UVs.
std::vector<Object> load_gltf(const std::filesystem::path& file);

// Index of the shot named `nameOrIndex`, or the number itself; throws InputError if neither.
size_t find_shot(const Scene& scene, const std::string& nameOrIndex);

// World-space bounding sphere of an object (from its mesh bounds and transform).
struct Sphere {
    glm::vec3 center{0.0f};
    float radius = 0.0f;
};
Sphere world_bounding_sphere(const Object& object);

}  // namespace medusa
