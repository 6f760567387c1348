# Installs the python component of the build tree into a fresh prefix and imports the package
# from the site-packages folder below it (DISCERN_PYTHON_INSTALL_DIR). Options (-D):
#   BUILD_DIR, WORK_DIR, PYTHON, BUILD_TYPE
cmake_minimum_required(VERSION 3.25)
set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --component python
                        --config "${BUILD_TYPE}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (exit ${rc}):\n${out}${err}")
endif()
file(GLOB_RECURSE init "${prefix}/__init__.py")
list(FILTER init INCLUDE REGEX "/discern/__init__.py$")
list(LENGTH init found)
if(NOT found EQUAL 1)
  message(FATAL_ERROR "expected one discern/__init__.py under ${prefix}, found: ${init}")
endif()
get_filename_component(package "${init}" DIRECTORY)
get_filename_component(site "${package}" DIRECTORY)
execute_process(COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${site}" "${PYTHON}" -c
                        "import discern, os; print(os.path.dirname(discern.__file__)); m = discern.Model.from_arrays([1.0], [[1.0]], [1.0], [2.0]); print(discern.solve(m).objective)"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "^${package}\n1(\\.0)?\n")
  message(FATAL_ERROR "importing the installed package from ${site} failed (exit ${rc})")
endif()
