# The case reader's fuzz target (case_reader_fuzz.cpp), built two ways:
#   case_reader_replay  always: reads the committed corpus in the normal test suite (any compiler)
#   case_reader_fuzzer  with POLYDEM_FUZZ=ON (clang): the libFuzzer program run_fuzzer.sh runs
add_library(polydem_case_reader_fuzz OBJECT case_reader_fuzz.cpp)
target_link_libraries(polydem_case_reader_fuzz PRIVATE polydem_plugins)

add_executable(case_reader_replay replay_main.cpp)
target_link_libraries(case_reader_replay PRIVATE polydem_case_reader_fuzz polydem_plugins)
add_test(NAME CaseReaderFuzz.ReplayCorpus
         COMMAND case_reader_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(CaseReaderFuzz.ReplayCorpus PROPERTIES TIMEOUT 300 LABELS fuzz)

if(POLYDEM_FUZZ)
  add_executable(case_reader_fuzzer $<TARGET_OBJECTS:polydem_case_reader_fuzz>)
  target_link_libraries(case_reader_fuzzer PRIVATE polydem_plugins)
  target_link_options(case_reader_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(case_reader_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
