# All unit and property tests, one executable; folders mirror core/.
file(GLOB_RECURSE HEXABLE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hexable_tests ${HEXABLE_TEST_SOURCES})
target_link_libraries(hexable_tests PRIVATE hexable_proofs GTest::gtest_main rapidcheck rapidcheck_gtest)
target_compile_definitions(hexable_tests PRIVATE
  HEXABLE_DATA_DIR="${HEXABLE_DATA_DIR}"
  HEXABLE_BINARY="$<TARGET_FILE:hexable>")
add_dependencies(hexable_tests hexable)
add_dependencies(ctest_targets hexable_tests)
gtest_discover_tests(hexable_tests DISCOVERY_TIMEOUT 60)

# `cmake --build build --target fresh_seeds`: property tests and sampling claims with new seeds.
add_custom_target(fresh_seeds
  COMMAND ${CMAKE_COMMAND} -E env HEXABLE_BUILD_DIR=${CMAKE_BINARY_DIR}
          ${CMAKE_SOURCE_DIR}/scripts/fresh-seeds.sh --no-build
  DEPENDS hexable hexable_tests USES_TERMINAL)

# A clone stands alone: nothing ctest, `hexable verify`, CI or the README's commands run reads a
# path outside it (scripts/check_self_contained.py; .ci/run also runs the tests in a copy with
# nothing beside it).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME clone.self_contained
         COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/scripts/check_self_contained.py ${CMAKE_SOURCE_DIR})
