#include "pipeline_cache.h"

#include <cstdio>
#include <fstream>
#include <iterator>

#include "cache_file.h"
#include "vk_check.h"

namespace medusa {

namespace {

std::vector<char> read_file(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) return {};
    return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

PipelineCache::PipelineCache(VkDevice device, std::filesystem::path file) : device_(device), file_(std::move(file))
{
    if (!file_.empty()) loaded_ = read_file(file_);
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = loaded_.size();
    info.pInitialData = loaded_.empty() ? nullptr : loaded_.data();
    if (vkCreatePipelineCache(device_, &info, nullptr, &cache_) != VK_SUCCESS) {
        loaded_.clear();  // a file the driver rejects outright: start empty
        info.initialDataSize = 0;
        info.pInitialData = nullptr;
        VK_CHECK(vkCreatePipelineCache(device_, &info, nullptr, &cache_));
    }
}

PipelineCache::~PipelineCache()
{
    save();
    vkDestroyPipelineCache(device_, cache_, nullptr);
}

void PipelineCache::save()
{
    if (file_.empty()) return;
    size_t size = 0;
    if (vkGetPipelineCacheData(device_, cache_, &size, nullptr) != VK_SUCCESS || size == 0) return;
    std::vector<char> data(size);
    if (vkGetPipelineCacheData(device_, cache_, &size, data.data()) != VK_SUCCESS) return;
    data.resize(size);
    if (data == loaded_) return;
    write_cache_file(file_, data.data(), data.size());
    loaded_ = std::move(data);
}

std::filesystem::path PipelineCache::file_for(const std::filesystem::path& directory,
                                              const VkPhysicalDeviceProperties& properties)
{
    if (directory.empty()) return {};
    std::string uuid;
    for (uint8_t byte : properties.pipelineCacheUUID) {
        char hex[3];
        std::snprintf(hex, sizeof hex, "%02x", byte);
        uuid += hex;
    }
    return directory / ("pipelines-" + uuid + ".bin");
}

}  // namespace medusa
