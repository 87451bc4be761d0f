// glTF 2.0 loading through tinygltf: every triangle primitive of the default scene becomes an
// Object with its node's world transform and its material's colour, roughness and textures, its
// morph targets, and the first animation's channels on its node chain.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "image_io.h"
#include "json_limits.h"
#include "params.h"
#include "procedural.h"
#include "scene.h"

namespace medusa {
namespace {

namespace fs = std::filesystem;
using uchar = unsigned char;

// Keeps every image's encoded bytes for decode_image(), which checks the size in the header
// before decoding; tinygltf's own decoder would decode whatever size a file claims.
bool keep_encoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                  int size, void*)
{
    image->image.assign(bytes, bytes + size);
    image->as_is = true;  // image->image holds the file's bytes, not pixels
    return true;
}

// A uri as messages quote it: whole when short, its start otherwise.
std::string quoted(const std::string& uri)
{
    return "'" + (uri.size() <= 120 ? uri : uri.substr(0, 120) + "...") + "'";
}

// Empty when `uri` (decoded) names a file inside `folder`, else why it is refused: a glTF reads
// only files in its own folder (or below it), never an absolute path, `..` out of it or a link out.
std::string confinement_problem(const fs::path& folder, const std::string& uri)
{
    const fs::path relative = fs::path(uri).lexically_normal();
    if (relative.has_root_path())
        return "uri " + quoted(uri) + " is an absolute path; references are confined to the glTF's folder";
    if (!relative.empty() && *relative.begin() == "..")
        return "uri " + quoted(uri) + " leaves the glTF's folder; references are confined to it";
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(folder.empty() ? fs::path(".") : folder, ec);
    const fs::path real = fs::weakly_canonical(root / relative, ec);
    const fs::path inside = real.lexically_relative(root);
    if (ec || inside.empty() || *inside.begin() == "..")
        return "uri " + quoted(uri) +
               " resolves outside the glTF's folder (through a link); references are confined to it";
    return {};
}

// tinygltf's file access for one glTF: only files inside its folder are seen or read, and the
// first refusal is kept for the error message. tinygltf looks a uri up as JoinPath(base, uri)
// and then as "./uri" (the working folder); the second is never inside the folder's rule.
class ConfinedFiles {
public:
    explicit ConfinedFiles(const fs::path& gltf) : folder_(gltf.parent_path())
    {
        const std::string name = gltf.string();
        const size_t slash = name.find_last_of("/\\");
        if (slash != std::string::npos) base_ = name.substr(0, slash);
    }

    tinygltf::FsCallbacks callbacks()
    {
        return tinygltf::FsCallbacks{&ConfinedFiles::exists, &ConfinedFiles::expand, &ConfinedFiles::read,
                                     &tinygltf::WriteWholeFile, this};
    }

    const std::string& refusal() const { return refusal_; }
    // The folder part of the glTF's name as tinygltf joins uris to it.
    const std::string& base() const { return base_; }

private:
    // The uri tinygltf joined into `path`, or nothing for its working-folder fallback.
    std::optional<std::string> uri_of(const std::string& path) const
    {
        if (base_.empty()) return path.rfind("./", 0) == 0 ? path.substr(2) : path;
        const std::string prefix = base_.back() == '/' ? base_ : base_ + "/";
        if (path.rfind(prefix, 0) == 0) return path.substr(prefix.size());
        return std::nullopt;
    }

    bool allowed(const std::string& path)
    {
        const std::optional<std::string> uri = uri_of(path);
        if (!uri) return false;
        const std::string problem = confinement_problem(folder_, *uri);
        if (problem.empty()) return true;
        if (refusal_.empty()) refusal_ = problem;
        return false;
    }

    static bool exists(const std::string& path, void* self)
    {
        return static_cast<ConfinedFiles*>(self)->allowed(path) && tinygltf::FileExists(path, nullptr);
    }

    static std::string expand(const std::string& path, void*) { return path; }  // no ~ or $VAR expansion

    static bool read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* self)
    {
        if (!static_cast<ConfinedFiles*>(self)->allowed(path)) {
            if (err) *err += "refused: outside the glTF's folder";
            return false;
        }
        return tinygltf::ReadWholeFile(out, err, path, nullptr);
    }

    fs::path folder_;
    std::string base_;
    std::string refusal_;
};

uint32_t read_u32(const std::vector<unsigned char>& bytes, size_t at)
{
    uint32_t value = 0;
    std::memcpy(&value, &bytes[at], 4);
    return value;  // GLB is little-endian, as is every target here
}

// Empty when the GLB container's header and chunk lengths fit the file (glTF 2.0, section 4.4),
// else what does not: tinygltf says only "Invalid glTF binary".
std::string glb_problem(const std::vector<unsigned char>& bytes)
{
    const std::string fileSize = std::to_string(bytes.size()) + " bytes";
    if (bytes.size() < 20) return "GLB: the file is " + fileSize + ", shorter than a header and one chunk (20 bytes)";
    if (read_u32(bytes, 0) != 0x46546C67u) return "GLB: the magic is not 'glTF'";
    if (read_u32(bytes, 4) != 2) return "GLB: version " + std::to_string(read_u32(bytes, 4)) + " (expected 2)";
    const size_t total = read_u32(bytes, 8);
    if (total > bytes.size())
        return "GLB: the header's length " + std::to_string(total) + " runs past the end of the file (" + fileSize +
               ")";
    size_t at = 12;
    for (int chunk = 0; at < total; ++chunk) {
        const std::string name = "chunk " + std::to_string(chunk);
        if (total - at < 8) return "GLB: " + name + "'s header runs past the end of the file";
        const size_t length = read_u32(bytes, at);
        if (length > total - at - 8)
            return "GLB: " + name + "'s length " + std::to_string(length) + " runs past the end of the file (" +
                   std::to_string(total - at - 8) + " bytes left)";
        if (chunk == 0 && read_u32(bytes, at + 4) != 0x4E4F534Au) return "GLB: chunk 0 is not the JSON chunk";
        at += 8 + length;
    }
    return {};
}

