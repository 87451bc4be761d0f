// glTF 2.0 loading through tinygltf: every triangle primitive of the default scene becomes an
// Object with its node's world transform and its material's colour, roughness and textures.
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
    return {TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "5126 FLOAT"};  // POSITION, NORMAL
}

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
        for (int root : root_nodes()) visit(root, glm::mat4(1.0f), 0);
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

    void visit(int index, const glm::mat4& parent, int depth)
    {
        if (index < 0 || size_t(index) >= model_.nodes.size())
            fail("node " + std::to_string(index) + " does not exist");
        if (depth > 256) fail("node hierarchy deeper than 256 (a cycle?)");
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
        if (node.mesh >= 0) add_mesh(node.mesh, world);
        for (int child : node.children) visit(child, world, depth + 1);
    }

    void add_mesh(int meshIndex, const glm::mat4& world)
    {
        if (size_t(meshIndex) >= model_.meshes.size()) fail("mesh " + std::to_string(meshIndex) + " does not exist");
        const tinygltf::Mesh& mesh = model_.meshes[size_t(meshIndex)];
        const std::string meshName = mesh.name.empty() ? "mesh" + std::to_string(meshIndex) : mesh.name;
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const std::string where = "mesh '" + meshName + "' primitive " + std::to_string(p);
            Object object;
            object.name = mesh.primitives.size() == 1 ? meshName : meshName + "/" + std::to_string(p);
            auto& cached = meshes_[{meshIndex, int(p)}];
            if (!cached) cached = read_primitive(mesh.primitives[p], object.name, where);
            if (cached->indices.empty()) {
                std::fprintf(stderr, "medusa: warning: %s: %s has no triangles (skipped)\n", file_.c_str(),
                             where.c_str());
                ++skipped_;
                continue;
            }
            object.mesh = cached;
            object.transform = world;
            if (mesh.primitives[p].material >= 0) object.material = material(mesh.primitives[p].material);
            objects_.push_back(std::move(object));
        }
    }

    std::shared_ptr<MeshData> read_primitive(const tinygltf::Primitive& prim, const std::string& name,
                                             const std::string& where)
    {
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
        if (tangents.empty()) compute_tangents(*mesh);
        compute_bounds(*mesh);
        return mesh;
    }

    // Reads the accessor of `semantic` (POSITION, ..., "indices") as up to four doubles per element
    // (normalized integers mapped to [0,1]), after checking its format and that every byte it
    // claims lies inside its bufferView and buffer: nothing is allocated for a count not backed by data.
    std::vector<glm::dvec4> read(int index, const std::string& semantic, const std::string& where) const
    {
        const std::string what = where + " " + semantic;
        if (index < 0 || size_t(index) >= model_.accessors.size())
            fail(what + ": accessor " + std::to_string(index) + " does not exist");
        const tinygltf::Accessor& acc = model_.accessors[size_t(index)];
        const std::string accessor = what + ": accessor " + std::to_string(index);
        if (acc.sparse.isSparse) fail(accessor + " is sparse; sparse accessors are not supported");
        check_format(acc, semantic, accessor);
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
        if (semantic == "TEXCOORD_0" && acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !acc.normalized)
            fail(accessor + ": integer TEXCOORD_0 must be normalized");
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
    int skipped_ = 0;  // empty primitives left out
};

}  // namespace

std::vector<Object> load_gltf(const std::filesystem::path& file)
{
    return GltfLoader(file).load();
}

}  // namespace medusa
