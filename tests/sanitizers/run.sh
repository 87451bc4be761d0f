#!/usr/bin/env bash
# The sanitizer run CI does after the normal one: medusa and its tests built with ASan + UBSan
# (MEDUSA_SANITIZE, into build-asan/), then the unit tests, the GPU tests and the bad-input corpus
# run under them. Any UBSan finding aborts (-fno-sanitize-recover); ASan also checks stack use
# after return. LeakSanitizer's reports from libraries this project does not own are suppressed
# by lsan.supp, by library name. The Vulkan loader unloads the driver and the validation layer at
# vkDestroyInstance, after which their frames have no name to match; preloading them (behind the
# ASan runtime, which must come first) keeps them mapped. Only the instrumented programs get the
# preload: ctest, python and the shell would otherwise report leaks of their own.
# intercept_tls_get_addr=0: with it on, LeakSanitizer's stop-the-world tracer can crash at exit
# ("Tracer caught signal 11") while reading the dynamic TLS of the dlopen'ed modules (the image
# codec, the driver's LLVM); a CI run failed that way after every test had passed. Off, pointers
# held only in dynamic TLS are not roots; no report from this project has needed them.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMEDUSA_SANITIZE=ON
cmake --build build-asan

export ASAN_OPTIONS=detect_stack_use_after_return=1:strict_string_checks=1:intercept_tls_get_addr=0
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1
export XDG_RUNTIME_DIR=$PWD/build-asan/xdg MEDUSA_SHADER_CACHE=$PWD/build-asan/spirv-cache
mkdir -p -m 700 "$XDG_RUNTIME_DIR"
libdir=$(dirname "$(ldconfig -p | awk '/libvulkan_lvp\.so/ {print $NF; exit}')")
preload="$(gcc -print-file-name=libasan.so) $libdir/libvulkan_lvp.so $libdir/libVkLayer_khronos_validation.so"

step() { echo "== sanitizers: $*"; }
step unit_tests
env LD_PRELOAD="$preload" build-asan/tests/unit_tests
step gpu_tests
env LD_PRELOAD="$preload" build-asan/tests/gpu_tests
step bad_input_corpus
MEDUSA_PRELOAD="$preload" python3 tests/corpus/run_corpus.py build-asan/medusa
echo "== sanitizers: all clean"