// What the glTF 2.0 specification allows an attribute (or the indices) to be.
struct AccessorRule {
    int type;                         // TINYGLTF_TYPE_*
    std::vector<int> componentTypes;  // allowed, the first is the one named as expected
    std::string expected;             // the allowed component types in words
};

AccessorRule rule_for(const std::string& semantic)
{
    if (semantic == "TANGENT") return {TINYGLTF_TYPE_VEC4, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "5126 FLOAT"};
    if (semantic == "TEXCOORD_0")
        return {TINYGLTF_TYPE_VEC2,
                {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                "5126 FLOAT, 5121 UNSIGNED_BYTE normalized or 5123 UNSIGNED_SHORT normalized"};
    if (semantic == "indices")
        return {TINYGLTF_TYPE_SCALAR,
                {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                "5121 UNSIGNED_BYTE, 5123 UNSIGNED_SHORT or 5125 UNSIGNED_INT"};
    if (semantic == "input") return {TINYGLTF_TYPE_SCALAR, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "5126 FLOAT"};
    if (semantic == "rotation output" || semantic == "weights output")
        return {semantic == "weights output" ? TINYGLTF_TYPE_SCALAR : TINYGLTF_TYPE_VEC4,
                {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                 TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                "5126 FLOAT, or 5120 BYTE, 5121 UNSIGNED_BYTE, 5122 SHORT, 5123 UNSIGNED_SHORT normalized"};
    // POSITION, NORMAL (and their morph-target offsets), translation and scale outputs
    return {TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "5126 FLOAT"};
}

// Morph-target offsets a file may ask for without data behind them (sparse accessors without a
// bufferView start as zeros): beyond this many, it is refused rather than allocated.
constexpr size_t kMaxUnbackedOffsets = size_t(1) << 24;

std::string type_name(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "type " + std::to_string(type);
    }
}

// POSITION coordinates beyond this magnitude are refused (float precision is gone long before).
constexpr double kMaxCoordinate = 1e6;

std::string uri_decode(const std::string& uri)
{
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uchar(uri[i + 1])) &&
            std::isxdigit(uchar(uri[i + 2]))) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

class GltfLoader {
public:
    explicit GltfLoader(fs::path file) : file_(std::move(file)) {}

    std::vector<Object> load()
    {
        std::error_code ec;
        if (!fs::is_regular_file(file_, ec)) fail("file not found");
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(keep_encoded, nullptr);
        ConfinedFiles files(file_);
        tinygltf::FsCallbacks callbacks = files.callbacks();
        loader.SetFsCallbacks(callbacks);
        std::string err, warn, ext = file_.extension().string();
        for (auto& ch : ext) ch = char(std::tolower(uchar(ch)));
        bool ok =
            ext == ".glb" ? load_binary(loader, files.base(), err, warn) : load_text(loader, files.base(), err, warn);
        if (!files.refusal().empty()) fail(files.refusal());
        if (!ok || !err.empty()) fail("cannot load glTF: " + trim(err.empty() ? warn : err));
        read_animation();
        std::vector<int> chain;
        for (int root : root_nodes()) visit(root, glm::mat4(1.0f), chain);
        check_images();
        if (!warn.empty()) fail("glTF loader warning: " + trim(warn));
        if (objects_.empty())
            fail(skipped_ > 0 ? "every primitive is empty (" + std::to_string(skipped_) +
                                    " skipped); the file has no triangles to draw"
                              : "its scene has no mesh primitives; the file has no triangles to draw");
        return std::move(objects_);
    }

private:
    [[noreturn]] void fail(const std::string& why) const { throw InputError(file_.string() + ": " + why); }

    // Loads a .glb after checking its container (tinygltf's checks give no detail).
    bool load_binary(tinygltf::TinyGLTF& loader, const std::string& base, std::string& err, std::string& warn)
    {
        std::vector<unsigned char> bytes;
        std::string why;
        if (!tinygltf::ReadWholeFile(&bytes, &why, file_.string(), nullptr)) fail("cannot read: " + trim(why));
        if (bytes.size() > std::numeric_limits<unsigned int>::max()) fail("GLB files over 4 GiB are not supported");
        if (const std::string problem = glb_problem(bytes); !problem.empty()) fail(problem);
        uint32_t jsonBytes = 0;  // the JSON chunk's length; glb_problem checked that it is there
        std::memcpy(&jsonBytes, bytes.data() + 12, 4);
        check_json_limits(std::string(reinterpret_cast<const char*>(bytes.data()) + 20, jsonBytes), file_.string());
        return loader.LoadBinaryFromMemory(&model_, &err, &warn, bytes.data(), unsigned(bytes.size()), base);
    }

    // Loads a .gltf after checking its JSON's nesting and numbers (tinygltf's own parser would
    // recurse as deep as the file nests).
    bool load_text(tinygltf::TinyGLTF& loader, const std::string& base, std::string& err, std::string& warn)
    {
        std::vector<unsigned char> bytes;
        std::string why;
        if (!tinygltf::ReadWholeFile(&bytes, &why, file_.string(), nullptr)) fail("cannot read: " + trim(why));
        const std::string text(bytes.begin(), bytes.end());
        check_json_limits(text, file_.string());
        return loader.LoadASCIIFromString(&model_, &err, &warn, text.data(), unsigned(text.size()), base);
    }

    static std::string trim(std::string s)
    {
        while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
        return s;
    }

    std::vector<int> root_nodes() const
    {
        if (!model_.scenes.empty()) {
            size_t s = model_.defaultScene >= 0 ? size_t(model_.defaultScene) : 0;
            if (s >= model_.scenes.size()) fail("default scene " + std::to_string(s) + " does not exist");
            return model_.scenes[s].nodes;
        }
        std::vector<bool> isChild(model_.nodes.size(), false);
        for (const auto& node : model_.nodes)
            for (int c : node.children)
                if (c >= 0 && size_t(c) < isChild.size()) isChild[size_t(c)] = true;
        std::vector<int> roots;
        for (size_t i = 0; i < isChild.size(); ++i)
            if (!isChild[i]) roots.push_back(int(i));
        return roots;
    }

    // `chain`: the nodes from the root down to the parent, `index` is pushed onto it while visited.
    void visit(int index, const glm::mat4& parent, std::vector<int>& chain)
    {
        if (index < 0 || size_t(index) >= model_.nodes.size())
            fail("node " + std::to_string(index) + " does not exist");
        if (chain.size() > 256) fail("node hierarchy deeper than 256 (a cycle?)");
        const tinygltf::Node& node = model_.nodes[size_t(index)];
        glm::mat4 local(1.0f);
        if (node.matrix.size() == 16) {
            for (int i = 0; i < 16; ++i) glm::value_ptr(local)[i] = float(node.matrix[size_t(i)]);  // column-major
        } else {
            if (node.translation.size() == 3)
                local = glm::translate(local, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
            if (node.rotation.size() == 4)
                local *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]),
                                                  float(node.rotation[1]), float(node.rotation[2])));
            if (node.scale.size() == 3)
                local = glm::scale(local, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
        }
        const glm::mat4 world = parent * local;
        chain.push_back(index);
        if (node.mesh >= 0) add_mesh(node.mesh, world, chain);
        for (int child : node.children) visit(child, world, chain);
        chain.pop_back();
    }

    void add_mesh(int meshIndex, const glm::mat4& world, const std::vector<int>& chain)
    {
        if (size_t(meshIndex) >= model_.meshes.size()) fail("mesh " + std::to_string(meshIndex) + " does not exist");
        const tinygltf::Mesh& mesh = model_.meshes[size_t(meshIndex)];
        const std::string meshName = mesh.name.empty() ? "mesh" + std::to_string(meshIndex) : mesh.name;
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const std::string where = "mesh '" + meshName + "' primitive " + std::to_string(p);
            Object object;
            object.name = mesh.primitives.size() == 1 ? meshName : meshName + "/" + std::to_string(p);
            auto& cached = meshes_[{meshIndex, int(p)}];
            if (!cached) cached = read_primitive(mesh, p, object.name, "mesh '" + meshName + "'");
            if (cached->indices.empty()) {
                std::fprintf(stderr, "medusa: warning: %s: %s has no triangles (skipped)\n", file_.c_str(),
                             where.c_str());
                ++skipped_;
                continue;
            }
            object.mesh = cached;
            object.transform = world;
            object.animation = animation_for(chain, *cached);
            if (mesh.primitives[p].material >= 0) object.material = material(mesh.primitives[p].material);
            objects_.push_back(std::move(object));
        }
    }

    std::shared_ptr<MeshData> read_primitive(const tinygltf::Mesh& gltfMesh, size_t p, const std::string& name,
                                             const std::string& meshWhere)
    {
        const tinygltf::Primitive& prim = gltfMesh.primitives[p];
        const std::string where = meshWhere + " primitive " + std::to_string(p);
        if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES)
            fail(where + ": mode " + std::to_string(prim.mode) + " is not supported (only triangles)");
        auto attribute = [&](const char* key, bool required) {
            auto it = prim.attributes.find(key);
            if (it == prim.attributes.end() && required) fail(where + " has no " + key + " attribute (required)");
            return it == prim.attributes.end() ? -1 : it->second;
        };
        const auto positions = read(attribute("POSITION", true), "POSITION", where);
        const auto normals = read(attribute("NORMAL", true), "NORMAL", where);
        const auto uvs = read(attribute("TEXCOORD_0", true), "TEXCOORD_0", where);
        const int tangentAccessor = attribute("TANGENT", false);
        const auto tangents =
            tangentAccessor >= 0 ? read(tangentAccessor, "TANGENT", where) : std::vector<glm::dvec4>{};
        check_coordinates(positions, where + " POSITION");
        if (normals.size() != positions.size() || uvs.size() != positions.size() ||
            (!tangents.empty() && tangents.size() != positions.size()))
            fail(where + ": attributes have different vertex counts");

        auto mesh = std::make_shared<MeshData>();
        mesh->name = name;
        mesh->vertices.resize(positions.size());
        for (size_t i = 0; i < positions.size(); ++i) {
            Vertex& v = mesh->vertices[i];
            v.position = glm::vec3(positions[i]);
            glm::vec3 n(normals[i]);
            v.normal = glm::dot(n, n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
            v.uv = glm::vec2(uvs[i]);
            if (!tangents.empty()) v.tangent = glm::vec4(tangents[i]);
        }
        if (prim.indices >= 0) {
            const auto indices = read(prim.indices, "indices", where);
            for (size_t i = 0; i < indices.size(); ++i) {
                if (indices[i].x >= double(positions.size()))
                    fail(where + " indices: index " + std::to_string(uint64_t(indices[i].x)) + " at element " +
                         std::to_string(i) + " is out of range (" + std::to_string(positions.size()) + " vertices)");
                mesh->indices.push_back(uint32_t(indices[i].x));
            }
        } else {
            for (size_t i = 0; i < positions.size(); ++i) mesh->indices.push_back(uint32_t(i));
        }
        if (mesh->indices.empty()) return mesh;  // an empty primitive, skipped by add_mesh
        if (mesh->indices.size() % 3 != 0) fail(where + ": index count is not a multiple of 3");
        // The loader keeps the file's vertices as they are (no welding or splitting), so target
        // offsets apply to them one to one.
        read_targets(gltfMesh, p, *mesh, meshWhere);
        if (tangents.empty()) compute_tangents(*mesh);
        compute_bounds(*mesh);
        return mesh;
    }

    // --- the first animation -------------------------------------------------------------------

    // Every channel of animations[0] as a Track, by node and path, checked against the node (and
    // the mesh) it animates. The clip loops with the period of its latest key.
    void read_animation()
    {
        if (model_.animations.empty()) return;
        animated_ = true;
        const tinygltf::Animation& animation = model_.animations[0];
        for (size_t c = 0; c < animation.channels.size(); ++c) read_channel(animation, c);
    }

    void read_channel(const tinygltf::Animation& animation, size_t c)
    {
        const tinygltf::AnimationChannel& channel = animation.channels[c];
        if (channel.target_node < 0) return;  // no node: glTF says to ignore the channel
        const std::string node = "node " + std::to_string(channel.target_node);
        const std::string where =
            "animation 0 channel " + std::to_string(c) + " (" + node + " " + shortened(channel.target_path) + ")";
        if (size_t(channel.target_node) >= model_.nodes.size()) fail(where + ": " + node + " does not exist");
        const int width = channel_width(channel.target_path, model_.nodes[size_t(channel.target_node)], where);
        if (channel.sampler < 0 || size_t(channel.sampler) >= animation.samplers.size())
            fail(where + ": sampler " + std::to_string(channel.sampler) + " does not exist");
        Track track = read_sampler(animation.samplers[size_t(channel.sampler)], channel.target_path, width,
                                   where + " sampler " + std::to_string(channel.sampler));
        clipDuration_ = std::max(clipDuration_, track.duration());
        if (!tracks_.emplace(std::pair(channel.target_node, channel.target_path), std::move(track)).second)
            fail(where + ": another channel already animates the " + channel.target_path + " of " + node);
    }

    // Floats per key of a channel on `path` of `node`: 3 (translation, scale), 4 (rotation) or
    // the number of morph targets of the node's mesh (weights).
    int channel_width(const std::string& path, const tinygltf::Node& node, const std::string& where) const
    {
        if (path == "weights") {
            const bool hasMesh = node.mesh >= 0 && size_t(node.mesh) < model_.meshes.size() &&
                                 !model_.meshes[size_t(node.mesh)].primitives.empty();
            const size_t count = hasMesh ? model_.meshes[size_t(node.mesh)].primitives[0].targets.size() : 0;
            if (count == 0) fail(where + ": the node has no mesh with morph targets");
            return int(count);
        }
        if (path != "translation" && path != "rotation" && path != "scale")
            fail(where + ": target path " + quoted(path) +
                 " is not supported (expected translation, rotation, scale "
                 "or weights)");
        if (node.matrix.size() == 16)
            fail(where + ": the node gives a matrix; an animated node must give translation, rotation and scale");
        return path == "rotation" ? 4 : 3;
    }

    Track read_sampler(const tinygltf::AnimationSampler& sampler, const std::string& path, int width,
                       const std::string& where) const
    {
        Track track;
        track.width = width;
        track.quaternion = path == "rotation";
        track.interpolation = interpolation_of(sampler.interpolation, where);
        for (const glm::dvec4& t : read(sampler.input, "input", where)) track.times.push_back(float(t.x));
        if (track.times.empty()) fail(where + " input: no keys");
        for (size_t i = 1; i < track.times.size(); ++i)
            if (!(track.times[i] > track.times[i - 1]))
                fail(where + " input: key times are not strictly increasing (key " + std::to_string(i) + " at " +
                     std::to_string(track.times[i]) + " s, key " + std::to_string(i - 1) + " at " +
                     std::to_string(track.times[i - 1]) + " s)");
        track.values = read_outputs(sampler.output, path, track, where);
        return track;
    }

    Interpolation interpolation_of(const std::string& name, const std::string& where) const
    {
        if (name == "LINEAR") return Interpolation::Linear;
        if (name == "STEP") return Interpolation::Step;
        if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
        fail(where + ": interpolation " + quoted(name) + " is not supported (expected LINEAR, STEP or CUBICSPLINE)");
    }

    // The output accessor's values, flattened: `width` floats per key (three times that for
    // CUBICSPLINE: in-tangent, value, out-tangent); rotation keys normalized.
    std::vector<float> read_outputs(int index, const std::string& path, const Track& track,
                                    const std::string& where) const
    {
        const auto elements = read(index, path + " output", where);
        const size_t perKey = path == "weights" ? size_t(track.width) : 1;
        const size_t triples = track.interpolation == Interpolation::CubicSpline ? 3 : 1;
        if (elements.size() != track.times.size() * perKey * triples)
            fail(where + " output: " + std::to_string(elements.size()) + " elements for " +
                 std::to_string(track.times.size()) + " keys (expected " +
                 std::to_string(track.times.size() * perKey * triples) + ")");
        const int components = path == "weights" ? 1 : track.width;
        std::vector<float> values;
        for (size_t e = 0; e < elements.size(); ++e) {
            glm::dvec4 v = elements[e];
            if (path == "rotation" && triples == 1) v = unit_quaternion(v, where + " output: key " + std::to_string(e));
            for (int c = 0; c < components; ++c) {
                if (std::abs(v[c]) > kMaxCoordinate)
                    fail(where + " output: element " + std::to_string(e) + " has " + std::to_string(v[c]) +
                         ", beyond the limit of 1e6 in magnitude");
                values.push_back(float(v[c]));
            }
        }
        return values;
    }

    glm::dvec4 unit_quaternion(const glm::dvec4& q, const std::string& what) const
    {
        const double length = glm::length(q);
        if (!(length > 1e-6)) fail(what + " is a zero quaternion, not a rotation");
        return q / length;
    }

    // One node's rest transform and the tracks that animate it.
    NodeTransform node_transform(int index) const
    {
        const tinygltf::Node& node = model_.nodes[size_t(index)];
        NodeTransform out;
        if (node.matrix.size() == 16) {
            out.hasMatrix = true;
            for (int i = 0; i < 16; ++i) glm::value_ptr(out.restMatrix)[i] = float(node.matrix[size_t(i)]);
        }
        if (node.translation.size() == 3)
            out.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
        if (node.rotation.size() == 4)
            out.rotation = glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                                     float(node.rotation[2]));
        if (node.scale.size() == 3) out.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
        auto track = [&](const char* path) {
            const auto it = tracks_.find({index, path});
            return it == tracks_.end() ? std::optional<Track>() : std::optional<Track>(it->second);
        };
        out.translationTrack = track("translation");
        out.rotationTrack = track("rotation");
        out.scaleTrack = track("scale");
        return out;
    }

    // How the object drawn by the last node of `chain` moves; null for a file without animations
    // when neither the mesh has morph targets nor the node weights.
    std::shared_ptr<const ObjectAnimation> animation_for(const std::vector<int>& chain, const MeshData& mesh) const
    {
        const tinygltf::Node& node = model_.nodes[size_t(chain.back())];
        if (!animated_ && mesh.targets.empty() && node.weights.empty()) return nullptr;
        auto animation = std::make_shared<ObjectAnimation>();
        for (int index : chain) animation->nodes.push_back(node_transform(index));
        animation->gltfClipDuration = clipDuration_;
        if (const auto it = tracks_.find({chain.back(), "weights"}); it != tracks_.end()) {
            animation->gltfWeightsTrack = it->second;
        } else if (!node.weights.empty()) {
            // The node's own weights replace the mesh's: one key that holds for ever.
            Track weights;
            weights.width = int(mesh.targets.size());
            weights.interpolation = Interpolation::Step;
            weights.times = {0.0f};
            weights.values =
                default_weights(node.weights, mesh.targets.size(), "node " + std::to_string(chain.back()) + " weights");
            animation->gltfWeightsTrack = std::move(weights);
        }
        return animation;
    }

    // Reads the accessor of `semantic` (POSITION, ..., "indices") as up to four doubles per element
    // (normalized integers mapped to [0,1]), after checking its format and that every byte it
    // claims lies inside its bufferView and buffer: nothing is allocated for a count not backed by data.
    std::vector<glm::dvec4> read(int index, const std::string& semantic, const std::string& where) const
    {
        const std::string what = where + " " + semantic;
        const tinygltf::Accessor& acc = accessor_at(index, what);
        const std::string accessor = what + ": accessor " + std::to_string(index);
        if (acc.sparse.isSparse) fail(accessor + " is sparse; sparse accessors are supported for morph targets only");
        check_format(acc, semantic, accessor);
        return read_dense(acc, accessor, what);
    }

    const tinygltf::Accessor& accessor_at(int index, const std::string& what) const
    {
        if (index < 0 || size_t(index) >= model_.accessors.size())
            fail(what + ": accessor " + std::to_string(index) + " does not exist");
        return model_.accessors[size_t(index)];
    }

    // The elements of an accessor of a checked format, as read() returns them (sparse ignored).
    std::vector<glm::dvec4> read_dense(const tinygltf::Accessor& acc, const std::string& accessor,
                                       const std::string& what) const
    {
        if (acc.count == 0) return {};
        const size_t start = checked_start(acc, accessor);
        const tinygltf::BufferView& view = model_.bufferViews[size_t(acc.bufferView)];
        const std::vector<unsigned char>& data = model_.buffers[size_t(view.buffer)].data;
        const size_t stride = size_t(acc.ByteStride(view));
        const int components = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
        const size_t size = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType)));
        std::vector<glm::dvec4> out(acc.count, glm::dvec4(0.0));
        for (size_t i = 0; i < acc.count; ++i)
            for (int c = 0; c < components; ++c) {
                out[i][c] =
                    component(&data[start + i * stride + size_t(c) * size], acc.componentType, acc.normalized, what);
                if (!std::isfinite(out[i][c]))
                    fail(what + ": element " + std::to_string(i) + " is not finite (" + std::to_string(out[i][c]) +
                         ")");
            }
        return out;
    }

    // The accessor's type and componentType are ones the specification allows for `semantic`.
    void check_format(const tinygltf::Accessor& acc, const std::string& semantic, const std::string& accessor) const
    {
        const AccessorRule rule = rule_for(semantic);
        if (acc.type != rule.type)
            fail(accessor + ": type " + type_name(acc.type) + " is not allowed for " + semantic + " (expected " +
                 type_name(rule.type) + ")");
        const auto& allowed = rule.componentTypes;
        if (std::find(allowed.begin(), allowed.end(), acc.componentType) == allowed.end())
            fail(accessor + ": componentType " + std::to_string(acc.componentType) + " is not allowed for " + semantic +
                 " (expected " + rule.expected + ")");
        const bool normalizedOnly =
            semantic == "TEXCOORD_0" || semantic == "rotation output" || semantic == "weights output";
        if (normalizedOnly && acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !acc.normalized)
            fail(accessor + ": integer " + semantic + " must be normalized");
    }

    // A morph target's POSITION or NORMAL offsets: a float VEC3 accessor of one element per
    // vertex, which may be sparse (tinygltf reads the sparse fields but does not apply them; that
    // is done here), on a bufferView or, without one, on zeros. Empty when the target has none.
    std::vector<glm::vec3> read_target(const std::map<std::string, int>& target, const std::string& semantic,
                                       size_t vertices, const std::string& where)
    {
        const auto it = target.find(semantic);
        if (it == target.end()) return {};
        const std::string what = where + " " + semantic;
        const tinygltf::Accessor& acc = accessor_at(it->second, what);
        const std::string accessor = what + ": accessor " + std::to_string(it->second);
        check_format(acc, semantic, accessor);
        if (acc.count != vertices)
            fail(accessor + " has " + std::to_string(acc.count) + " elements, but the primitive has " +
                 std::to_string(vertices) + " vertices");
        if (acc.bufferView < 0 && !acc.sparse.isSparse)
            fail(accessor + " has no bufferView and is not sparse (all-zero accessors are not supported)");
        if (acc.bufferView < 0 && (unbackedOffsets_ += acc.count) > kMaxUnbackedOffsets)
            fail(accessor + ": sparse accessors without a bufferView add up to more than " +
                 std::to_string(kMaxUnbackedOffsets) + " morph-target offsets, more than the file holds data for");
        std::vector<glm::dvec4> values =
            acc.bufferView < 0 ? std::vector<glm::dvec4>(acc.count, glm::dvec4(0.0)) : read_dense(acc, accessor, what);
        if (acc.sparse.isSparse) apply_sparse(acc, values, accessor, what);
        if (semantic == "POSITION") check_coordinates(values, what);
        std::vector<glm::vec3> out;
        out.reserve(values.size());
        for (const glm::dvec4& v : values) out.emplace_back(v);
        return out;
    }

    // Writes a sparse accessor's values over `out` at its indices (glTF 2.0, 3.6.2.3): the indices
    // an unsigned integer accessor, strictly increasing and below the accessor's count, the values
    // one element of the accessor's type each.
    void apply_sparse(const tinygltf::Accessor& acc, std::vector<glm::dvec4>& out, const std::string& accessor,
                      const std::string& what) const
    {
        const auto& sparse = acc.sparse;
        if (sparse.count < 1 || size_t(sparse.count) > acc.count)
            fail(accessor + ": sparse count " + std::to_string(sparse.count) + " is not in [1, " +
                 std::to_string(acc.count) + "]");
        if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
            fail(accessor + ": sparse indices or values have a negative byteOffset");
        tinygltf::Accessor indices;
        indices.bufferView = sparse.indices.bufferView;
        indices.byteOffset = size_t(sparse.indices.byteOffset);
        indices.componentType = sparse.indices.componentType;
        indices.type = TINYGLTF_TYPE_SCALAR;
        indices.count = size_t(sparse.count);
        tinygltf::Accessor values = acc;
        values.bufferView = sparse.values.bufferView;
        values.byteOffset = size_t(sparse.values.byteOffset);
        values.count = size_t(sparse.count);
        check_format(indices, "indices", accessor + " sparse indices");
        const auto at = read_dense(indices, accessor + " sparse indices", what + " sparse indices");
        const auto replacements = read_dense(values, accessor + " sparse values", what + " sparse values");
        for (size_t i = 0; i < at.size(); ++i) {
            if (at[i].x >= double(acc.count) || (i > 0 && at[i].x <= at[i - 1].x))
                fail(accessor + ": sparse index " + std::to_string(uint64_t(at[i].x)) + " at element " +
                     std::to_string(i) + " is out of range or not above the one before it (count " +
                     std::to_string(acc.count) + ")");
            out[size_t(at[i].x)] = replacements[i];
        }
    }

    // The morph targets of primitive `p`, with the mesh's default weights (mesh.weights, else 0)
    // and names (extras.targetNames, else "target<k>").
    void read_targets(const tinygltf::Mesh& gltfMesh, size_t p, MeshData& mesh, const std::string& meshWhere)
    {
        const auto& targets = gltfMesh.primitives[p].targets;
        const size_t count = gltfMesh.primitives[0].targets.size();
        if (targets.size() != count)
            fail(meshWhere + " primitive " + std::to_string(p) + " has " + std::to_string(targets.size()) +
                 " morph targets, primitive 0 has " + std::to_string(count) + " (they must all have the same)");
        const std::vector<std::string> names = target_names(gltfMesh, meshWhere);
        for (size_t k = 0; k < count; ++k) {
            const std::string where = meshWhere + " primitive " + std::to_string(p) + " target " + std::to_string(k);
            const size_t n = mesh.vertices.size();
            MorphTarget target{names[k], read_target(targets[k], "POSITION", n, where),
                               read_target(targets[k], "NORMAL", n, where)};
            if (target.positions.empty()) target.positions.assign(n, glm::vec3(0.0f));
            mesh.targets.push_back(std::move(target));
        }
        mesh.defaultWeights = default_weights(gltfMesh.weights, count, meshWhere + " weights");
    }

    std::vector<std::string> target_names(const tinygltf::Mesh& gltfMesh, const std::string& meshWhere) const
    {
        const size_t count = gltfMesh.primitives[0].targets.size();
        std::vector<std::string> names;
        for (size_t k = 0; k < count; ++k) names.push_back("target" + std::to_string(k));
        if (!gltfMesh.extras.IsObject() || !gltfMesh.extras.Has("targetNames")) return names;
        const tinygltf::Value& given = gltfMesh.extras.Get("targetNames");
        if (!given.IsArray() || given.ArrayLen() != count)
            fail(meshWhere + " extras.targetNames: expected an array of " + std::to_string(count) +
                 " names (one per morph target)");
        for (size_t k = 0; k < count; ++k) {
            if (!given.Get(int(k)).IsString())
                fail(meshWhere + " extras.targetNames[" + std::to_string(k) + "] is not a string");
            names[k] = given.Get(int(k)).Get<std::string>();
        }
        return names;
    }

    // `given` (mesh.weights or node.weights) as one float per target; zeros when it is empty.
    std::vector<float> default_weights(const std::vector<double>& given, size_t count, const std::string& what) const
    {
        if (given.empty()) return std::vector<float>(count, 0.0f);
        if (given.size() != count)
            fail(what + ": " + std::to_string(given.size()) + " values for " + std::to_string(count) +
                 " morph targets");
        std::vector<float> out;
        for (double w : given) {
            if (!std::isfinite(w) || std::abs(w) > kMaxCoordinate)
                fail(what + ": " + std::to_string(w) + " is not a finite weight of magnitude at most 1e6");
            out.push_back(float(w));
        }
        return out;
    }

    // The byte offset of the accessor's first element in its buffer, once every element is known
    // to lie inside the bufferView and the bufferView inside the buffer (no overflow anywhere).
    size_t checked_start(const tinygltf::Accessor& acc, const std::string& accessor) const
    {
        if (acc.bufferView < 0) fail(accessor + " has no bufferView (all-zero accessors are not supported)");
        if (size_t(acc.bufferView) >= model_.bufferViews.size())
            fail(accessor + ": bufferView " + std::to_string(acc.bufferView) + " does not exist");
        const tinygltf::BufferView& view = model_.bufferViews[size_t(acc.bufferView)];
        const std::string viewName = "bufferView " + std::to_string(acc.bufferView);
        if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
            fail(accessor + ": " + viewName + ": buffer " + std::to_string(view.buffer) + " does not exist");
        const size_t bufferBytes = model_.buffers[size_t(view.buffer)].data.size();
        size_t viewEnd = 0;
        if (__builtin_add_overflow(view.byteOffset, view.byteLength, &viewEnd) || viewEnd > bufferBytes)
            fail(accessor + ": " + viewName + " (byteOffset " + std::to_string(view.byteOffset) + ", byteLength " +
                 std::to_string(view.byteLength) + ") runs past the end of buffer " + std::to_string(view.buffer) +
                 " (" + std::to_string(bufferBytes) + " bytes)");
        const size_t element = size_t(tinygltf::GetNumComponentsInType(uint32_t(acc.type))) *
                               size_t(tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType)));
        const int stride = acc.ByteStride(view);
        if (stride <= 0 || size_t(stride) < element || view.byteStride > 252)
            fail(accessor + ": " + viewName + " byteStride " + std::to_string(view.byteStride) +
                 " is invalid (at least the element size " + std::to_string(element) +
                 ", a multiple of its component size, at most 252)");
        size_t claimed = 0;  // bytes from the view's start to the end of the last element
        const bool overflow = __builtin_mul_overflow(acc.count - 1, size_t(stride), &claimed) ||
                              __builtin_add_overflow(claimed, element, &claimed) ||
                              __builtin_add_overflow(claimed, acc.byteOffset, &claimed);
        if (overflow || claimed > view.byteLength)
            fail(accessor + " claims " + std::to_string(acc.count) + " elements of " + std::to_string(element) +
                 " bytes (stride " + std::to_string(stride) + ", byteOffset " + std::to_string(acc.byteOffset) +
                 "): " + (overflow ? std::string("more than 2^64") : std::to_string(claimed)) + " bytes, but " +
                 viewName + " holds " + std::to_string(view.byteLength) + "; the data runs past its end");
        return view.byteOffset + acc.byteOffset;
    }

    // POSITION coordinates are bounded (kMaxCoordinate): the GPU works in float.
    void check_coordinates(const std::vector<glm::dvec4>& positions, const std::string& what) const
    {
        for (size_t i = 0; i < positions.size(); ++i)
            for (int c = 0; c < 3; ++c)
                if (std::abs(positions[i][c]) > kMaxCoordinate)
                    fail(what + ": element " + std::to_string(i) + " has coordinate " +
                         std::to_string(positions[i][c]) + ", beyond the limit of 1e6 in magnitude");
    }

    double component(const unsigned char* p, int type, bool normalized, const std::string& what) const
    {
        auto get = [p](auto value) {
            std::memcpy(&value, p, sizeof(value));
            return value;
        };
        switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return get(float{});
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? get(uint8_t{}) / 255.0 : get(uint8_t{});
        case TINYGLTF_COMPONENT_TYPE_BYTE: return normalized ? std::max(get(int8_t{}) / 127.0, -1.0) : get(int8_t{});
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return normalized ? get(uint16_t{}) / 65535.0 : get(uint16_t{});
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return normalized ? std::max(get(int16_t{}) / 32767.0, -1.0) : get(int16_t{});
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return get(uint32_t{});
        default: fail(what + ": unsupported component type " + std::to_string(type));
        }
    }

    Material material(int index)
    {
        if (size_t(index) >= model_.materials.size()) fail("material " + std::to_string(index) + " does not exist");
        const tinygltf::Material& m = model_.materials[size_t(index)];
        Material out;
        const auto& pbr = m.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() >= 3)
            out.baseColor = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
        out.roughness = float(pbr.roughnessFactor);
        out.baseColorTexture = texture(pbr.baseColorTexture.index, true);
        out.normalTexture = texture(m.normalTexture.index, false);
        if (auto it = m.extensions.find("KHR_materials_ior"); it != m.extensions.end() && it->second.Has("ior")) {
            out.params["ior"] = it->second.Get("ior").GetNumberAsDouble();
            out.gltfParams.insert("ior");
        }
        if (auto it = m.extensions.find("KHR_materials_volume"); it != m.extensions.end()) {
            const tinygltf::Value& volume = it->second;
            if (volume.Has("attenuationColor") && volume.Get("attenuationColor").IsArray()) {
                nlohmann::json colour = nlohmann::json::array();
                for (size_t i = 0; i < volume.Get("attenuationColor").ArrayLen(); ++i)
                    colour.push_back(volume.Get("attenuationColor").Get(int(i)).GetNumberAsDouble());
                out.params["attenuationColor"] = colour;
                out.gltfParams.insert("attenuationColor");
            }
            if (volume.Has("attenuationDistance")) {
                out.params["attenuationDistance"] = volume.Get("attenuationDistance").GetNumberAsDouble();
                out.gltfParams.insert("attenuationDistance");
            }
        }
        return out;
    }

    std::shared_ptr<ImageData> texture(int textureIndex, bool srgb)
    {
        if (textureIndex < 0) return nullptr;
        if (size_t(textureIndex) >= model_.textures.size())
            fail("texture " + std::to_string(textureIndex) + " does not exist");
        const int source = model_.textures[size_t(textureIndex)].source;
        if (source < 0 || size_t(source) >= model_.images.size())
            fail("texture " + std::to_string(textureIndex) + " has no image");
        auto& cached = images_[{source, srgb}];
        if (!cached) cached = image(size_t(source), srgb);
        return cached;
    }

    std::shared_ptr<ImageData> image(size_t index, bool srgb) const
    {
        const tinygltf::Image& img = model_.images[index];
        const bool embedded = img.uri.empty() || img.uri.rfind("data:", 0) == 0;
        if (img.image.empty()) {
            if (embedded)
                fail("image[" + std::to_string(index) + "] '" + img.name +
                     "' is embedded but is not a decodable image");
            return load_image(confined_path(img.uri), srgb);
        }
        const std::string name =
            embedded ? file_.string() + ": image[" + std::to_string(index) + "]" : confined_path(img.uri).string();
        return decode_image(name, image_format(img), img.image, srgb);
    }

    // The OpenImageIO format (by extension) of an image: from its mimeType, else its uri.
    static std::string image_format(const tinygltf::Image& img)
    {
        if (img.mimeType == "image/jpeg") return "jpg";
        if (img.mimeType == "image/png") return "png";
        if (img.uri.rfind("data:image/jpeg", 0) == 0) return "jpg";
        if (img.uri.rfind("data:", 0) != 0) {
            std::string ext = fs::path(img.uri).extension().string();
            for (auto& ch : ext) ch = char(std::tolower(uchar(ch)));
            if (ext.size() > 1) return ext.substr(1);
        }
        return "png";
    }

    // The file an external uri names, once it is known to stay inside the glTF's folder.
    fs::path confined_path(const std::string& uri) const
    {
        const std::string decoded = uri_decode(uri);
        const std::string problem = confinement_problem(file_.parent_path(), decoded);
        if (!problem.empty()) fail(problem);
        return file_.parent_path() / decoded;
    }

    // tinygltf only warns about a missing external image; name the file instead.
    void check_images() const
    {
        for (const auto& img : model_.images) {
            if (!img.image.empty() || img.uri.empty() || img.uri.rfind("data:", 0) == 0) continue;
            const fs::path path = confined_path(img.uri);
            std::error_code ec;
            if (!fs::is_regular_file(path, ec))
                throw InputError(path.string() + ": image file not found (referenced by " + file_.string() + ")");
        }
    }

    fs::path file_;
    tinygltf::Model model_;
    std::vector<Object> objects_;
    std::map<std::pair<int, int>, std::shared_ptr<MeshData>> meshes_;
    std::map<std::pair<int, bool>, std::shared_ptr<ImageData>> images_;
    int skipped_ = 0;             // empty primitives left out
    size_t unbackedOffsets_ = 0;  // morph-target offsets read from sparse accessors without a bufferView
    bool animated_ = false;       // the file has an animation
    std::map<std::pair<int, std::string>, Track> tracks_;  // the first animation's, by node and path
    double clipDuration_ = 0.0;
};

}  // namespace

std::vector<Object> load_gltf(const std::filesystem::path& file)
{
    return GltfLoader(file).load();
}

}  // namespace medusa
