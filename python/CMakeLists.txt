# python/: the `discern` Python module (pybind11), thin bindings over the libraries' public
# headers with numpy arrays in and out (docs/python.md). The package lands in
# ${PROJECT_BINARY_DIR}/python/discern, so that
#
#   PYTHONPATH=build/python python3 -c "import discern"
#
# works after the build; `cmake --install` puts it into DISCERN_PYTHON_INSTALL_DIR.
#
# The interpreter must have numpy (the module hands numpy arrays out, the tests use numpy and
# scipy). Without -DPython3_EXECUTABLE=..., the first of `python3` on PATH and /usr/bin/python3
# that imports numpy is taken: a pyenv or venv interpreter without numpy may come first on PATH.
# Sets DISCERN_PYTHON_FOUND (in the parent scope) when the module is built, DISCERN_PYTHON_REASON
# when it is not.
set(DISCERN_PYTHON_FOUND OFF PARENT_SCOPE)

if(NOT Python3_EXECUTABLE)
  find_program(_discern_path_python NAMES python3 NO_CACHE)
  foreach(_candidate IN ITEMS "${_discern_path_python}" /usr/bin/python3)
    if(_candidate AND EXISTS "${_candidate}")
      execute_process(COMMAND "${_candidate}" -c "import numpy"
                      RESULT_VARIABLE _discern_numpy_rc OUTPUT_QUIET ERROR_QUIET)
      if(_discern_numpy_rc EQUAL 0)
        set(Python3_EXECUTABLE "${_candidate}" CACHE FILEPATH "Python interpreter of the discern module")
        break()
      endif()
    endif()
  endforeach()
endif()

find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND)
  set(DISCERN_PYTHON_REASON "not built (no Python 3 interpreter with numpy and its headers; Debian: python3-dev python3-numpy, or -DPython3_EXECUTABLE=...)" PARENT_SCOPE)
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  set(DISCERN_PYTHON_REASON "not built (pybind11 not found; Debian: pybind11-dev)" PARENT_SCOPE)
  return()
endif()

# The extension module discern._discern; the Python package around it is python/discern/.
file(GLOB DISCERN_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimization (a long serial link step) and no stripping.
pybind11_add_module(discern_python MODULE NO_EXTRAS ${DISCERN_PYTHON_SOURCES})
set(_package_dir ${CMAKE_CURRENT_BINARY_DIR}/discern)
set_target_properties(discern_python PROPERTIES
  OUTPUT_NAME _discern
  LIBRARY_OUTPUT_DIRECTORY ${_package_dir})
# The apps library brings the JSON formats of the abstraction and the inclusion models, the
# model reader of `discern solve` and the intent pipeline, so nothing of apps/ is copied here.
target_link_libraries(discern_python PRIVATE discern_apps)
target_include_directories(discern_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(discern_python PRIVATE -Wall -Wextra)

# The pure-Python part of the package, copied beside the extension (again when it changes).
file(GLOB DISCERN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/discern/*.py)
foreach(_file IN LISTS DISCERN_PYTHON_FILES)
  get_filename_component(_name ${_file} NAME)
  configure_file(${_file} ${_package_dir}/${_name} COPYONLY)
endforeach()

# site-packages below the install prefix: Debian's interpreter reads dist-packages
# (/usr/local/lib/python3.11/dist-packages for the prefix /usr/local), others site-packages.
get_filename_component(_site_name "${Python3_SITEARCH}" NAME)
if(NOT _site_name MATCHES "^(dist|site)-packages$")
  set(_site_name site-packages)
endif()
set(DISCERN_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_site_name}"
    CACHE STRING "Where the discern package is installed, relative to the prefix (or absolute)")
install(TARGETS discern_python LIBRARY DESTINATION ${DISCERN_PYTHON_INSTALL_DIR}/discern
        COMPONENT python)
install(FILES ${DISCERN_PYTHON_FILES} DESTINATION ${DISCERN_PYTHON_INSTALL_DIR}/discern
        COMPONENT python)

set(DISCERN_PYTHON_FOUND ON PARENT_SCOPE)
set(DISCERN_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" PARENT_SCOPE)
set(DISCERN_PYTHON_PATH "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)
message(STATUS "Python module: ${_package_dir} (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION})")
