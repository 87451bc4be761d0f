# CPU unit tests: one doctest binary from every file in tests/unit/.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${UNIT_TEST_SOURCES})
target_compile_options(unit_tests PRIVATE ${MEDUSA_WARNINGS})
target_link_libraries(unit_tests PRIVATE medusa_passes doctest::doctest)
target_compile_definitions(unit_tests PRIVATE
  MEDUSA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MEDUSA_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
add_test(NAME unit_tests COMMAND unit_tests)
set_tests_properties(unit_tests PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg")

# GPU tests: one doctest binary from tests/gpu/, run on the Vulkan device with validation.
file(GLOB GPU_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp)
add_executable(gpu_tests ${GPU_TEST_SOURCES})
target_compile_options(gpu_tests PRIVATE ${MEDUSA_WARNINGS})
target_link_libraries(gpu_tests PRIVATE medusa_passes doctest::doctest)
target_compile_definitions(gpu_tests PRIVATE
  MEDUSA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MEDUSA_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
add_test(NAME gpu_tests COMMAND gpu_tests)
set_tests_properties(gpu_tests PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg")

# A private XDG_RUNTIME_DIR: without one every Vulkan program prints an error line.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg)
file(CHMOD ${CMAKE_BINARY_DIR}/xdg DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# Proof that synchronization validation sees a missing barrier between render passes.
add_executable(validation_catch ${CMAKE_CURRENT_SOURCE_DIR}/validation/test_missing_barrier.cpp)
target_link_libraries(validation_catch PRIVATE medusa_passes doctest::doctest)
add_test(NAME validation_catches_missing_barrier COMMAND validation_catch)
set_tests_properties(validation_catches_missing_barrier PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg")

# Whole-program tests: the entry points, golden frames and bad input, driven by tests/cli/*.sh.
# Images are compared with OpenImageIO's idiff and oiiotool (openimageio-tools; tests/cli/lib.bash).
set(CLI_TEST_ENV
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg"
  "MEDUSA=$<TARGET_FILE:medusa>"
  "MEDUSA_BUILD=${CMAKE_BINARY_DIR}"
  "MEDUSA_SOURCE=${CMAKE_SOURCE_DIR}"
  "MEDUSA_SHARED=${CMAKE_SOURCE_DIR}/../shared"
  "MEDUSA_SHADER_CACHE=${CMAKE_BINARY_DIR}/spirv-cache")
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script})
  set_tests_properties(cli_${name} PROPERTIES ENVIRONMENT "${CLI_TEST_ENV}" SKIP_RETURN_CODE 77)
endforeach()

# The bad-input corpus (tests/corpus): inputs made by code, each asserting its exit code, its
# message and that nothing was left behind.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bad_input_corpus
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.py $<TARGET_FILE:medusa>)
set_tests_properties(bad_input_corpus PROPERTIES ENVIRONMENT "${CLI_TEST_ENV}")
