# CPU unit tests: one doctest binary from every file in tests/unit/.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${UNIT_TEST_SOURCES})
target_compile_options(unit_tests PRIVATE ${MEDUSA_WARNINGS})
target_link_libraries(unit_tests PRIVATE medusa_core doctest::doctest)
target_compile_definitions(unit_tests PRIVATE
  MEDUSA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MEDUSA_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
add_test(NAME unit_tests COMMAND unit_tests)
set_tests_properties(unit_tests PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg")
