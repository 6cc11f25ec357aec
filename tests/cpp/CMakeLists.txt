# GoogleTest suite, mirroring the C++ modules: tests/cpp/<module>/test_*.cpp.
# Test data live in tests/data (copies with provenance); the path is passed as a definition.
find_package(GTest REQUIRED)
file(GLOB_RECURSE ROTORCRAFT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
add_executable(rotorcraft_tests ${ROTORCRAFT_TEST_SOURCES})
target_link_libraries(rotorcraft_tests PRIVATE rotorcraft::core GTest::gtest_main rotorcraft_flags)
target_compile_definitions(rotorcraft_tests PRIVATE
  ROTORCRAFT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
include(GoogleTest)
gtest_discover_tests(rotorcraft_tests DISCOVERY_TIMEOUT 60)

# The layering check (scripts/check_layers.py, also run first by scripts/test.sh): no include
# points up a layer.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME check_layers
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
            --root ${PROJECT_SOURCE_DIR})
endif()
