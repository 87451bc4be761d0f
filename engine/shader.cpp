#include "shader.h"
#include "install_paths.h"

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include "cache_file.h"
#include "vk_check.h"

namespace medusa {

namespace {

std::string read_text(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) throw ShaderError(file.string() + ": cannot open shader source");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

EShLanguage stage_of(const std::string& name)
{
    const std::string ext = std::filesystem::path(name).extension().string();
    if (ext == ".vert") return EShLangVertex;
    if (ext == ".frag") return EShLangFragment;
    if (ext == ".comp") return EShLangCompute;
    throw ShaderError(name + ": unknown shader stage (expected .vert, .frag or .comp)");
}

// Where `#include "header"` in `includer` is found: beside the including file, else under the
// shader root (so "common/common.glsl" works from any folder). Empty when neither exists.
std::filesystem::path resolve_include(const std::filesystem::path& root, const std::filesystem::path& includer,
                                      const std::string& header)
{
    std::error_code ec;
    for (const std::filesystem::path& candidate : {includer.parent_path() / header, root / header})
        if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
    return {};
}

class Includer : public glslang::TShader::Includer {
public:
    explicit Includer(std::filesystem::path root) : root_(std::move(root)) {}
    IncludeResult* includeLocal(const char* header, const char* includer, size_t) override
    {
        return include(header, includer);
    }
    IncludeResult* includeSystem(const char* header, const char* includer, size_t) override
    {
        return include(header, includer);
    }
    void releaseInclude(IncludeResult* result) override
    {
        if (!result) return;
        delete static_cast<std::string*>(result->userData);
        delete result;
    }

private:
    IncludeResult* include(const char* header, const char* includer)
    {
        const std::filesystem::path file = resolve_include(root_, includer, header);
        if (file.empty()) return nullptr;  // glslang reports "could not process include directive"
        auto* text = new std::string(read_text(file));
        return new IncludeResult(file.string(), text->data(), text->size(), text);
    }
    std::filesystem::path root_;
};

// Every source file a shader pulls in through #include, for the cache key.
void collect_sources(const std::filesystem::path& root, const std::filesystem::path& file, std::set<std::string>& seen,
                     std::string& all)
{
    if (!seen.insert(file.string()).second) return;
    const std::string text = read_text(file);
    all += file.string() + '\n' + text;
    static const std::regex include(R"(#\s*include\s*"([^"]+)\")");
    for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
        const std::filesystem::path found = resolve_include(root, file, (*it)[1].str());
        if (!found.empty()) collect_sources(root, found, seen, all);
    }
}

bool read_cached(const std::filesystem::path& file, std::vector<uint32_t>& spirv)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    in.seekg(0, std::ios::end);
    const auto size = static_cast<size_t>(in.tellg());
    if (size == 0 || size % 4 != 0) return false;
    spirv.resize(size / 4);
    in.seekg(0);
    in.read(reinterpret_cast<char*>(spirv.data()), static_cast<std::streamsize>(size));
    return in.good() && spirv[0] == 0x07230203u;
}

std::string preamble_of(const std::vector<std::string>& defines)
{
    std::string preamble = "#extension GL_GOOGLE_include_directive : require\n";
    for (const std::string& d : defines) {
        const size_t eq = d.find('=');
        preamble += "#define " + (eq == std::string::npos ? d : d.substr(0, eq) + " " + d.substr(eq + 1)) + "\n";
    }
    return preamble;
}

// A parsed and linked shader; `program` refers to `shader`, so both live here.
struct LinkedShader {
    explicit LinkedShader(EShLanguage language) : stage(language), shader(language) {}
    EShLanguage stage;
    glslang::TShader shader;
    glslang::TProgram program;
};

void link_source(LinkedShader& linked, const std::filesystem::path& file, const std::string& source,
                 const std::string& preamble)
{
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });

    const char* text = source.c_str();
    const std::string fileName = file.string();
    const char* name = fileName.c_str();
    glslang::TShader& shader = linked.shader;
    shader.setStringsWithLengthsAndNames(&text, nullptr, &name, 1);
    shader.setPreamble(preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, linked.stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    Includer includer(shader_directory());
    const EShMessages messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader.parse(GetDefaultResources(), 460, false, messages, includer))
        throw ShaderError(std::string(shader.getInfoLog()) + "(compiling " + fileName + ")");
    linked.program.addShader(&shader);
    if (!linked.program.link(messages))
        throw ShaderError(std::string(linked.program.getInfoLog()) + "(linking " + fileName + ")");
}

