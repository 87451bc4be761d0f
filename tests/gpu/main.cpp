// GPU tests on the real driver (lavapipe here), with validation and synchronization validation.
// Any validation message fails the run even if no test checked it.
#define DOCTEST_CONFIG_IMPLEMENT
#include <cstdio>
#include <cstdlib>

#include <doctest/doctest.h>

#include "engine/context.h"

int main(int argc, char** argv)
{
    doctest::Context context(argc, argv);
    const int result = context.run();
    if (context.shouldExit()) return result;
    const uint32_t messages = medusa::Context::validation_messages();
    if (messages != 0 && !std::getenv("MEDUSA_EXPECT_VALIDATION")) {
        std::fprintf(stderr, "gpu_tests: %u validation message(s) were reported\n", messages);
        return result == 0 ? 3 : result;
    }
    return result;
}
