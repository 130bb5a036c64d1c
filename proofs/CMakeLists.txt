# Claims: one file per claim in this folder, named after the claim. An OBJECT library keeps
# every claim's self-registration (a static initializer) in the final executables.
file(GLOB HEXABLE_CLAIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB HEXABLE_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)
add_library(hexable_proofs OBJECT ${HEXABLE_HARNESS_SOURCES} ${HEXABLE_CLAIM_SOURCES})
target_link_libraries(hexable_proofs PUBLIC hexable_cgal hexable_enumerate hexable_core)
target_compile_definitions(hexable_proofs PRIVATE
  HEXABLE_DATA_DIR="${HEXABLE_DATA_DIR}")

# Each claim also runs on its own under ctest.
foreach(src ${HEXABLE_CLAIM_SOURCES})
  get_filename_component(claim ${src} NAME_WE)
  add_test(NAME claim.${claim} COMMAND hexable verify --claim ${claim})
endforeach()