std::vector<uint32_t> compile_source(const std::filesystem::path& file, const std::string& source,
                                     const std::string& preamble, EShLanguage stage)
{
    LinkedShader linked(stage);
    link_source(linked, file, source, preamble);
    std::vector<uint32_t> spirv;
    glslang::SpvOptions options;
    options.generateDebugInfo = false;
    glslang::GlslangToSpv(*linked.program.getIntermediate(stage), spirv, &options);
    return spirv;
}

}  // namespace

namespace {

// A folder named by the user (--shader-dir, MEDUSA_GLSL_DIR): used as given, once it exists.
std::filesystem::path named_shader_directory(const std::filesystem::path& dir, const std::string& origin)
{
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw ShaderError("shader folder " + dir.string() + " (from " + origin + ") does not exist");
    return dir;
}

}  // namespace

std::filesystem::path shader_directory()
{
    if (!shader_directory_override().empty())
        return named_shader_directory(shader_directory_override(), "--shader-dir");
    const char* env = std::getenv("MEDUSA_GLSL_DIR");
    if (env && *env) return named_shader_directory(env, "MEDUSA_GLSL_DIR");
    std::string looked;
    std::error_code ec;
    for (const DataDirCandidate& c : data_dir_candidates("glsl")) {
        if (std::filesystem::is_regular_file(c.dir / "shared_types.h", ec)) return c.dir;
        looked += "\n  " + c.dir.string() + " (" + c.origin + ")";
    }
    throw ShaderError("no shader folder found (a glsl/ folder holding shared_types.h); looked in:" + looked +
                      "\npass --shader-dir DIR or set MEDUSA_GLSL_DIR");
}

std::vector<uint32_t> compile_glsl(const std::string& name, const std::vector<std::string>& defines)
{
    const std::filesystem::path dir = shader_directory();
    const std::filesystem::path file = dir / name;
    const EShLanguage stage = stage_of(name);
    const std::string source = read_text(file);
    const std::string preamble = preamble_of(defines);

    std::set<std::string> seen;
    std::string all = preamble;
    collect_sources(dir, file, seen, all);
    const std::filesystem::path cacheDir = shader_cache_directory();
    std::filesystem::path cached;
    if (!cacheDir.empty()) {
        cached = cacheDir / (cache_key(all) + ".spv");
        std::vector<uint32_t> spirv;
        if (read_cached(cached, spirv)) return spirv;
    }
    std::vector<uint32_t> spirv = compile_source(file, source, preamble, stage);
    if (!cached.empty()) write_cache_file(cached, spirv.data(), spirv.size() * sizeof(uint32_t));
    return spirv;
}

std::filesystem::path shader_cache_directory()
{
    if (const char* dir = std::getenv("MEDUSA_SHADER_CACHE")) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME")) return std::filesystem::path(xdg) / "medusa" / "spirv";
    if (const char* home = std::getenv("HOME")) return std::filesystem::path(home) / ".cache" / "medusa" / "spirv";
    return {};
}

ShaderModuleHandle load_shader(Context& context, const std::string& name, const std::vector<std::string>& defines)
{
    const std::vector<uint32_t> spirv = compile_glsl(name, defines);
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = spirv.size() * sizeof(uint32_t);
    info.pCode = spirv.data();
    VkShaderModule module;
    VK_CHECK(vkCreateShaderModule(context.device(), &info, nullptr, &module));
    return ShaderModuleHandle(context.device(), module);
}

}  // namespace medusa

namespace medusa {

std::vector<BlockLayout> reflect_blocks(const std::string& name, const std::vector<std::string>& defines)
{
    const std::filesystem::path file = shader_directory() / name;
    LinkedShader linked(stage_of(name));
    link_source(linked, file, read_text(file), preamble_of(defines));
    linked.program.buildReflection(EShReflectionAllBlockVariables);
    std::vector<BlockLayout> blocks;
    for (int b = 0; b < linked.program.getNumUniformBlocks(); ++b) {
        const glslang::TObjectReflection& block = linked.program.getUniformBlock(b);
        blocks.push_back({block.name, block.size, {}});
    }
    for (int u = 0; u < linked.program.getNumUniformVariables(); ++u) {
        const glslang::TObjectReflection& member = linked.program.getUniform(u);
        if (member.index >= 0 && member.index < int(blocks.size()))
            blocks[size_t(member.index)].members.push_back({member.name, member.offset});
    }
    return blocks;
}

}  // namespace medusa
