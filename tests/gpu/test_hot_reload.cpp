// Shader hot reload (reload_shaders, the demo's R key): the shaders are copied to a temporary
// MEDUSA_GLSL_DIR, edited between frames and reloaded. An edit shows in the next frame, an edit of
// an #include'd file too (the SPIR-V cache must not serve the old code), and a syntax error keeps
// the previous pipelines and names the file and line, also in a shader whose pipelines are made
// on first use.
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "harness.h"

#include "engine/renderer.h"
#include "engine/shader.h"
#include "passes/registry.h"

using namespace medusa;
using namespace medusa::test;

namespace {

constexpr uint32_t kSize = 64;

const char* kScene = R"({"shots": [{"name": "a", "position": [0, 0.5, 3], "target": [0, 0, 0], "fov": 40}],
    "environment": {"type": "sky", "zenith": [0.1, 0.2, 0.4], "horizon": [0.5, 0.5, 0.5], "ground": [0.1, 0.1, 0.1]},
    "objects": [{"name": "tile", "mesh": {"generator": "plane", "params": {"size": [2, 2], "facing": "z"}},
                 "material": {"type": "standard", "baseColor": [0.8, 0.3, 0.2]}}]})";

// Sets an environment variable for the lifetime of the object, then restores it.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const std::string& value) : name_(name)
    {
        if (const char* old = std::getenv(name)) old_ = old;
        setenv(name, value.c_str(), 1);
    }
    ~ScopedEnv()
    {
        if (old_)
            setenv(name_, old_->c_str(), 1);
        else
            unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

// A copy of the shader directory and an empty SPIR-V cache, removed afterwards.
struct ShaderCopy {
    std::filesystem::path root =
        std::filesystem::temp_directory_path() / ("medusa-hot-reload-" + std::to_string(::getpid()));
    std::filesystem::path glsl = root / "glsl";
    ShaderCopy()
    {
        std::filesystem::remove_all(root);
        std::filesystem::create_directories(root / "cache");
        std::filesystem::copy(shader_directory(), glsl, std::filesystem::copy_options::recursive);
    }
    ~ShaderCopy() { std::filesystem::remove_all(root); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(glsl / name) << text; }
    std::string read(const std::string& name) const
    {
        std::ostringstream text;
        text << std::ifstream(glsl / name).rdbuf();
        return text.str();
    }
};

// The tone-mapping shader with its main() replaced by `body` (the rest kept so the interface stays).
std::string tonemap_with_body(const std::string& head, const std::string& body)
{
    return "#version 460\n#include \"base_shared.h\"\n" + head +
           "layout(set = 0, binding = TONEMAP_BINDING_SOURCE) uniform sampler2D hdr;\n"
           "layout(push_constant) uniform TonemapPushBlock { TonemapPush params; };\n"
           "layout(location = 0) in vec2 uv;\n"
           "layout(location = 0) out vec4 outColor;\n"
           "void main()\n{\n" +
           body + "\n}\n";
}

// A boa (its pipelines are made on first use, one per bump form and map count) before the tile.
const char* kBoaScene = R"({"shots": [{"name": "a", "position": [0, 0.5, 3], "target": [0, 0, 0], "fov": 40}],
    "environment": {"type": "sky", "zenith": [0.1, 0.2, 0.4], "horizon": [0.5, 0.5, 0.5], "ground": [0.1, 0.1, 0.1]},
    "objects": [{"name": "tile", "mesh": {"generator": "plane", "params": {"size": [2, 2], "facing": "z"}},
                 "material": {"type": "standard", "baseColor": [0.8, 0.3, 0.2]}},
                {"name": "boa", "mesh": {"generator": "sphere", "params": {"radius": 0.5}},
                 "material": {"type": "boa", "baseColor": [0.35, 0.18, 0.08],
                              "displacement": [{"generator": "scales", "params": {"size": [128, 32]}}]}}]})";

struct Frames {
    explicit Frames(const char* json = kScene)
        : scene(parse_scene(json, "hot-reload.json", scene_schema(technique_registry())))
    {
    }
    Scene scene;
    GpuScene gpuScene{gpu(), scene};
    FrameGraph graph{gpu()};
    std::unique_ptr<Renderer> renderer =
        std::make_unique<Renderer>(gpu(), graph, gpuScene, VK_FORMAT_R8G8B8A8_SRGB, technique_registry());
    OptionValues options{all_options(technique_registry())};

