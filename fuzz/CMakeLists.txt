# The libFuzzer target of the CSV reader, alone (preset `fuzz`: clang++-14,
# -fsanitize=fuzzer,address,undefined).  The reader needs only the standard
# library, so nothing else is built.
add_executable(csv_reader_fuzz csv_reader_fuzz.cpp ${PROJECT_SOURCE_DIR}/verify/io/csv.cpp
                               ${PROJECT_SOURCE_DIR}/verify/io/csv_reader.cpp)
target_include_directories(csv_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/verify)
target_compile_options(csv_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                                               -fno-omit-frame-pointer)
target_link_options(csv_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(csv_reader_fuzz PRIVATE ominus_warnings)

# New inputs go to the build tree; the committed seeds stay as they are.
set(OMINUS_FUZZ_SECONDS 30 CACHE STRING "How long the fuzz test runs")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME fuzz.csv_reader
         COMMAND csv_reader_fuzz -max_total_time=${OMINUS_FUZZ_SECONDS} -print_final_stats=1
                 -dict=${CMAKE_CURRENT_SOURCE_DIR}/csv.dict ${CMAKE_CURRENT_BINARY_DIR}/corpus
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz.csv_reader PROPERTIES LABELS fuzz TIMEOUT 600)
