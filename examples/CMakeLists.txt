# A whole second build with an out-of-tree implementation (examples/
# paper_as_printed.cpp): it must join the registry and be rejected by the gate.
add_test(NAME byo.out_of_tree_implementation
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bring_your_own.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/byo-build)
set_tests_properties(byo.out_of_tree_implementation PROPERTIES LABELS byo TIMEOUT 1200)
