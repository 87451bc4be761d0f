cmake_minimum_required(VERSION 3.22)
project(medusa VERSION 0.1.0 LANGUAGES CXX)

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
find_package(ZLIB REQUIRED)      # the PNG writer (engine/png_writer.h)

# ASan + UBSan for the CI's sanitizer run (.ci/run, docs/engine.md). vptr is off: Debian's glslang
# is built without RTTI. Any UBSan finding aborts, so a test cannot pass over one.
option(MEDUSA_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MEDUSA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

set(MEDUSA_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)

# engine/: Vulkan, memory, the frame graph, scenes, the technique interface. It knows no technique.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp)
add_library(medusa_engine STATIC ${ENGINE_SOURCES})
target_include_directories(medusa_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/engine)
target_compile_options(medusa_engine PRIVATE ${MEDUSA_WARNINGS})
target_compile_definitions(medusa_engine PUBLIC
  MEDUSA_GLSL_DIR="${CMAKE_SOURCE_DIR}/glsl"
  MEDUSA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  MEDUSA_BINARY_DIR="${CMAKE_BINARY_DIR}"
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(medusa_engine PUBLIC
  Vulkan::Vulkan glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  glm::glm TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json ZLIB::ZLIB Threads::Threads ${CMAKE_DL_LIBS})

# engine/codec/: OpenImageIO's code, a module the engine loads when it first reads or writes an
# image (engine/image_io.h): OpenImageIO's 260 shared libraries then cost nothing at start-up.
# It uses only the engine's headers. Built next to the executable; installed in lib/medusa/.
add_library(medusa_image_codec MODULE engine/codec/image_codec_oiio.cpp)
set_target_properties(medusa_image_codec PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(medusa_image_codec PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/engine)
target_compile_options(medusa_image_codec PRIVATE ${MEDUSA_WARNINGS})
target_compile_definitions(medusa_image_codec PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS
                                                      GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(medusa_image_codec PRIVATE PkgConfig::OIIO glm::glm nlohmann_json::nlohmann_json)
add_dependencies(medusa_engine medusa_image_codec)
install(TARGETS medusa_image_codec LIBRARY DESTINATION lib/medusa)

# passes/: the techniques, one folder each, and their registry.
file(GLOB_RECURSE PASS_SOURCES CONFIGURE_DEPENDS passes/*.cpp)
add_library(medusa_passes STATIC ${PASS_SOURCES})
target_compile_options(medusa_passes PRIVATE ${MEDUSA_WARNINGS})
target_link_libraries(medusa_passes PUBLIC medusa_engine)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(medusa ${APP_SOURCES})
target_compile_options(medusa PRIVATE ${MEDUSA_WARNINGS})
target_link_libraries(medusa PRIVATE medusa_passes CLI11::CLI11 glfw PkgConfig::IMGUI)
add_custom_target(medusa_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${CMAKE_BINARY_DIR}/generated/medusa_revision.h -P ${CMAKE_SOURCE_DIR}/app/revision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/medusa_revision.h)
add_dependencies(medusa medusa_revision)
target_include_directories(medusa PRIVATE ${CMAKE_BINARY_DIR}/generated)

# Run-time data: the build tree sees the shaders as glsl/ next to the executable (a link, so that
# edits show at once); an install puts them in share/medusa/ (docs/engine.md, "Install and shader
# lookup").
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/glsl ${CMAKE_BINARY_DIR}/glsl SYMBOLIC)
install(TARGETS medusa RUNTIME DESTINATION bin)
install(DIRECTORY glsl scenes DESTINATION share/medusa USE_SOURCE_PERMISSIONS)

enable_testing()
add_subdirectory(tests)
