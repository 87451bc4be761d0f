#include "app.h"
namespace medusa::app {
int run_demo(const CommonOptions&, int, const std::string&) { throw InputError("demo: not built yet"); }
}
