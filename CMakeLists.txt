cmake_minimum_required(VERSION 3.22)
project(medusa LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Vulkan REQUIRED)
find_package(Threads REQUIRED)   # before glslang: its exported targets need Threads::Threads
find_package(glslang REQUIRED)
find_package(glm REQUIRED)
find_package(glfw3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(doctest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# OpenImageIO through pkg-config: Debian's CMake export names tool binaries (iconvert, ...) that
# only openimageio-tools installs, and an /usr/include/opencv4 that does not exist.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

set(MEDUSA_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)

file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp)
file(GLOB PASS_SOURCES CONFIGURE_DEPENDS passes/*.cpp)

add_library(medusa_core STATIC ${ENGINE_SOURCES} ${PASS_SOURCES})
target_include_directories(medusa_core PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/engine)
target_compile_options(medusa_core PRIVATE ${MEDUSA_WARNINGS})
target_compile_definitions(medusa_core PUBLIC
  MEDUSA_GLSL_DIR="${CMAKE_SOURCE_DIR}/glsl"
  MEDUSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(medusa_core PUBLIC
  Vulkan::Vulkan glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  glm::glm glfw TinyGLTF::TinyGLTF PkgConfig::OIIO nlohmann_json::nlohmann_json
  PkgConfig::IMGUI Threads::Threads)

add_executable(medusa app/main.cpp app/headless.cpp app/render_cmd.cpp app/demo_cmd.cpp app/bench_cmd.cpp)
target_compile_options(medusa PRIVATE ${MEDUSA_WARNINGS})
target_link_libraries(medusa PRIVATE medusa_core CLI11::CLI11)

enable_testing()
add_subdirectory(tests)
