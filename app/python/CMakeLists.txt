# The Python module `rendu` (pybind11, numpy): rendu_module.cpp over the library's interface, with the app's layers
# linked in, so that it needs no librendu beside it. Installed into RENDU_PYTHON_DIR under the prefix: Debian's
# python3 reads /usr/lib/python3/dist-packages; for another prefix, put its folder on PYTHONPATH (docs/library.md).
set(Python3_FIND_UNVERSIONED_NAMES FIRST)
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, whose python3-dev, python3-numpy and dist-packages these are
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)  # python3-dev
set(RENDU_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE INTERNAL "The interpreter the module is built for (tests/python)")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)                                    # pybind11-dev
pybind11_add_module(rendu_python MODULE rendu_module.cpp)
target_link_libraries(rendu_python PRIVATE rendu_api rendu_warnings)
set_target_properties(rendu_python PROPERTIES OUTPUT_NAME rendu UNITY_BUILD OFF LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/module.map")
target_link_options(rendu_python PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/module.map")
set(RENDU_PYTHON_DIR "lib/python3/dist-packages" CACHE STRING "Where `cmake --install` puts the Python module, under the prefix")
install(TARGETS rendu_python LIBRARY DESTINATION ${RENDU_PYTHON_DIR} COMPONENT python)
install(FILES rendu.pyi DESTINATION ${RENDU_PYTHON_DIR} COMPONENT python)