    ImageData render()
    {
        return run_frame(graph, [&](FrameGraph& g) {
            ImageDesc desc;
            desc.format = VK_FORMAT_R8G8B8A8_SRGB;
            desc.width = desc.height = kSize;
            const ImageRef output = g.create("output", desc);
            renderer->build_frame(g,
                                  FrameRequest{Camera::from_shot(scene.shots[0]), kSize, kSize, output, options, ""});
            return std::vector<ImageRef>{output};
        })[0];
    }
    ReloadResult reload() { return reload_shaders(gpu(), graph, gpuScene, renderer); }
};

// Whether every pixel is `rgb` (within one 8-bit step).
bool uniform_colour(const ImageData& image, glm::vec3 rgb)
{
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(texel(image, x, y, c) - rgb[c]) > 1.0f / 255.0f) return false;
    return true;
}

}  // namespace

TEST_CASE("hot reload: an edited shader shows in the next frame; a broken one keeps the last pipelines")
{
    const ShaderCopy copy;
    const ScopedEnv glslDir("MEDUSA_GLSL_DIR", copy.glsl.string());
    const ScopedEnv cacheDir("MEDUSA_SHADER_CACHE", (copy.root / "cache").string());
    Frames frames;
    const ImageData original = frames.render();
    CHECK_FALSE(uniform_colour(original, glm::vec3(1.0f, 0.0f, 1.0f)));

    copy.write("base/tonemap.frag", tonemap_with_body("", "outColor = vec4(1.0, 0.0, 1.0, 1.0);"));
    REQUIRE(frames.reload().ok);
    const ImageData magenta = frames.render();
    CHECK(uniform_colour(magenta, glm::vec3(1.0f, 0.0f, 1.0f)));

    // Line 9 of the file: an operator without its operand.
    copy.write("base/tonemap.frag", tonemap_with_body("", "outColor = vec4(0.0) +;"));
    const ReloadResult broken = frames.reload();
    CHECK_FALSE(broken.ok);
    CHECK_MESSAGE(broken.message.find("base/tonemap.frag:9:") != std::string::npos, broken.message);
    CHECK(frames.render().pixels == magenta.pixels);

    // An edited #include'd file alone changes the shader (the cache key covers it).
    copy.write("base/reload_colour.glsl", "#define RELOAD_COLOUR vec3(0.0, 1.0, 0.0)\n");
    copy.write("base/tonemap.frag",
               tonemap_with_body("#include \"reload_colour.glsl\"\n", "outColor = vec4(RELOAD_COLOUR, 1.0);"));
    REQUIRE(frames.reload().ok);
    CHECK(uniform_colour(frames.render(), glm::vec3(0.0f, 1.0f, 0.0f)));
    copy.write("base/reload_colour.glsl", "#define RELOAD_COLOUR vec3(0.0, 0.0, 1.0)\n");
    REQUIRE(frames.reload().ok);
    CHECK(uniform_colour(frames.render(), glm::vec3(0.0f, 0.0f, 1.0f)));
    EXPECT_NO_VALIDATION();
}

TEST_CASE("hot reload: a broken shader whose pipelines are made on first use fails the reload, not the next frame")
{
    const ShaderCopy copy;
    const ScopedEnv glslDir("MEDUSA_GLSL_DIR", copy.glsl.string());
    const ScopedEnv cacheDir("MEDUSA_SHADER_CACHE", (copy.root / "cache").string());
    Frames frames(kBoaScene);
    const ImageData original = frames.render();
    for (const char* name : {"bump/bump.glsl", "base/standard.frag"}) {
        CAPTURE(name);
        const std::string source = copy.read(name);
        copy.write(name, source + "\nthis is not glsl\n");
        const ReloadResult broken = frames.reload();
        CHECK_FALSE(broken.ok);
        CHECK_MESSAGE(broken.message.find(name) != std::string::npos, broken.message);
        CHECK(frames.render().pixels == original.pixels);
        copy.write(name, source);
    }
    REQUIRE(frames.reload().ok);
    CHECK(frames.render().pixels == original.pixels);
    EXPECT_NO_VALIDATION();
}
