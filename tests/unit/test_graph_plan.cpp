// The scheduler's decisions on the CPU: barrier derivation and transient aliasing.
#include <doctest/doctest.h>

#include "engine/graph_plan.h"

using namespace medusa;

TEST_CASE("barriers: write then sample gives a layout transition and a memory dependency")
{
    ImageState s;
    auto first = transition(s, access_for(Use::ColorAttachment), true);
    REQUIRE(first);
    CHECK(first->oldLayout == VK_IMAGE_LAYOUT_UNDEFINED);
    CHECK(first->newLayout == VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);

    auto read = transition(s, access_for(Use::SampledFragment), false);
    REQUIRE(read);
    CHECK(read->srcStages == VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT);
    CHECK(read->srcAccess == VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    CHECK(read->dstStages == VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
    CHECK(read->dstAccess == VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    CHECK(read->oldLayout == VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    CHECK(read->newLayout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

TEST_CASE("barriers: a second read in the same stage needs none; a read in a new stage does")
{
    ImageState s;
    transition(s, access_for(Use::StorageWrite), true);
    transition(s, access_for(Use::SampledFragment), false);
    CHECK_FALSE(transition(s, access_for(Use::SampledFragment), false));
    auto compute = transition(s, access_for(Use::SampledCompute), false);
    REQUIRE(compute);
    CHECK((compute->srcStages & VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT) != 0);  // the original write
    CHECK(compute->dstStages == VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    CHECK(compute->oldLayout == compute->newLayout);
}

TEST_CASE("barriers: write after read waits for the readers (WAR) and the earlier write (WAW)")
{
    ImageState s;
    transition(s, access_for(Use::ColorAttachment), true);
    transition(s, access_for(Use::SampledFragment), false);
    auto write = transition(s, access_for(Use::ColorAttachment, true), false);
    REQUIRE(write);
    CHECK((write->srcStages & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT) != 0);
    CHECK((write->srcStages & VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT) != 0);
    CHECK(write->dstAccess == (VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT));
}

TEST_CASE("barriers: write after write in one layout still gets a barrier")
{
    ImageState s;
    transition(s, access_for(Use::ColorAttachment), true);
    auto again = transition(s, access_for(Use::ColorAttachment, true), false);
    REQUIRE(again);
    CHECK(again->srcAccess == VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
}

TEST_CASE("barriers: discarding a reused image waits for its previous users but drops contents")
{
    ImageState s;
    transition(s, access_for(Use::ColorAttachment), true);
    transition(s, access_for(Use::SampledFragment), false);
    auto reuse = transition(s, access_for(Use::ColorAttachment), true);
    REQUIRE(reuse);
    CHECK(reuse->oldLayout == VK_IMAGE_LAYOUT_UNDEFINED);
    CHECK((reuse->srcStages & VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT) != 0);
}

TEST_CASE("barriers: reads of an image never written on the device need none")
{
    ImageState s;
    s.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    CHECK_FALSE(transition(s, access_for(Use::SampledFragment), false));
}

TEST_CASE("aliasing: same shape and disjoint lifetimes share a slot; overlap or shape does not")
{
    std::vector<std::string> keys;
    const std::vector<int> slots =
        assign_slots({{"A", 0, 1}, {"A", 1, 2}, {"A", 2, 3}, {"B", 3, 4}, {"A", 4, 5}}, keys);
    CHECK(slots[0] != slots[1]);                            // overlap at pass 1
    CHECK(slots[0] == slots[2]);                            // 0 ended at pass 1, 2 starts at pass 2
    CHECK(slots[3] != slots[0]);                            // other shape
    CHECK((slots[4] == slots[0] || slots[4] == slots[1]));  // both are free by pass 4
    CHECK(keys.size() == 3);
}

TEST_CASE("aliasing: a blur ping-pong per surface reuses one set of targets for every surface")
{
    // Two surfaces, each: light -> temp -> blur (both live to the composite), in turn.
    std::vector<Lifetime> images;
    for (int surface = 0; surface < 2; ++surface) {
        const int base = surface * 4;
        images.push_back({"rgba16f-1024", base + 0, base + 1});  // irradiance
        images.push_back({"rgba16f-1024", base + 1, base + 2});  // temporary
        images.push_back({"rgba16f-1024", base + 2, base + 3});  // blurred
    }
    std::vector<std::string> keys;
    assign_slots(images, keys);
    CHECK(keys.size() == 2);  // ping-pong: two physical targets serve everything
}

TEST_CASE("barriers: a storage write then a storage read in the same stage and layout gets a barrier")
{
    ImageState s;
    transition(s, access_for(Use::StorageWrite), true);
    auto read = transition(s, access_for(Use::StorageRead), false);
    REQUIRE(read);
    CHECK(read->srcAccess == (VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT));
    CHECK(read->dstAccess == VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    CHECK(read->oldLayout == VK_IMAGE_LAYOUT_GENERAL);
    CHECK(read->newLayout == VK_IMAGE_LAYOUT_GENERAL);
    CHECK_FALSE(transition(s, access_for(Use::StorageRead), false));  // now visible
}

TEST_CASE("graph plan: a buffer's first write needs no barrier, but the read after it does")
{
    ImageState state;
    CHECK_FALSE(transition(state, access_for(BufferUsage::StorageWrite), false).has_value());
    const std::optional<Barrier> read = transition(state, access_for(BufferUsage::VertexInput), false);
    REQUIRE(read.has_value());
    CHECK(read->srcStages == VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    CHECK(read->srcAccess == VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    CHECK(read->dstStages == VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT);
    CHECK(read->oldLayout == read->newLayout);
    // The next frame's write waits for that read (write after read).
    const std::optional<Barrier> rewrite = transition(state, access_for(BufferUsage::StorageWrite), false);
    REQUIRE(rewrite.has_value());
    CHECK((rewrite->srcStages & VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT) != 0);
}
