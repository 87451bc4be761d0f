// Textures authored for a bottom-left UV origin: "flipY" in a scene turns them into this renderer's
// top-left convention, colour and normal maps alike; and the scanned head, so textured, has its
// lips between its nose and its chin (an upside-down mapping puts them on the chin and neck).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <doctest/doctest.h>

#include "engine/image_io.h"
#include "engine/scene.h"
#include "passes/bump/bump_sets.h"
#include "passes/registry.h"
#include "../head_asset.h"

using namespace medusa;

namespace {

ImageData height_field(int size)
{
    ImageData image;
    image.name = "height";
    image.width = image.height = size;
    image.channels = 1;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            image.pixels.push_back(0.3f * float(y) / size + 0.1f * std::sin(6.2831853f * 2.0f * float(x) / size));
    return image;
}

// The tangent-space normal map an artist's baker writes for `height` stored for a bottom-left
// origin: row 0 is the top of the picture, v (upwards) = 1 - (row + 0.5) / size, and the green
// channel is the component along +v. Slopes are forward differences along +u and +v, as the
// engine's baker takes them. Encoded as glTF decodes it: n = 2 c - 1.
ImageData normal_map_bottom_left(const ImageData& height, float k)
{
    const int n = height.width;
    auto at = [&](int x, int y) { return height.pixels[size_t((y + n) % n) * n + size_t((x + n) % n)]; };
    ImageData out;
    out.width = out.height = n;
    out.channels = 3;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float du = (at(x + 1, y) - at(x, y)) * float(n);
            const float dv = (at(x, y - 1) - at(x, y)) * float(n);  // row - 1 is higher v
            const glm::vec3 normal = glm::normalize(glm::vec3(-k * du, -k * dv, 1.0f));
            for (int c = 0; c < 3; ++c) out.pixels.push_back(0.5f + 0.5f * normal[c]);
        }
    return out;
}

}  // namespace

TEST_CASE("flipY: a flipped bottom-left normal map equals the top-left map of the flipped heights")
{
    constexpr int kSize = 64;
    constexpr float kSlope = 0.02f;
    const ImageData height = height_field(kSize);
    // The engine's baker (glTF frame: T along +u, B along -v), checked on the GPU by the bump
    // tests, applied to the heights as this renderer samples them: slopes per UV unit.
    const ImageData expected = slope_map_from_height(flipped_vertically(height, false), kSlope);
    auto slopes_of = [](const ImageData& normalMap, int i) {
        const glm::vec3 n = glm::vec3(normalMap.pixels[size_t(i) * 3], normalMap.pixels[size_t(i) * 3 + 1],
                                      normalMap.pixels[size_t(i) * 3 + 2]) *
                                2.0f -
                            1.0f;
        return glm::vec2(n.x, n.y) / n.z;
    };
    const ImageData got = flipped_vertically(normal_map_bottom_left(height, kSlope), true);
    const ImageData wrong = flipped_vertically(normal_map_bottom_left(height, kSlope), false);
    double worst = 0.0, wrongest = 0.0, largest = 0.0;
    for (int i = 0; i < kSize * kSize; ++i) {
        const glm::vec2 e(expected.pixels[size_t(i) * 2], expected.pixels[size_t(i) * 2 + 1]);
        worst = std::max(worst, double(glm::length(slopes_of(got, i) - e)));
        wrongest = std::max(wrongest, double(glm::length(slopes_of(wrong, i) - e)));
        largest = std::max(largest, double(glm::length(e)));
    }
    MESSAGE("largest slope difference " << worst << " (slopes up to " << largest << "), without the green negation "
                                        << wrongest);
    CHECK(worst < 1e-3 * largest);
    CHECK(wrongest > 0.5 * largest);  // the slopes along v would point the other way
}

