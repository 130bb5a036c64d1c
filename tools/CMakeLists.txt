file(GLOB HEXABLE_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hexable ${HEXABLE_TOOL_SOURCES})
target_link_libraries(hexable PRIVATE hexable_proofs CLI11::CLI11)
target_compile_definitions(hexable PRIVATE
  HEXABLE_DATA_DIR="${HEXABLE_DATA_DIR}" HEXABLE_VERSION="${PROJECT_VERSION}")
# The executable sits at the top of the build folder: build/hexable.
set_target_properties(hexable PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(ctest_targets hexable)

add_test(NAME cli.help COMMAND hexable --help)
add_test(NAME cli.group_json COMMAND hexable group --json)
