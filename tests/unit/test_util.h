// Helpers of the unit tests: a scratch directory and the text of an InputError.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "engine/scene.h"

#include <unistd.h>

namespace medusa::test {

// A fresh, empty directory for one test, removed at the end of it.
struct TempDir {
    std::filesystem::path path;
    explicit TempDir(const std::string& name)
        : path(std::filesystem::temp_directory_path() / ("medusa-test-" + name + "-" + std::to_string(::getpid())))
    {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

// What `f` throws as an InputError, or a text saying it threw none.
inline std::string message_of(const std::function<void()>& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError thrown)";
}

inline bool contains(const std::string& s, const std::string& part)
{
    return s.find(part) != std::string::npos;
}

}  // namespace medusa::test
