# The Python module `rendu` (pybind11, numpy): rendu_module.cpp over the library's interface, with the app's layers
# linked in, so that it needs no librendu beside it.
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
# Into the interpreter's own folder under the prefix: Debian's python3 reads lib/python3.X/dist-packages under both
# /usr (the .deb) and /usr/local (cmake --install's default); elsewhere, site-packages.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib').rsplit('/', 1)[-1])"
                OUTPUT_VARIABLE python_site_folder OUTPUT_STRIP_TRAILING_WHITESPACE)
set(RENDU_PYTHON_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${python_site_folder}"
    CACHE STRING "Where `cmake --install` puts the Python module, under the prefix")
install(TARGETS rendu_python LIBRARY DESTINATION ${RENDU_PYTHON_DIR} COMPONENT python)
install(FILES rendu.pyi DESTINATION ${RENDU_PYTHON_DIR} COMPONENT python)
math(EXPR python_next_minor "${Python3_VERSION_MINOR} + 1")
set(RENDU_PYTHON_DEPENDS "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${python_next_minor}), python3-numpy"
    CACHE INTERNAL "The python3-rendu package's Depends beside dpkg-shlibdeps's")
