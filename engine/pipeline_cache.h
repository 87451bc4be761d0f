// The driver's pipeline cache, kept on disk between runs beside the SPIR-V cache
// (shader_cache_directory()), one file per device and driver build (its pipelineCacheUUID).
// Pipelines created with it skip the driver's compilation of shaders it has seen.
#pragma once

#include <filesystem>
#include <vector>

#include <vulkan/vulkan.h>

namespace medusa {

class PipelineCache {
public:
    // Loads `file` if it is there (the driver ignores data that is not its own); an empty path
    // keeps the cache in memory only.
    PipelineCache(VkDevice device, std::filesystem::path file);
    ~PipelineCache();  // save(), then destroys the cache
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;

    VkPipelineCache get() const { return cache_; }
    // Writes the cache's data to the file if it changed since loading (write then rename, so
    // that a reader never sees half a file). Failure to write is not an error: it is a cache.
    void save();

    // The file for a device: <directory>/pipelines-<pipelineCacheUUID>.bin.
    static std::filesystem::path file_for(const std::filesystem::path& directory,
                                          const VkPhysicalDeviceProperties& properties);

private:
    VkDevice device_;
    std::filesystem::path file_;
    VkPipelineCache cache_ = VK_NULL_HANDLE;
    std::vector<char> loaded_;
};

}  // namespace medusa
