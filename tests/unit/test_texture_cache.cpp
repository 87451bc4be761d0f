// The procedural texture cache (engine/texture_cache.h): a cached texture has the generator's
// pixels, is read back from disk, survives a damaged file, and never hides a bad parameter.
#include <doctest/doctest.h>

#include "test_util.h"

#include <cstdlib>
#include <fstream>

#include "procedural.h"
#include "texture_cache.h"

using namespace medusa;
using namespace medusa::test;
using nlohmann::json;

namespace {

// Points the cache (MEDUSA_SHADER_CACHE) at a fresh folder for the test's lifetime.
struct CacheFolder {
    TempDir dir{"texture-cache"};
    std::string previous;
    bool hadPrevious = false;
    CacheFolder()
    {
        if (const char* p = std::getenv("MEDUSA_SHADER_CACHE")) {
            previous = p;
            hadPrevious = true;
        }
        setenv("MEDUSA_SHADER_CACHE", dir.path.c_str(), 1);
    }
    ~CacheFolder()
    {
        if (hadPrevious)
            setenv("MEDUSA_SHADER_CACHE", previous.c_str(), 1);
        else
            unsetenv("MEDUSA_SHADER_CACHE");
    }
};

const json kChecker = {{"size", 16}, {"squares", 4}};

}  // namespace

TEST_CASE("texture cache: a cached texture has the generator's pixels and is read back from the file")
{
    CacheFolder cache;
    const std::filesystem::path file = texture_cache_file("checker", kChecker);
    REQUIRE(file.string().rfind(cache.dir.path.string(), 0) == 0);
    CHECK_FALSE(std::filesystem::exists(file));

    const auto generated = generate_texture("checker", kChecker, "test");
    const auto first = cached_texture("checker", kChecker, "test");
    CHECK(std::filesystem::exists(file));
    CHECK(first->pixels == generated->pixels);
    CHECK(first->width == 16);

    // The second call reads the file: pixels written into it come back.
    const std::uintmax_t size = std::filesystem::file_size(file);
    {
        std::fstream f(file, std::ios::binary | std::ios::in | std::ios::out);
        f.seekp(static_cast<std::streamoff>(size - sizeof(float)));
        const float marker = 0.125f;
        f.write(reinterpret_cast<const char*>(&marker), sizeof marker);
    }
    const auto second = cached_texture("checker", kChecker, "test");
    CHECK(second->pixels.back() == 0.125f);
    CHECK(second->channels == generated->channels);
    CHECK(second->height == generated->height);
}

TEST_CASE("texture cache: a damaged file is generated again; other parameters get another file")
{
    CacheFolder cache;
    const auto generated = generate_texture("checker", kChecker, "test");
    cached_texture("checker", kChecker, "test");
    const std::filesystem::path file = texture_cache_file("checker", kChecker);
    const std::uintmax_t size = std::filesystem::file_size(file);
    std::filesystem::resize_file(file, size / 2);
    CHECK(cached_texture("checker", kChecker, "test")->pixels == generated->pixels);
    CHECK(std::filesystem::file_size(file) == size);  // written whole again

    {
        std::ofstream(file, std::ios::binary) << "not a texture";
    }
    CHECK(cached_texture("checker", kChecker, "test")->pixels == generated->pixels);

    CHECK(texture_cache_file("checker", {{"size", 32}, {"squares", 4}}) != file);
    CHECK(texture_cache_file("pores", kChecker) != file);
}

TEST_CASE("texture cache: writing a texture removes its file from another build, and only that")
{
    CacheFolder cache;
    const std::filesystem::path file = texture_cache_file("checker", kChecker);
    const std::string name = file.filename().string();
    const std::filesystem::path folder = file.parent_path();
    std::filesystem::create_directories(folder);
    // Same generator and parameters, another build's key: "<generator>-<params key>-<build key>.tex".
    const std::filesystem::path older = folder / (name.substr(0, name.rfind('-') + 1) + "0000000000000000.tex");
    const std::filesystem::path other = texture_cache_file("checker", {{"size", 8}});
    for (const auto& f : {older, other}) std::ofstream(f, std::ios::binary) << "old";
    cached_texture("checker", kChecker, "test");
    CHECK(std::filesystem::exists(file));
    CHECK_FALSE(std::filesystem::exists(older));
    CHECK(std::filesystem::exists(other));
}

TEST_CASE("texture cache: a bad parameter is an error, cached or not")
{
    CacheFolder cache;
    cached_texture("checker", kChecker, "test");
    json bad = kChecker;
    bad["bogus"] = 1;
    CHECK_THROWS_AS(cached_texture("checker", bad, "test"), InputError);
    CHECK_THROWS_AS(cached_texture("no-such-generator", kChecker, "test"), InputError);
    CHECK_FALSE(std::filesystem::exists(texture_cache_file("checker", bad)));
}
