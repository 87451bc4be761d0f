// glTF 2.0 loading through tinygltf: every triangle primitive of the default scene becomes an
// Object with its node's world transform and its material's colour, roughness and textures.
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "image_io.h"
#include "procedural.h"
#include "scene.h"

namespace medusa {
namespace {

namespace fs = std::filesystem;
using uchar = unsigned char;

// Decodes embedded and external images with tinygltf's stb loader, but never fails the whole file:
// an image left empty is loaded again by uri (load_image names the file) or reported.
bool decode_or_defer(tinygltf::Image* image, const int index, std::string*, std::string* warn, int w, int h,
                     const unsigned char* bytes, int size, void*)
{
    std::string ignored;
    if (!tinygltf::LoadImageData(image, index, &ignored, warn, w, h, bytes, size, nullptr)) image->image.clear();
    return true;
}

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
        loader.SetImageLoader(decode_or_defer, nullptr);
        std::string err, warn, ext = file_.extension().string();
        for (auto& ch : ext) ch = char(std::tolower(uchar(ch)));
        bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model_, &err, &warn, file_.string())
                                : loader.LoadASCIIFromFile(&model_, &err, &warn, file_.string());
        if (!ok || !err.empty()) fail("cannot load glTF: " + trim(err.empty() ? warn : err));
        for (int root : root_nodes()) visit(root, glm::mat4(1.0f), 0);
        check_images();
        if (!warn.empty()) fail("glTF loader warning: " + trim(warn));
        return std::move(objects_);
    }

private:
    [[noreturn]] void fail(const std::string& why) const { throw InputError(file_.string() + ": " + why); }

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
        const auto positions = read(attribute("POSITION", true), where + " POSITION");
        const auto normals = read(attribute("NORMAL", true), where + " NORMAL");
        const auto uvs = read(attribute("TEXCOORD_0", true), where + " TEXCOORD_0");
        const int tangentAccessor = attribute("TANGENT", false);
        const auto tangents =
            tangentAccessor >= 0 ? read(tangentAccessor, where + " TANGENT") : std::vector<glm::dvec4>{};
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
            for (const auto& value : read(prim.indices, where + " indices")) {
                if (value.x < 0.0 || value.x >= double(positions.size())) fail(where + ": index out of range");
                mesh->indices.push_back(uint32_t(value.x));
            }
        } else {
            for (size_t i = 0; i < positions.size(); ++i) mesh->indices.push_back(uint32_t(i));
        }
        if (mesh->indices.size() % 3 != 0) fail(where + ": index count is not a multiple of 3");
        if (tangents.empty()) compute_tangents(*mesh);
        compute_bounds(*mesh);
        return mesh;
    }

    // Reads any accessor as up to four doubles per element (normalized integers mapped to [0,1] / [-1,1]).
    std::vector<glm::dvec4> read(int index, const std::string& what) const
    {
        if (index < 0 || size_t(index) >= model_.accessors.size())
            fail(what + ": accessor " + std::to_string(index) + " does not exist");
        const tinygltf::Accessor& acc = model_.accessors[size_t(index)];
        if (acc.sparse.isSparse) fail(what + ": sparse accessors are not supported");
        const int components = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
        const int size = tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType));
        if (components < 1 || components > 4 || size <= 0) fail(what + ": unsupported accessor type");
        std::vector<glm::dvec4> out(acc.count, glm::dvec4(0.0));
        if (acc.bufferView < 0 || acc.count == 0) return out;
        if (size_t(acc.bufferView) >= model_.bufferViews.size()) fail(what + ": bufferView does not exist");
        const tinygltf::BufferView& view = model_.bufferViews[size_t(acc.bufferView)];
        if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size()) fail(what + ": buffer does not exist");
        const std::vector<unsigned char>& data = model_.buffers[size_t(view.buffer)].data;
        const int stride = acc.ByteStride(view);
        if (stride <= 0) fail(what + ": invalid byteStride");
        const size_t start = view.byteOffset + acc.byteOffset;
        const size_t end = start + (acc.count - 1) * size_t(stride) + size_t(components * size);
        if (end > data.size() || end > view.byteOffset + view.byteLength)
            fail(what + ": data runs past the end of its buffer");
        for (size_t i = 0; i < acc.count; ++i)
            for (int c = 0; c < components; ++c)
                out[i][c] = component(&data[start + i * size_t(stride) + size_t(c * size)], acc.componentType,
                                      acc.normalized, what);
        return out;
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
        if (img.image.empty()) {
            if (img.uri.empty() || img.uri.rfind("data:", 0) == 0)
                fail("image[" + std::to_string(index) + "] '" + img.name +
                     "' is embedded but is not a decodable image");
            return load_image(file_.parent_path() / uri_decode(img.uri), srgb);
        }
        const int bytes = img.bits == 16 ? 2 : 1;
        if (img.width <= 0 || img.height <= 0 || img.component < 1 || img.component > 4 ||
            img.image.size() < size_t(img.width) * size_t(img.height) * size_t(img.component) * size_t(bytes))
            fail("image[" + std::to_string(index) + "] '" + img.name + "' has inconsistent size");
        auto out = std::make_shared<ImageData>();
        out->name = img.uri.empty() || img.uri.rfind("data:", 0) == 0
                        ? file_.string() + ": image[" + std::to_string(index) + "]"
                        : (file_.parent_path() / uri_decode(img.uri)).string();
        out->width = img.width;
        out->height = img.height;
        out->channels = img.component;
        out->srgb = srgb;
        out->pixels.resize(size_t(img.width) * size_t(img.height) * size_t(img.component));
        for (size_t i = 0; i < out->pixels.size(); ++i) {
            uint16_t raw = 0;
            if (bytes == 2)
                std::memcpy(&raw, &img.image[2 * i], 2);
            else
                raw = img.image[i];
            float v = float(raw) / (bytes == 2 ? 65535.0f : 255.0f);
            bool colour = srgb && int(i % size_t(img.component)) < 3;
            out->pixels[i] = colour ? (v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f)) : v;
        }
        return out;
    }

    // tinygltf only warns about a missing external image; name the file instead.
    void check_images() const
    {
        for (const auto& img : model_.images) {
            if (!img.image.empty() || img.uri.empty() || img.uri.rfind("data:", 0) == 0) continue;
            const fs::path path = file_.parent_path() / uri_decode(img.uri);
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
};

}  // namespace

std::vector<Object> load_gltf(const std::filesystem::path& file)
{
    return GltfLoader(file).load();
}

}  // namespace medusa
