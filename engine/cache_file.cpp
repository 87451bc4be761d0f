#include "cache_file.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

namespace medusa {

std::string cache_key(const std::string& text)
{
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    char key[17];
    std::snprintf(key, sizeof key, "%016llx", static_cast<unsigned long long>(h));
    return key;
}

std::string write_whole_file(const std::filesystem::path& file, const void* data, size_t size)
{
    std::error_code ec;
    const std::filesystem::path temp = file.string() + ".tmp" + std::to_string(std::random_device{}());
    {
        std::ofstream out(temp, std::ios::binary);
        if (!out) return "cannot create " + temp.string();
        out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
        out.close();
        if (!out) {
            std::filesystem::remove(temp, ec);
            return "writing " + temp.string() + " failed";
        }
    }
    std::filesystem::rename(temp, file, ec);
    if (!ec) return {};
    const std::string why = "rename from " + temp.string() + " failed: " + ec.message();
    std::filesystem::remove(temp, ec);
    return why;
}

void write_cache_file(const std::filesystem::path& file, const void* data, size_t size)
{
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (!ec) write_whole_file(file, data, size);
}

}  // namespace medusa
