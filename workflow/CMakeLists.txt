# The Snakemake workflow (workflow/README.md): a unit test of its scripts on hand-written
# records, a dry run, one real run of each target on two tiny meshes, and a run where every job
# fails (the summary is still written).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME workflow.aggregate COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_aggregate.py)
foreach(kind dry evaluation stress all_fail)
  add_test(NAME workflow.${kind}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_workflow.py $<TARGET_FILE:hexable> ${kind})
endforeach()