namespace {

// The centroid (in UV) of the reddest texels: chromaticity (r - g) / (r + g + b) measures 0.50 on
// this map's lips, 0.31 on the ears, 0.22 on the cheeks and below 0.2 on the rest of the skin.
glm::vec2 reddest_uv(const ImageData& albedo)
{
    std::vector<float> chroma;
    for (size_t i = 0; i < size_t(albedo.width) * albedo.height; ++i) {
        const float* p = &albedo.pixels[i * size_t(albedo.channels)];
        chroma.push_back((p[0] - p[1]) / std::max(p[0] + p[1] + p[2], 1e-4f));
    }
    std::vector<float> sorted = chroma;
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 500), sorted.end(), std::greater<>());
    const float threshold = sorted[sorted.size() / 500];  // the reddest 0.2%
    glm::dvec2 sum(0.0);
    double count = 0.0;
    for (int y = 0; y < albedo.height; ++y)
        for (int x = 0; x < albedo.width; ++x)
            if (chroma[size_t(y) * albedo.width + x] >= threshold) {
                sum += glm::dvec2((x + 0.5) / albedo.width, (y + 0.5) / albedo.height);
                count += 1.0;
            }
    return glm::vec2(sum / count);
}

// The front-most height (max z) of the vertices near the middle line (|x| small) in a slab of y.
float front_at(const std::vector<Vertex>& vertices, float y, float slab, float halfWidth)
{
    float front = -1e30f;
    for (const Vertex& v : vertices)
        if (std::abs(v.position.y - y) < 0.5f * slab && std::abs(v.position.x) < halfWidth)
            front = std::max(front, v.position.z);
    return front;
}

}  // namespace

TEST_CASE("flipY: the scanned head's lips land between its nose tip and its chin")
{
    const std::filesystem::path scene = std::filesystem::path(MEDUSA_SOURCE_DIR) / "scenes/lee-perry-smith.json";
    if (lee_perry_smith_glb().empty()) {
        MESSAGE(lee_perry_smith_absent());
        return;
    }
    const Scene s = load_scene(scene, scene_schema(technique_registry()));
    REQUIRE(s.objects.size() == 1);
    const Object& head = s.objects[0];
    const std::vector<Vertex>& vertices = head.mesh->vertices;
    const float headHeight = head.mesh->boundsMax.y - head.mesh->boundsMin.y;
    // The face looks along +z: the nose tip is the front-most vertex. Below it the front of the
    // face runs down over the lips to the chin; the chin ends where the front falls back by a
    // tenth of the head's height (under the jaw, towards the neck).
    const Vertex& nose = *std::max_element(
        vertices.begin(), vertices.end(), [](const Vertex& a, const Vertex& b) { return a.position.z < b.position.z; });
    const float slab = 0.02f * headHeight, halfWidth = 0.03f * headHeight;
    float chin = nose.position.y;
    while (front_at(vertices, chin, slab, halfWidth) > nose.position.z - 0.1f * headHeight) chin -= slab;
    // The vertex whose UV is nearest the reddest texels' centroid.
    const glm::vec2 lipsUV = reddest_uv(*head.material.baseColorTexture);
    const Vertex& lips = *std::min_element(vertices.begin(), vertices.end(), [&](const Vertex& a, const Vertex& b) {
        return glm::length(a.uv - lipsUV) < glm::length(b.uv - lipsUV);
    });
    MESSAGE("nose tip y " << nose.position.y << ", chin y " << chin << "; the reddest texels at uv (" << lipsUV.x
                          << ", " << lipsUV.y << ") land at (" << lips.position.x << ", " << lips.position.y << ", "
                          << lips.position.z << ")");
    // The mouth lies in the upper half between the nose tip and the bottom of the chin, on the
    // middle of the face, at its front. An upside-down map puts the reddest texels on the chin.
    CHECK(lips.position.y < nose.position.y);
    CHECK(lips.position.y > 0.5f * (nose.position.y + chin));
    CHECK(std::abs(lips.position.x - nose.position.x) < 0.05f * headHeight);
    CHECK(lips.position.z > nose.position.z - 0.1f * headHeight);
}
