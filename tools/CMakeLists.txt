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

# `cmake --install`: the executable and the vertex-type tables it reads by default, found
# relative to the installed binary (PREFIX/share/hexable/vertex_types; tools/conventions.cpp).
install(TARGETS hexable RUNTIME DESTINATION bin)
install(FILES ${HEXABLE_DATA_DIR}/vertex_types/interior.json ${HEXABLE_DATA_DIR}/vertex_types/boundary.json
        DESTINATION share/hexable/vertex_types)
add_test(NAME cli.install
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/install-test
                 -DMESH=${HEXABLE_DATA_DIR}/meshes/valence5_edge.ovm -P ${CMAKE_SOURCE_DIR}/tests/cli/install_test.cmake)
