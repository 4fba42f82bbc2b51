# ominus_add_checks and ominus_add_tool: ominus's properties and tool on a
# consumer's own implementations, with the consumer's own link dependencies.
#
#   ominus_add_checks(NAME
#     IMPLEMENTATIONS ns::my_inverse [...]   # `extern const ominus::Implementation` objects
#     LINK my_adapter_target [...]           # where they are defined, and what they need
#     [EXPECT_FAILURE])                      # a deliberately wrong one: must fail, with a counterexample
#
# builds the GoogleTest executable NAME and registers one ctest test per
# property and implementation, NAME.<property>__<implementation>, each
# printing RapidCheck's shrunk counterexample and reproduce string on failure.
# With EXPECT_FAILURE it registers the single test NAME instead, which passes
# when some property fails and prints its counterexample.
#
#   ominus_add_tool(NAME IMPLEMENTATIONS ... LINK ...)
#
# builds the `ominus` command line with those implementations registered:
# `NAME gate --impl my_inverse --baseline ci/ominus --junit gate.xml`,
# `NAME eval`, `NAME sweep`, `NAME list`.
include_guard(GLOBAL)
set(_ominus_checks_templates "${CMAKE_CURRENT_LIST_DIR}" CACHE INTERNAL "where the generated mains come from")

# The declarations and registrations of the generated main.
function(_ominus_registrations out_declarations out_registrations out_pointers)
  set(declarations "")
  set(registrations "")
  set(pointers "")
  foreach(qualified IN LISTS ARGN)
    string(REGEX REPLACE "^::" "" qualified "${qualified}")
    string(REPLACE "::" ";" parts "${qualified}")
    list(POP_BACK parts leaf)
    set(open "")
    set(close "")
    foreach(part IN LISTS parts)
      string(APPEND open "namespace ${part} { ")
      string(APPEND close "} ")
    endforeach()
    string(APPEND declarations "${open}extern const ominus::Implementation ${leaf}; ${close}\n")
    string(APPEND registrations "  ominus::register_implementation(::${qualified});\n")
    string(APPEND pointers "&::${qualified}, ")
  endforeach()
  set(${out_declarations} "${declarations}" PARENT_SCOPE)
  set(${out_registrations} "${registrations}" PARENT_SCOPE)
  set(${out_pointers} "${pointers}" PARENT_SCOPE)
endfunction()

function(ominus_add_checks name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "EXPECT_FAILURE" "" "IMPLEMENTATIONS;LINK")
  if(NOT arg_IMPLEMENTATIONS)
    message(FATAL_ERROR "ominus_add_checks(${name}): IMPLEMENTATIONS is empty")
  endif()
  _ominus_registrations(OMINUS_DECLARATIONS OMINUS_REGISTRATIONS OMINUS_POINTERS ${arg_IMPLEMENTATIONS})
  set(OMINUS_SUITE "${name}")
  set(main "${CMAKE_CURRENT_BINARY_DIR}/${name}_ominus_checks.cpp")
  configure_file("${_ominus_checks_templates}/checks_main.cpp.in" "${main}" @ONLY)
  add_executable(${name} "${main}")
  target_link_libraries(${name} PRIVATE ominus::verify ${arg_LINK})
  if(arg_EXPECT_FAILURE)
    add_test(NAME ${name} COMMAND ${name})
    # RapidCheck's report of a shrunk counterexample; the exit status is then not looked at.
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "Falsifiable after [0-9]+ tests")
  else()
    include(GoogleTest)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
  endif()
endfunction()

function(ominus_add_tool name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "IMPLEMENTATIONS;LINK")
  _ominus_registrations(OMINUS_DECLARATIONS OMINUS_REGISTRATIONS OMINUS_POINTERS ${arg_IMPLEMENTATIONS})
  set(main "${CMAKE_CURRENT_BINARY_DIR}/${name}_ominus_tool.cpp")
  configure_file("${_ominus_checks_templates}/tool_main.cpp.in" "${main}" @ONLY)
  add_executable(${name} "${main}")
  target_link_libraries(${name} PRIVATE ominus::cli ${arg_LINK})
endfunction()
