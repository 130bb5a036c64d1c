# libFuzzer targets: fuzz/<target>.cpp defines LLVMFuzzerTestOneInput; its corpus is
# data/fuzz/<target>/. The normal (g++) build links each target with replay_main.cpp and
# replays the corpus under ctest; -DHEXABLE_FUZZ=ON with clang++ builds real fuzzers
# (scripts/fuzz.sh). No target needs CGAL; only classify_link needs the enumeration.
file(GLOB HEXABLE_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM HEXABLE_FUZZ_TARGETS ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
foreach(src ${HEXABLE_FUZZ_TARGETS})
  get_filename_component(target ${src} NAME_WE)
  add_executable(replay_${target} ${src} replay_main.cpp)
  target_link_libraries(replay_${target} PRIVATE hexable_enumerate hexable_core)
  target_compile_definitions(replay_${target} PRIVATE HEXABLE_DATA_DIR="${HEXABLE_DATA_DIR}")
  add_dependencies(ctest_targets replay_${target})
  add_test(NAME fuzz_replay.${target}
           COMMAND replay_${target} ${HEXABLE_DATA_DIR}/fuzz/${target})
  if(HEXABLE_FUZZ)
    add_executable(fuzz_${target} ${src})
    target_link_libraries(fuzz_${target} PRIVATE hexable_enumerate hexable_core)
    target_compile_definitions(fuzz_${target} PRIVATE HEXABLE_DATA_DIR="${HEXABLE_DATA_DIR}")
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
