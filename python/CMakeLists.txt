# The Python module `leeway`: the compiled part leeway._leeway (pybind11) and the pure-Python
# package python/leeway/, laid out together in <build>/python/leeway so that
# PYTHONPATH=<build>/python imports it from the build tree, and installed into the system
# interpreter's site-packages by `cmake --install`.
#
# Only Debian's own interpreter has numpy, pandas, pytest and pybind11 installed (a pyenv
# python3 may come first on PATH): it is the default, and Python_EXECUTABLE overrides it.
if(NOT DEFINED Python_EXECUTABLE)
  if(DEFINED Python3_EXECUTABLE)
    set(Python_EXECUTABLE ${Python3_EXECUTABLE})
  elseif(EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
endif()
set(Python_EXECUTABLE ${Python_EXECUTABLE} CACHE FILEPATH "The interpreter the Python module is built for")
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(LEEWAY_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/leeway)

# NO_EXTRAS: no link-time optimisation of the one binding file (it made the build a minute
# longer for no measurable gain; the physics comes from the static libraries).
pybind11_add_module(_leeway MODULE NO_EXTRAS src/leeway_module.cpp)
target_link_libraries(_leeway PRIVATE leeway::leeway fmt::fmt-header-only)
set_target_properties(_leeway PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LEEWAY_PYTHON_PACKAGE_DIR})

# The pure-Python files beside the compiled module, copied at every build that changes them.
file(GLOB LEEWAY_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/leeway/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/leeway/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/leeway/py.typed)
set(LEEWAY_PYTHON_COPIES "")
foreach(src ${LEEWAY_PYTHON_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${LEEWAY_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${LEEWAY_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${src} VERBATIM)
  list(APPEND LEEWAY_PYTHON_COPIES ${LEEWAY_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(leeway_python_files ALL DEPENDS ${LEEWAY_PYTHON_COPIES})
add_dependencies(_leeway leeway_python_files)

# site-packages under the install prefix, relative to it: the interpreter's own platlib when it
# lies under CMAKE_INSTALL_PREFIX (Debian: /usr/local/lib/python3.X/dist-packages, which its
# python3 searches), else the posix_prefix scheme's (lib/python3.X/site-packages). `cmake
# --install --prefix P` puts the package in P/<that>; PYTHONPATH=P/<that> imports it.
if(NOT DEFINED LEEWAY_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c "import os, sys, sysconfig
p, prefix = sysconfig.get_path('platlib'), os.path.abspath(sys.argv[1])
if p.startswith(prefix + os.sep):
    print(os.path.relpath(p, prefix))
else:
    print(os.path.relpath(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': prefix, 'platbase': prefix}), prefix))"
      ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE LEEWAY_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
set(LEEWAY_PYTHON_INSTALL_DIR ${LEEWAY_PYTHON_INSTALL_DIR} CACHE STRING
    "Where `cmake --install` puts the leeway package, relative to the prefix")
install(TARGETS _leeway LIBRARY DESTINATION ${LEEWAY_PYTHON_INSTALL_DIR}/leeway)
install(FILES ${LEEWAY_PYTHON_SOURCES} DESTINATION ${LEEWAY_PYTHON_INSTALL_DIR}/leeway)

# pytest, as one ctest test (the README's test command runs it). The build tree's package first
# on the path; the CLI for the sweep comparison.
if(LEEWAY_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};LEEWAY_BINARY=$<TARGET_FILE:leeway>;LEEWAY_SOURCE_DIR=${CMAKE_SOURCE_DIR};MPLBACKEND=Agg"
    TIMEOUT 300)
endif()
