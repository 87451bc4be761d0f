// Where the tests find the Lee Perry-Smith head scan, in the order scenes' "$ASSETS/" paths use:
// MEDUSA_ASSETS, the repository's assets/ (scenes/fetch-lee-perry-smith.sh puts it there), the
// shared checkout's ../shared/assets/. Empty when none has it: the tests that need it skip.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <vector>

inline std::filesystem::path lee_perry_smith_glb()
{
    std::vector<std::filesystem::path> folders;
    if (const char* env = std::getenv("MEDUSA_ASSETS"); env && *env) folders.push_back(env);
    folders.push_back(std::filesystem::path(MEDUSA_SOURCE_DIR) / "assets");
    folders.push_back(std::filesystem::path(MEDUSA_SHARED_DIR) / "assets");
    for (const std::filesystem::path& folder : folders) {
        const std::filesystem::path file = folder / "lee-perry-smith" / "LeePerrySmith.glb";
        if (std::filesystem::exists(file)) return file;
    }
    return {};
}

// The message of a skipped test: where the head was looked for.
inline const char* lee_perry_smith_absent()
{
    return "skipped: LeePerrySmith.glb is in neither assets/lee-perry-smith/ nor ../shared/assets/lee-perry-smith/ "
           "(scenes/fetch-lee-perry-smith.sh downloads it)";
}
