# The consumer's view, typed as docs/using.md tells
# a user to type it: the installed package, FetchContent, the .deb, and the
# stable test names a CI tracks.  (Label `package`: these build other
# projects, so the sanitizer run leaves them out.)
add_test(NAME package.consumer_installed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer_installed.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/consumer-installed)
add_test(NAME package.consumer_fetchcontent
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer_fetchcontent.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/consumer-fetchcontent)
set(python_in_the_package)
if(TARGET ominus_python)
  set(python_in_the_package ${Python3_EXECUTABLE} ${OMINUS_PYTHON_INSTALL_DIR})
  add_test(NAME package.python_installed
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_installed.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/python-installed ${Python3_EXECUTABLE} ${OMINUS_PYTHON_INSTALL_DIR})
  set_tests_properties(package.python_installed PROPERTIES LABELS "package;python" TIMEOUT 600)
  # pip builds ominus again from the sources (some minutes on two cores): the main job's.
  if(OMINUS_TEST_PIP)
    add_test(NAME package.python_pip
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_pip.sh ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/python-pip ${Python3_EXECUTABLE})
    set_tests_properties(package.python_pip PROPERTIES LABELS "package;python" TIMEOUT 1800 COST 2000)
  endif()
endif()
add_test(NAME package.deb_contents
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_contents.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb
                 ${python_in_the_package})
# The consumer builds take longest: they start first, beside the others.
set_tests_properties(package.consumer_installed package.consumer_fetchcontent package.deb_contents PROPERTIES
                     LABELS package TIMEOUT 1200)
set_tests_properties(package.consumer_installed package.consumer_fetchcontent PROPERTIES COST 1000)

add_test(NAME tests.names_are_stable COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stable_names.sh --build ${PROJECT_BINARY_DIR})
# ... and the check itself fails on a parameter dump.
add_test(NAME tests.names_check_rejects_a_dump
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stable_names.sh ${CMAKE_CURRENT_SOURCE_DIR}/unstable_name.list)
set_tests_properties(tests.names_check_rejects_a_dump PROPERTIES WILL_FAIL TRUE)
set_tests_properties(tests.names_are_stable tests.names_check_rejects_a_dump PROPERTIES LABELS names)

add_test(NAME tests.readme_snippets COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_snippets.cmake)
set_tests_properties(tests.readme_snippets PROPERTIES LABELS names)

# Every "docs/design.md §N", "eq. N" and "design notes" in the tree resolves to
# docs/design.md; and the check itself fails on citations that do not.
add_test(NAME tests.design_references COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/design_references.sh ${PROJECT_SOURCE_DIR})
add_test(NAME tests.design_references_rejects_bad_ones
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/design_references.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/design_references_bad.txt)
set_tests_properties(tests.design_references_rejects_bad_ones PROPERTIES WILL_FAIL TRUE)
set_tests_properties(tests.design_references tests.design_references_rejects_bad_ones PROPERTIES LABELS names)
# The shared libraries export their public API only (label `package`: what a
# consumer links; a sanitizer's runtime adds symbols of its own).
if(OMINUS_SHARED_LIBS)
  add_test(NAME package.exported_symbols
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.sh ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.allow
                   $<TARGET_FILE:ominus_core> $<TARGET_FILE:ominus_oracle>)
  set_tests_properties(package.exported_symbols PROPERTIES LABELS package)
endif()
