# Google Benchmark targets; figures go to docs/performance.md. Never run under ctest.
file(GLOB HEXABLE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${HEXABLE_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hexable_cgal hexable_enumerate hexable_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE HEXABLE_DATA_DIR="${HEXABLE_DATA_DIR}" HEXABLE_HEXME_DIR="${HEXABLE_HEXME_DIR}")
endforeach()
