// Scene description: what a scene file (JSON) or a glTF file turns into on the CPU.
// Nothing here touches Vulkan; the renderer uploads it.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "animation.h"
#include "timeline.h"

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

// A blend shape: per-vertex offsets added in proportion to the target's weight.
struct MorphTarget {
    std::string name;                  // glTF: the mesh's extras.targetNames, else "target<i>"
    std::vector<glm::vec3> positions;  // one offset per vertex
    std::vector<glm::vec3> normals;    // one offset per vertex, or empty (normals do not change)
    std::vector<glm::vec3>
        tangents;  // one offset per vertex, or empty (generated meshes: from the shape's own tangents)
};

struct MeshData {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;  // triangle list
    glm::vec3 boundsMin{0.0f};      // of the rest vertices
    glm::vec3 boundsMax{0.0f};
    std::vector<MorphTarget> targets;
    std::vector<float> defaultWeights;  // one per target (glTF mesh.weights; 0 when absent)
    // A travelling wave (the snake's slither) carried by targets 0 and 1, which hold the wave at
    // phase 0 and a quarter period on: weights cos(w t) and -sin(w t) move it along the body.
    // 0: the targets are not a wave. Such a mesh's vertices (and rest bounds) are the body without
    // its wave: only with its default weights {1, 0} is it the resting snake, so it is always
    // drawn morphed (posed_bounding_sphere holds it).
    float waveAngularSpeed = 0.0f;  // radians per second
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

// The material every object has unless its scene says otherwise.
inline const std::string kStandardMaterial = "standard";

struct Material {
    std::string type = kStandardMaterial;  // the technique that shades it (TechniqueInfo::material)
    glm::vec3 baseColor{0.8f};
    float roughness = 0.5f;                                        // standard: Blinn-Phong-ish lobe width in [0.05, 1]
    float specular = 0.04f;                                        // standard: F0
    std::shared_ptr<ImageData> baseColorTexture;                   // may be null
    std::shared_ptr<ImageData> normalTexture;                      // tangent-space, may be null
    std::vector<std::shared_ptr<ImageData>> displacementTextures;  // one channel each, may be empty
    // Technique parameters exactly as written in the scene file's "material" object (and those a
    // glTF extension gives); each technique reads and validates its own keys (engine/params.h).
    nlohmann::json params = nlohmann::json::object();
    // Keys of `params` that came from a glTF file, not the scene: a technique may ignore them.
    std::set<std::string> gltfParams;
};

struct Object {
    std::string name;
    std::string keyPath;  // where the scene file declares it ("objects[2]"), for messages
    std::shared_ptr<MeshData> mesh;
    glm::mat4 transform{1.0f};
    Material material;
    bool castsShadow = true;
    // How the object moves over the sequence (scene keys, glTF animation); null: it stays at rest
    // (`transform`, the mesh's default weights, and its travelling wave if the mesh has one).
    std::shared_ptr<const ObjectAnimation> animation;
};

struct Shot {
    std::string name;
    glm::vec3 position{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    float fovYDegrees = 40.0f;
    // Technique options the shot sets, by their shot key ({"skinDetailScale": 0.5}); the keys a
    // shot may carry are given by the SceneSchema, their values checked by validate_scene().
    nlohmann::json options = nlohmann::json::object();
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
    Sequence sequence;      // the timeline (may be empty: the scene is only its still shots)
};

class ParamReader;
struct Option;

// What the techniques add to the scene format: the material types they shade, with the function
// that reads (and so validates) each one's parameters, and the options a shot may set. Built from
// the technique registry (engine/technique.h).
struct MaterialSchema {
    std::string type;
    std::function<void(const ParamReader&)> validate;  // may be empty: parameters are not checked
};
struct SceneSchema {
    std::vector<MaterialSchema> materials{{kStandardMaterial, {}}};
    std::vector<const Option*> shotOptions;  // set in a shot under Option::shotKey
};

// Loads a scene file (.json) or a glTF file (.gltf/.glb, framed by a default shot, light and sky).
// Throws InputError naming the file and the line or key on any problem.
Scene load_scene(const std::filesystem::path& file, const SceneSchema& schema);

// Parses scene JSON text; `file` is used for messages and to resolve relative paths.
Scene parse_scene(const std::string& text, const std::filesystem::path& file, const SceneSchema& schema);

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
// The same for the object in `pose`: its transform, and the mesh's rest bounds grown by
// sum_k |weight_k| * (target k's largest offset), so that it holds the deformed mesh.
Sphere posed_bounding_sphere(const Object& object, const ObjectPose& pose);
// The same with the mesh's largest_offsets() computed beforehand (per frame, they do not change).
Sphere posed_bounding_sphere(const Object& object, const ObjectPose& pose, const std::vector<float>& largestOffsets);
// Each morph target's largest offset length, in the mesh's units.
std::vector<float> largest_offsets(const MeshData& mesh);

}  // namespace medusa
