#include "app.h"
namespace medusa::app {
int run_bench(const CommonOptions&, uint32_t, uint32_t, int, int, const std::string&) { throw InputError("bench: not built yet"); }
}
