# Python for the module (python/) and the Python peers (peers/): one
# interpreter, Debian's /usr/bin/python3 unless Python3_EXECUTABLE says
# otherwise, because Debian's numpy, scipy and pytest install for that
# interpreter only, and another python3 first on PATH would see none of them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the Python module is built for")
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module OPTIONAL_COMPONENTS Development.Embed)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG)  # takes the Python3 found above
endif()
set(OMINUS_PYTHON_FOUND FALSE)
if(Python3_FOUND AND pybind11_FOUND)
  set(OMINUS_PYTHON_FOUND TRUE)
endif()
