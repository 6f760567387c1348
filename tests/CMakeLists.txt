find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main, compiled once; one test executable per test file so that each piece can be
# built and run on its own.
add_library(discern_catch_main STATIC catch_main.cpp)
target_link_libraries(discern_catch_main PUBLIC Catch2::Catch2)

# ---- the shared test sets ----------------------------------------------------------------------
# A test case that reads a set carries its tag ([netlib-data], [miplib3-data], [sos-data];
# tests/support/test_data.hpp). The cases of a set run only when its folder is there at configure
# time; for a missing set each program that has such cases gets one ctest entry instead, reported
# as skipped with the reason, so no case passes without its data.
set(DISCERN_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Shared test data (netlib, miplib3, sos)")
set(DISCERN_MISSING_DATA_SETS)
foreach(_set netlib miplib3 sos)
  if(NOT EXISTS ${DISCERN_DATA_DIR}/${_set}/OPTIMA.txt)
    list(APPEND DISCERN_MISSING_DATA_SETS ${_set})
  endif()
endforeach()
if(DISCERN_MISSING_DATA_SETS)
  message(STATUS "Test data not found in ${DISCERN_DATA_DIR}: ${DISCERN_MISSING_DATA_SETS} "
                 "(their tests are skipped)")
endif()

# discern_data_skip(NAME SET): a ctest entry NAME that reports SET missing and counts as skipped.
function(discern_data_skip name set)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIP: ${DISCERN_DATA_DIR}/${set} not found"
    "(configure with -DDISCERN_DATA_DIR=<folder with ${set}/>)")
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: " LABELS data)
endfunction()

# discern_unpack(TEXT VAR...): the fields of TEXT, separated by '|', into VAR... in order.
macro(discern_unpack text)
  string(REPLACE "|" ";" _fields "${text}")
  set(_field 0)
  foreach(_var ${ARGN})
    list(GET _fields ${_field} ${_var})
    math(EXPR _field "${_field} + 1")
  endforeach()
endmacro()

file(GLOB_RECURSE DISCERN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS DISCERN_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE discern_catch_main discern_lp discern_core)
  foreach(layer discern_milp discern_abstraction discern_discrimination)
    if(TARGET ${layer})
      target_link_libraries(${name} PRIVATE ${layer})
    endif()
  endforeach()
  target_compile_definitions(${name} PRIVATE
    DISCERN_DATA_DIR="${DISCERN_DATA_DIR}"
    DISCERN_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # The cases of missing sets are left out of the discovered tests (Catch2 test spec ~[tag]).
  set(_spec "")
  foreach(_set IN LISTS DISCERN_MISSING_DATA_SETS)
    file(STRINGS ${src} _tagged REGEX "\\[${_set}-data\\]")
    if(_tagged)
      string(APPEND _spec "~[${_set}-data]")
      discern_data_skip("${name}:[${_set}-data]" ${_set})
    endif()
  endforeach()
  if(_spec)
    catch_discover_tests(${name} TEST_PREFIX "${name}:" TEST_SPEC "${_spec}")
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}:")
  endif()
endforeach()

# Tests of apps/ code (JSON formats, readers of the intent pipeline, report writers) link the
# library discern_apps, the program's code without its main().
if(TARGET discern_apps)
  foreach(src IN LISTS DISCERN_TEST_SOURCES)
    if(src MATCHES "/tests/apps/")
      get_filename_component(name ${src} NAME_WE)
      target_link_libraries(${name} PRIVATE discern_apps)
    endif()
  endforeach()
endif()

# LibLip (Debian liblip-dev) computes the Lipschitz interpolation of Prop. 1 independently; the
# oracle test links its static library when it is installed.
find_library(DISCERN_LIBLIP NAMES liblip.a lip PATHS /usr/lib/lip)
if(DISCERN_LIBLIP AND TARGET test_liblip_oracle)
  target_link_libraries(test_liblip_oracle PRIVATE ${DISCERN_LIBLIP})
  target_compile_definitions(test_liblip_oracle PRIVATE DISCERN_HAVE_LIBLIP)
endif()

# ---- command-line tests of `discern` (tests/cli/run_cli.cmake checks exit code and output) ----
if(TARGET discern)
  set(_cli_script ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
  set(_demo ${PROJECT_SOURCE_DIR}/data/demo.mps)
  set(_cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli_output)
  file(MAKE_DIRECTORY ${_cli_out})
  # discern_cli_test(NAME ARGS a|b|c [KEY VALUE]...): KEY is one of run_cli.cmake's options.
  function(discern_cli_test name args)
    set(defs -DEXE=$<TARGET_FILE:discern> "-DARGS=${args}")
    set(rest ${ARGN})
    while(rest)
      list(POP_FRONT rest key value)
      list(APPEND defs "-D${key}=${value}")
    endwhile()
    add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${_cli_script})
    set_tests_properties(cli.${name} PROPERTIES TIMEOUT 180 LABELS cli)
  endfunction()

  discern_cli_test(help "--help" EXPECT_RC 0 STDOUT_REGEX "solve.*Exit codes")
  discern_cli_test(solve_help "solve|--help" EXPECT_RC 0 STDOUT_REGEX "--verify.*--json.*Exit codes")
  discern_cli_test(version "--version" EXPECT_RC 0 STDOUT_REGEX "${PROJECT_VERSION}")
  discern_cli_test(no_subcommand "" EXPECT_RC 2)
  discern_cli_test(unknown_option "solve|${_demo}|--frobnicate" EXPECT_RC 2)
  discern_cli_test(negative_time_limit "solve|${_demo}|--time-limit|-1" EXPECT_RC 2
    STDERR_REGEX "--time-limit")
  # No limit is +infinity: "inf" is accepted, NaN is an error naming the option.
  discern_cli_test(nan_time_limit "solve|${_demo}|--time-limit|nan" EXPECT_RC 2
    STDERR_REGEX "--time-limit")
  discern_cli_test(inf_time_limit "solve|${_demo}|--time-limit|inf|--json" EXPECT_RC 0
    JSON_EXPECT "status=optimal")
  discern_cli_test(bad_log_level "solve|${_demo}|--log-level|loud" EXPECT_RC 2)
  discern_cli_test(missing_file "solve|${_cli_out}/no_such_file.mps"
    EXPECT_RC 2 STDERR_REGEX "no_such_file\\.mps")
  discern_cli_test(missing_file_json "solve|${_cli_out}/no_such_file.mps|--json"
    EXPECT_RC 2 STDERR_REGEX "no_such_file\\.mps" JSON_EXPECT "status=input_error|exit_code=2")
  # Malformed MPS: exit 2, and stderr names the file and the line ("* expect-error:" in each
  # fixture); no solution file is left behind.
  file(GLOB _malformed CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/malformed/*.mps)
  foreach(_fixture IN LISTS _malformed)
    get_filename_component(_name ${_fixture} NAME_WE)
    discern_cli_test(malformed.${_name} "solve|${_fixture}|-o|${_cli_out}/${_name}.sol"
      EXPECT_RC 2 FIXTURE ${_fixture} ABSENT_FILE ${_cli_out}/${_name}.sol)
  endforeach()
  # Malformed CPLEX LP-format files: the same checks ("\* expect-error:" in each fixture).
  file(GLOB _malformed_lp CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/malformed/*.lp)
  foreach(_fixture IN LISTS _malformed_lp)
    get_filename_component(_name ${_fixture} NAME_WE)
    discern_cli_test(malformed_lp.${_name} "solve|${_fixture}|-o|${_cli_out}/${_name}_lp.sol"
      EXPECT_RC 2 FIXTURE ${_fixture} ABSENT_FILE ${_cli_out}/${_name}_lp.sol)
  endforeach()
  # Fixed MPS with blanks in names and blank set names, and its free-MPS twin: the same verified
  # optimum, 6 by hand (min X + 2 Y + 3 with Y >= 1, 0 <= X - Y <= 2, X <= 3: X = Y = 1).
  foreach(_twin fixed_spaces fixed_spaces_free)
    discern_cli_test(${_twin} "solve|${CMAKE_CURRENT_SOURCE_DIR}/core/data/${_twin}.mps|--verify|--json"
      EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON|rows=3|columns=2" JSON_NEAR "objective=6")
  endforeach()
  # The same through gzip (files made at configure time).
  file(ARCHIVE_CREATE OUTPUT ${_cli_out}/bad_number.mps.gz
       PATHS ${CMAKE_CURRENT_SOURCE_DIR}/cli/malformed/bad_number.mps FORMAT raw COMPRESSION GZip)
  file(ARCHIVE_CREATE OUTPUT ${_cli_out}/demo.mps.gz PATHS ${_demo} FORMAT raw COMPRESSION GZip)
  discern_cli_test(malformed.gz "solve|${_cli_out}/bad_number.mps.gz"
    EXPECT_RC 2 STDERR_REGEX "bad_number\\.mps\\.gz:10:")
  discern_cli_test(demo_gz "solve|${_cli_out}/demo.mps.gz|--verify|--json"
    EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON" JSON_NEAR "objective=27")
  # A time limit of 0 s stops the solve: exit 3 (or 0 if presolve alone already solves it).
  discern_cli_test(time_limit_zero "solve|${_demo}|--time-limit|0|--json"
    JSON_KEYS "status|exit_code" STDOUT_REGEX "\"exit_code\": [03]")
  # --json: one JSON object with the documented keys, whatever the solver's state.
  discern_cli_test(json_keys "solve|${_demo}|--json"
    JSON_KEYS "status|objective|iterations|seconds|verified|exit_code|rows|columns|nonzeros"
    JSON_EXPECT "rows=4|columns=4|nonzeros=12")
  # The shipped demo LP: optimal, objective 27, certificate verified, solution written.
  discern_cli_test(demo_verify "solve|${_demo}|--verify|--json"
    EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON" JSON_NEAR "objective=27")
  discern_cli_test(demo_text "solve|${_demo}|--verify|-o|${_cli_out}/demo.sol"
    EXPECT_RC 0 STDOUT_REGEX "status +optimal.*objective +27.*iterations.*time.*verified +yes"
    FILE ${_cli_out}/demo.sol FILE_REGEX "X1 (4|3\\.9999[0-9]*|4\\.0000[0-9]*)\n.*X2 (6|5\\.9999[0-9]*|6\\.0000[0-9]*)\n.*X4 -(3|2\\.9999[0-9]*|3\\.0000[0-9]*)\n")
  discern_cli_test(demo_no_presolve_no_scale "solve|${_demo}|--no-presolve|--no-scale|--verify|--json"
    EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON" JSON_NEAR "objective=27")
  # The primal simplex (phase 1 on the sum of infeasibilities, then phase 2): the same optimum.
  discern_cli_test(demo_primal "solve|${_demo}|--algorithm|primal|--no-presolve|--verify|--json"
    EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON" JSON_NEAR "objective=27")
  discern_cli_test(bad_algorithm "solve|${_demo}|--algorithm|simplex" EXPECT_RC 2
    STDERR_REGEX "algorithm")
  # The product-form update instead of Forrest-Tomlin: the same verified optimum.
  discern_cli_test(demo_product_form "solve|${_demo}|--basis-update|product-form|--verify|--json"
    EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON" JSON_NEAR "objective=27")
  discern_cli_test(bad_basis_update "solve|${_demo}|--basis-update|bartels-golub" EXPECT_RC 2
    STDERR_REGEX "basis-update")
  # Every dual pricing rule: the same verified optimum.
  foreach(_pricing steepest-edge devex dantzig)
    discern_cli_test(demo_pricing_${_pricing} "solve|${_demo}|--pricing|${_pricing}|--verify|--json"
      EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON" JSON_NEAR "objective=27")
  endforeach()
  discern_cli_test(bad_pricing "solve|${_demo}|--pricing|greatest-change" EXPECT_RC 2
    STDERR_REGEX "pricing")
  # A feasibility LP whose boxes hold 0 (lp/superbasic_push.hpp): the start at 0 is taken and
  # pushed to a vertex; with it and without it the answer is certified. (Without presolve: its
  # doubleton equations would leave a chain where the start does not pay.)
  set(_chain ${CMAKE_CURRENT_SOURCE_DIR}/cli/noisy_chain.mps)
  discern_cli_test(superbasic_start "solve|${_chain}|--no-presolve|--verify|--log-level|debug"
    EXPECT_RC 0 STDERR_REGEX "superbasic push: [0-9]+ pivots" STDOUT_REGEX "status +optimal.*verified +yes")
  discern_cli_test(no_superbasic_start
    "solve|${_chain}|--no-superbasic-start|--verify|--json|--log-level|debug"
    EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON" JSON_NEAR "objective=0"
    STDERR_NOT_REGEX "superbasic (start|push)")
  if(EXISTS ${PROJECT_SOURCE_DIR}/core/lp_format_reader.hpp)
    discern_cli_test(demo_lp_format "solve|${CMAKE_CURRENT_SOURCE_DIR}/cli/demo.lp|--verify|--json"
      EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON|rows=5" JSON_NEAR "objective=27")
  endif()
  discern_cli_test(unwritable_solution "solve|${_demo}|-o|${_cli_out}/no_dir/x.sol"
    EXPECT_RC 2 STDERR_REGEX "no_dir/x\\.sol: cannot write file: the folder .*no_dir does not exist" ABSENT_FILE ${_cli_out}/no_dir/x.sol)
  if(NOT netlib IN_LIST DISCERN_MISSING_DATA_SETS)
    discern_cli_test(netlib_afiro_gz "solve|${DISCERN_DATA_DIR}/netlib/afiro.mps.gz|--verify|--json"
      EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON|rows=27|columns=32"
      JSON_NEAR "objective=-464.753142857")
    discern_cli_test(time_limit_hit "solve|${DISCERN_DATA_DIR}/netlib/dfl001.mps.gz|--time-limit|0.001|--json|-o|${_cli_out}/dfl001.sol"
      EXPECT_RC 3 JSON_EXPECT "status=time_limit|exit_code=3|objective=null" ABSENT_FILE ${_cli_out}/dfl001.sol)
  else()
    discern_data_skip(cli.netlib netlib)
  endif()
  # MILP through `discern solve` (integer columns or SOS sets in the file select milp::solve).
  set(_knap ${CMAKE_CURRENT_SOURCE_DIR}/cli/knapsack.mps)
  # --relax: the LP relaxation of the knapsack, 31.25 by Dantzig's greedy bound (items by value
  # per weight, the last one fractional), certified; the MILP options warn as on any LP.
  discern_cli_test(solve_relax "solve|${_knap}|--relax|--verify" EXPECT_RC 0
    STDOUT_REGEX "objective +31\\.25\n.*verified +yes")
  discern_cli_test(milp_knapsack "solve|${_knap}|--verify|--json|-o|${_cli_out}/knapsack.sol"
    EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON|problem_type=milp|integers=8|exit_code=0"
    JSON_NEAR "objective=31|bound=31|gap=0" STDOUT_REGEX "\"nodes\": [1-9]"
    JSON_KEYS "nodes|gap|bound|open_nodes|iterations"
    FILE ${_cli_out}/knapsack.sol FILE_REGEX "x2 1\n.*x3 1\n.*x6 1\n.*x7 1\n")
  discern_cli_test(milp_knapsack_text "solve|${_knap}|--verify"
    EXPECT_RC 0 STDOUT_REGEX "status +optimal.*objective +31\n.*bound +31\n.*gap.*nodes +[1-9].*verified +yes")
  discern_cli_test(milp_feasibility "solve|${_knap}|--feasibility|--verify|--json"
    EXPECT_RC 0 JSON_EXPECT "status=feasible|verified=ON|exit_code=0" JSON_KEYS "objective|nodes")
  discern_cli_test(milp_infeasible "solve|${CMAKE_CURRENT_SOURCE_DIR}/cli/infeasible_parity.mps|--verify|--json|-o|${_cli_out}/parity.sol"
    EXPECT_RC 0 JSON_EXPECT "status=infeasible|objective=null|exit_code=0|undecided_nodes=0"
    ABSENT_FILE ${_cli_out}/parity.sol)
  discern_cli_test(milp_infeasible_feasibility "solve|${CMAKE_CURRENT_SOURCE_DIR}/cli/infeasible_parity.mps|--feasibility|--json"
    EXPECT_RC 0 JSON_EXPECT "status=infeasible|exit_code=0")
  # Indicator constraints: --verify checks them on the original model (milp/point_check.hpp)
  # and its summary counts them; by hand the optimum is 18 with the indicator "off" active.
  discern_cli_test(milp_indicator_verify "solve|${CMAKE_CURRENT_SOURCE_DIR}/cli/indicator.lp|--verify"
    EXPECT_RC 0 STDOUT_REGEX "objective +18\n.*verified +yes .*2 indicators hold \\(1 active")
  discern_cli_test(milp_indicator_json "solve|${CMAKE_CURRENT_SOURCE_DIR}/cli/indicator.lp|--verify|--json"
    EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON|indicators=2" JSON_NEAR "objective=18")
  discern_cli_test(milp_bad_gap "solve|${_knap}|--gap|-1" EXPECT_RC 2)
  discern_cli_test(milp_bad_node_limit "solve|${_knap}|--node-limit|x" EXPECT_RC 2)
  discern_cli_test(milp_help "solve|--help" EXPECT_RC 0
    STDOUT_REGEX "--feasibility.*--node-limit.*--gap.*Exit codes")
  if(NOT sos IN_LIST DISCERN_MISSING_DATA_SETS)
    discern_cli_test(milp_sos1a "solve|${DISCERN_DATA_DIR}/sos/sos1a.mps|--verify|--json"
      EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON|sos_sets=1" JSON_NEAR "objective=0.72")
  else()
    discern_data_skip(cli.sos sos)
  endif()
  if(NOT miplib3 IN_LIST DISCERN_MISSING_DATA_SETS)
    # p0201 is not solved at the root (428 nodes): one node stops at the limit, with an incumbent
    # that is still checked.
    discern_cli_test(milp_node_limit "solve|${DISCERN_DATA_DIR}/miplib3/p0201.mps.gz|--node-limit|1|--verify|--json"
      EXPECT_RC 3 JSON_EXPECT "status=node_limit|exit_code=3|nodes=1" JSON_KEYS "bound|gap|objective")
    discern_cli_test(milp_p0201 "solve|${DISCERN_DATA_DIR}/miplib3/p0201.mps.gz|--verify|--json"
      EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON" JSON_NEAR "objective=7615")
    discern_cli_test(milp_gap "solve|${DISCERN_DATA_DIR}/miplib3/p0201.mps.gz|--gap|0.5|--json"
      EXPECT_RC 0 JSON_EXPECT "status=optimal|exit_code=0" JSON_KEYS "gap|bound")
  else()
    discern_data_skip(cli.miplib3 miplib3)
  endif()
  # SIGINT during a long solve and wall-clock time limits (tests/cli/sigint.sh).
  foreach(_case IN ITEMS "sigint_lp|interrupt|netlib/dfl001.mps.gz|2"
                         "sigint_milp|interrupt|miplib3/markshare1.mps.gz|2"
                         "time_limit_lp|timelimit|netlib/dfl001.mps.gz|1"
                         "time_limit_milp|timelimit|miplib3/markshare1.mps.gz|1")
    discern_unpack("${_case}" _name _mode _file _arg)
    string(REGEX REPLACE "/.*" "" _set "${_file}")
    if(NOT _set IN_LIST DISCERN_MISSING_DATA_SETS)
      add_test(NAME cli.${_name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sigint.sh ${_mode}
               $<TARGET_FILE:discern> ${DISCERN_DATA_DIR}/${_file} ${_cli_out}/${_name} ${_arg})
      set_tests_properties(cli.${_name} PROPERTIES TIMEOUT 120 LABELS cli)
    else()
      discern_data_skip(cli.${_name} ${_set})
    endif()
  endforeach()
endif()

# ---- `discern abstract` and `discern abstract eval` (tests/cli/abstract) ---------------------
if(TARGET discern AND TARGET discern_abstraction)
  set(_abs ${CMAKE_CURRENT_SOURCE_DIR}/cli/abstract)
  # y = sin(x) + noise (|noise| <= 0.05, the eps_p column), 200 rows: abstract with 4 pieces,
  # evaluate on a grid, and check f_lo_pwa <= f_lo_d <= f_up_d <= f_up_pwa on every row.
  foreach(_variant IN ITEMS "inf|incremental" "2|one-shot" "1|incremental")
    discern_unpack("${_variant}" _norm _mode)
    add_test(NAME cli.abstract.sin_${_norm}_${_mode}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:discern> -DSAMPLES=${_abs}/sin_noise.csv
        -DPOINTS=${_abs}/sin_points.csv -DWORK=${_cli_out}/abstract_${_norm}_${_mode}
        "-DARGS=--inputs|x|--output|y|--eps-p-column|eps_p|--norm|${_norm}|--pieces|4|--resolution|0.05|--${_mode}"
        -P ${_abs}/abstract_eval.cmake)
    set_tests_properties(cli.abstract.sin_${_norm}_${_mode} PROPERTIES TIMEOUT 180 LABELS cli)
  endforeach()
  # x cos(y) + noise (|noise| <= 0.01), 600 rows, merged with delta_q, 3 x 3 pieces (a margin that
  # closes the gaps between the shrunk regions, so every point is in the domain); the points
  # file lists the inputs in another order (columns are matched by name).
  add_test(NAME cli.abstract.xcosy
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:discern> -DSAMPLES=${_abs}/xcosy_noise.csv
      -DPOINTS=${_abs}/xcosy_points.csv -DWORK=${_cli_out}/abstract_xcosy
      "-DARGS=--inputs|a,b|--output|f|--eps-p|0.01|--delta-q|0.01|--pieces|3,3|--resolution|0.1|--margin|0.1"
      -P ${_abs}/abstract_eval.cmake)
  set_tests_properties(cli.abstract.xcosy PROPERTIES TIMEOUT 180 LABELS cli)
  # Malformed CSV: exit 2, the message names file, line and column; no model is written.
  foreach(_case IN ITEMS "bad_number|4" "nan_value|3" "missing_column|1")
    discern_unpack("${_case}" _csv _line)
    discern_cli_test(abstract.${_csv}
      "abstract|${_abs}/${_csv}.csv|--inputs|x|--output|y|-o|${_cli_out}/${_csv}.json"
      EXPECT_RC 2 STDERR_REGEX "${_csv}\\.csv:${_line}: .*y" ABSENT_FILE ${_cli_out}/${_csv}.json)
  endforeach()
  discern_cli_test(abstract.duplicate_column
    "abstract|${_abs}/duplicate_column.csv|--inputs|x|--output|y|-o|${_cli_out}/duplicate_column.json"
    EXPECT_RC 2 STDERR_REGEX "duplicate_column\\.csv:1: field 'x'" ABSENT_FILE ${_cli_out}/duplicate_column.json)
  # A UTF-8 byte order mark before the header (as some spreadsheet programs write it) is dropped.
  discern_cli_test(abstract.bom_header
    "abstract|${_abs}/bom_header.csv|--inputs|x|--output|y|-o|${_cli_out}/bom_header.json"
    EXPECT_RC 0 STDOUT_REGEX "samples +.*bom_header\\.csv: 4 points, 1 inputs" FILE ${_cli_out}/bom_header.json FILE_REGEX "regions")
  discern_cli_test(abstract.missing_file
    "abstract|${_abs}/no_such.csv|--inputs|x|--output|y|-o|${_cli_out}/no_such.json"
    EXPECT_RC 2 STDERR_REGEX "no_such\\.csv" ABSENT_FILE ${_cli_out}/no_such.json)
  discern_cli_test(abstract.help "abstract|--help" EXPECT_RC 0
    STDOUT_REGEX "--inputs.*--output.*--norm.*--lipschitz.*--delta-q.*--pieces.*--resolution.*--one-shot")
  # The same data with the certified shift refined up to 16 regions (with and without each
  # region's own L), and with Prop. 2's sigma: the sandwich holds at every evaluated point.
  foreach(_variant IN ITEMS "refined|--max-regions|16" "local|--max-regions|16|--local-lipschitz" "prop2|--shift|prop2")
    string(FIND "${_variant}" "|" _bar)
    string(SUBSTRING "${_variant}" 0 ${_bar} _name)
    math(EXPR _bar "${_bar} + 1")
    string(SUBSTRING "${_variant}" ${_bar} -1 _extra)
    add_test(NAME cli.abstract.xcosy_${_name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:discern> -DSAMPLES=${_abs}/xcosy_noise.csv
        -DPOINTS=${_abs}/xcosy_points.csv -DWORK=${_cli_out}/abstract_xcosy_${_name}
        "-DARGS=--inputs|a,b|--output|f|--eps-p|0.01|--delta-q|0.01|--pieces|3,3|--resolution|0.1|--margin|0.1|${_extra}"
        -P ${_abs}/abstract_eval.cmake)
    set_tests_properties(cli.abstract.xcosy_${_name} PROPERTIES TIMEOUT 180 LABELS cli)
  endforeach()
  discern_cli_test(abstract.informativeness
    "abstract|${_abs}/xcosy_noise.csv|--inputs|a,b|--output|f|--eps-p|0.01|--max-regions|8|-o|${_cli_out}/xcosy_info.json"
    EXPECT_RC 0 STDOUT_REGEX "shift .*certified.*informative +at the samples: band mean.*ratio.*domain covers [0-9.]+ % of the data box")
  discern_cli_test(abstract.bad_shift
    "abstract|${_abs}/xcosy_noise.csv|--inputs|a,b|--output|f|--shift|sigma|-o|${_cli_out}/bad_shift.json"
    EXPECT_RC 2 STDERR_REGEX "--shift" ABSENT_FILE ${_cli_out}/bad_shift.json)
  discern_cli_test(abstract.eval_missing_model "abstract|eval|${_cli_out}/no_model.json|${_abs}/sin_points.csv"
    EXPECT_RC 2 STDERR_REGEX "no_model\\.json")
endif()

# ---- `discern detect` and `discern invalidate` (tests/cli/discrimination) ---------------------
if(TARGET discern AND TARGET discern_discrimination)
  set(_dis ${CMAKE_CURRENT_SOURCE_DIR}/cli/discrimination)
  # scalar_pair.json: x+ = x + 1 (two regions) and x+ = x + 2, |w| <= 0.1, |v| <= 0.5: a common
  # behaviour of length T needs (T - 1)(1 - 0.2) <= 2, so T = 4 (by hand) for every option.
  foreach(_variant IN ITEMS "hull|bisect" "sos1|linear" "bigm|bisect")
    discern_unpack("${_variant}" _form _search)
    discern_cli_test(detect.scalar_${_form}_${_search}
      "detect|${_dis}/scalar_pair.json|--formulation|${_form}|--search|${_search}|--quiet"
      EXPECT_RC 0 STDOUT_REGEX "pair slow / fast: T = 4\n")
  endforeach()
  discern_cli_test(detect.json "detect|${_dis}/scalar_pair.json|--pair|0,1|--json|--quiet"
    EXPECT_RC 0 JSON_EXPECT "exit_code=0" STDOUT_REGEX "\"T\": 4,.*\"detected\": true.*\"vacuous\": false")
  # --explain: the witness of T - 1 = 3 and its tight families; the CSV has both trajectories.
  discern_cli_test(detect.explain
    "detect|${_dis}/scalar_pair.json|--explain|--witness-dir|${_cli_out}/detect_explain|--quiet"
    EXPECT_RC 0 STDOUT_REGEX "explain slow / fast: T = 4 set by [a-z ]+; tight rows at the witness of T - 1 = 3: domain"
    FILE ${_cli_out}/detect_explain/witness_0_1.csv FILE_REGEX "t,model,x,.*\n2,fast,")
  discern_cli_test(detect.explain_json
    "detect|${_dis}/scalar_pair.json|--explain|--witness-dir|${_cli_out}/detect_explain_json|--json|--quiet"
    EXPECT_RC 0 JSON_EXPECT "exit_code=0" STDOUT_REGEX "\"explain\": {.*\"horizon\": 3,.*\"witness_found\": true")
  # Beside T, the longest behaviour of each model inside its domain, by hand: slow (T - 1) 0.9
  # <= 100 gives 112 steps, fast (T - 1) 1.9 <= 100 gives 53; T = 4 is below: not vacuous.
  discern_cli_test(detect.scalar_transit "detect|${_dis}/scalar_pair.json|--quiet"
    EXPECT_RC 0 STDOUT_REGEX "pair slow / fast: T = 4\n  domain transit time [^\n]*: slow 112 steps, fast 53 steps\n")
  # identical_pair.json: x+ = x + 1 on [0, 100] twice: every T <= 112 has a common behaviour,
  # T = 113 exceeds both transit times (112): vacuous, the domain alone separates them.
  discern_cli_test(detect.identical_vacuous "detect|${_dis}/identical_pair.json|--quiet"
    EXPECT_RC 0 STDOUT_REGEX "pair one / other: T = 113 \\(vacuous: domain exhausted\\)\n")
  discern_cli_test(detect.identical_vacuous_json "detect|${_dis}/identical_pair.json|--json|--quiet"
    EXPECT_RC 0 JSON_EXPECT "exit_code=0" STDOUT_REGEX "\"T\": 113,.*\"vacuous\": true")
  discern_cli_test(detect.t_max_too_small "detect|${_dis}/scalar_pair.json|--t-max|3|--quiet"
    EXPECT_RC 0 STDOUT_REGEX "not distinguishable up to T_max = 3")
  discern_cli_test(detect.progress "detect|${_dis}/scalar_pair.json"
    EXPECT_RC 0 STDERR_REGEX "pair slow/fast T=4 infeasible")
  # Every MILP written as MPS; `discern solve` on the T = 4 file agrees (infeasible), T = 3 feasible.
  discern_cli_test(detect.export_mps
    "detect|${_dis}/scalar_pair.json|--formulation|sos1|--export-mps|${_cli_out}/detect_mps|--quiet"
    EXPECT_RC 0 FILE ${_cli_out}/detect_mps/detect_slow_fast_N2-1_T4_sos1.mps FILE_REGEX "SOS")
  discern_cli_test(detect.export_answers
    "detect|${_dis}/scalar_pair.json|--formulation|bigm|--export-mps|${_cli_out}/detect_answers|--quiet"
    EXPECT_RC 0 FILE ${_cli_out}/detect_answers/answers.csv
    FILE_REGEX "file,pair,tag,T,formulation,answer,by_propagation\ndetect_slow_fast_N2-1_T1_bigm\\.mps,slow/fast,N2-1,1,bigm,feasible,0\n")
  set_tests_properties(cli.detect.export_answers PROPERTIES FIXTURES_SETUP detect_answers)
  # The exported big-M MILPs solved by HiGHS and CBC (benchmarks/confirm): T = 4 infeasible,
  # T = 3 feasible with a point checked on the model. Without HiGHS the entry reports a skip.
  set(DISCERN_HIGHS "${PROJECT_SOURCE_DIR}/../shared/peers/highs/bin/highs" CACHE FILEPATH
      "The HiGHS program, a peer for the confirmation of exported MILPs")
  if(TARGET discern_confirm_exported AND EXISTS ${DISCERN_HIGHS})
    add_test(NAME bench.confirm_exported
      COMMAND discern_confirm_exported ${_cli_out}/detect_answers --highs ${DISCERN_HIGHS} --time-limit 60)
    set_tests_properties(bench.confirm_exported PROPERTIES FIXTURES_REQUIRED detect_answers LABELS bench
      PASS_REGULAR_EXPRESSION "T =   4: HiGHS infeasible at T, feasible at T - 1  \\(confirmed\\).*answers of discern refuted: 0")
  else()
    add_test(NAME bench.confirm_exported
      COMMAND ${CMAKE_COMMAND} -E echo "SKIP: HiGHS not found at ${DISCERN_HIGHS} (configure with -DDISCERN_HIGHS=<program>)")
    set_tests_properties(bench.confirm_exported PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: " LABELS bench)
  endif()
  set_tests_properties(cli.detect.export_mps PROPERTIES FIXTURES_SETUP detect_mps)
  discern_cli_test(detect.solve_exported_T4
    "solve|${_cli_out}/detect_mps/detect_slow_fast_N2-1_T4_sos1.mps|--json"
    EXPECT_RC 0 JSON_EXPECT "status=infeasible")
  discern_cli_test(detect.solve_exported_T3
    "solve|${_cli_out}/detect_mps/detect_slow_fast_N2-1_T3_sos1.mps|--feasibility|--verify|--json"
    EXPECT_RC 0 JSON_EXPECT "status=feasible|verified=ON")
  set_tests_properties(cli.detect.solve_exported_T4 cli.detect.solve_exported_T3
    PROPERTIES FIXTURES_REQUIRED detect_mps)
  # fast_trajectory.csv: y_t = 1 + 2t. "slow" needs x_0 in [0.5, 1.5] and x_2 in [4.5, 5.5]
  # with x_2 <= x_0 + 2.2: invalidated at t = 2 (not at t = 1); "fast" never.
  foreach(_mode IN ITEMS "--window|4" "--all-data")
    string(REPLACE "|" "_" _name "${_mode}")
    discern_cli_test(invalidate.scalar${_name}
      "invalidate|${_dis}/scalar_pair.json|${_dis}/fast_trajectory.csv|${_mode}|--quiet"
      EXPECT_RC 0 STDOUT_REGEX "slow: invalidated at t_max = 2: inconsistent dynamics\nfast: never invalidated")
  endforeach()
  # leaving_trajectory.csv: y_t = 95 + t leaves [0, 100] (|v| <= 0.5): steps 0-4 inside, 5 at the
  # edge, 6-7 outside. slow follows it and is dropped only as outside its domain (t = 6); fast
  # contradicts it inside the domain (t = 2, as for slow above).
  discern_cli_test(invalidate.leaving_domain
    "invalidate|${_dis}/scalar_pair.json|${_dis}/leaving_trajectory.csv|--all-data|--quiet"
    EXPECT_RC 0
    STDOUT_REGEX " 5 +1 +edge +0 dynamics +edge\n +6 +0 domain +outside.*slow: invalidated at t_max = 6: outside its domain\nfast: invalidated at t_max = 2: inconsistent dynamics")
  discern_cli_test(invalidate.leaving_domain_json
    "invalidate|${_dis}/scalar_pair.json|${_dis}/leaving_trajectory.csv|--json|--quiet"
    EXPECT_RC 0 JSON_EXPECT "exit_code=0" STDOUT_REGEX "\"reason\": \"domain\".*\"t_max\": 6")
  discern_cli_test(invalidate.json
    "invalidate|${_dis}/scalar_pair.json|${_dis}/fast_trajectory.csv|--json|--quiet"
    EXPECT_RC 0 JSON_EXPECT "exit_code=0|steps=10" STDOUT_REGEX "\"t_max\": 2")
  # Bad input: exit 2, the message names the file and the field (or line).
  discern_cli_test(detect.missing_field "detect|${_dis}/missing_field.json"
    EXPECT_RC 2 STDERR_REGEX "missing_field\\.json.*models\\[0\\]\\.regions\\[1\\]\\.A_lo")
  discern_cli_test(detect.bad_row "detect|${_dis}/bad_row.json"
    EXPECT_RC 2 STDERR_REGEX "bad_row\\.json.*models\\[1\\]\\.regions\\[0\\]\\.S\\[0\\]")
  discern_cli_test(detect.bad_noise "detect|${_dis}/bad_noise.json"
    EXPECT_RC 2 STDERR_REGEX "bad_noise\\.json.*models\\[0\\]\\.W")
  discern_cli_test(detect.syntax_error "detect|${_dis}/syntax_error.json"
    EXPECT_RC 2 STDERR_REGEX "syntax_error\\.json:4:")
  discern_cli_test(detect.missing_file "detect|${_cli_out}/no_models.json"
    EXPECT_RC 2 STDERR_REGEX "no_models\\.json")
  discern_cli_test(detect.bad_time_limit "detect|${_dis}/scalar_pair.json|--time-limit|-2"
    EXPECT_RC 2 STDERR_REGEX "--time-limit")
  discern_cli_test(invalidate.nan_time_limit
    "invalidate|${_dis}/scalar_pair.json|${_dis}/fast_trajectory.csv|--time-limit|nan"
    EXPECT_RC 2 STDERR_REGEX "--time-limit")
  discern_cli_test(detect.bad_pair "detect|${_dis}/scalar_pair.json|--pair|0,5"
    EXPECT_RC 2 STDERR_REGEX "--pair")
  discern_cli_test(invalidate.bad_number
    "invalidate|${_dis}/scalar_pair.json|${_dis}/bad_number.csv"
    EXPECT_RC 2 STDERR_REGEX "bad_number\\.csv:3: field 'y'")
  discern_cli_test(invalidate.missing_column
    "invalidate|${_dis}/scalar_pair.json|${_dis}/missing_column.csv"
    EXPECT_RC 2 STDERR_REGEX "missing_column\\.csv:1: field 'y'")
  discern_cli_test(invalidate.window_and_all_data
    "invalidate|${_dis}/scalar_pair.json|${_dis}/fast_trajectory.csv|--window|3|--all-data"
    EXPECT_RC 2)
endif()

# ---- `discern intent`, `discern generate-highway`, `discern abstract --plot` (tests/cli/intent) --
if(TARGET discern AND TARGET discern_discrimination)
  add_test(NAME cli.intent.report
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:discern> -DWORK=${_cli_out}/intent
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/intent/intent_report.cmake)
  set_tests_properties(cli.intent.report PROPERTIES TIMEOUT 900 LABELS cli)
  discern_cli_test(intent.help "intent|--help" EXPECT_RC 0
    STDOUT_REGEX "--data.*--regions.*--out.*--seed.*--split-states.*--dt")
  discern_cli_test(intent.missing_data "intent|--data|${_cli_out}/no_such_highd|--out|${_cli_out}/intent_none"
    EXPECT_RC 2 STDERR_REGEX "no_such_highd")
  discern_cli_test(intent.bad_number "intent|--data|${CMAKE_CURRENT_SOURCE_DIR}/apps/data/highd_bad|--out|${_cli_out}/intent_bad"
    EXPECT_RC 2 STDERR_REGEX "01_tracks\\.csv:3: field 'x'")
  discern_cli_test(intent.bad_regions "intent|--regions|0|--out|${_cli_out}/intent_r0" EXPECT_RC 2)
  add_test(NAME cli.identify.end_to_end
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:discern> -DWORK=${_cli_out}/identify
      -DBAD=${CMAKE_CURRENT_SOURCE_DIR}/apps/data/highd_bad -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/identify/identify.cmake)
  set_tests_properties(cli.identify.end_to_end PROPERTIES TIMEOUT 900 LABELS cli)
  # Under mpirun (OpenMPI, when discern is built with it): byte-identical outputs to one process.
  if(DISCERN_MPI)
    find_package(MPI COMPONENTS C QUIET)
  endif()
  # Not in a sanitizer build: OpenMPI's own allocations at MPI_Init are reported as leaks there.
  if(DISCERN_MPI AND MPI_C_FOUND AND MPIEXEC_EXECUTABLE AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    add_test(NAME cli.identify.mpi
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:discern> -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DWORK=${_cli_out}/identify_mpi
        -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/identify/identify_mpi.cmake)
    set_tests_properties(cli.identify.mpi PROPERTIES TIMEOUT 900 LABELS cli)
  else()
    add_test(NAME cli.identify.mpi COMMAND ${CMAKE_COMMAND} -E echo "SKIP: discern is built without MPI")
    set_tests_properties(cli.identify.mpi PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")
  endif()
  discern_cli_test(generate.no_out "generate-highway" EXPECT_RC 2)
  discern_cli_test(abstract.plot
    "abstract|${CMAKE_CURRENT_SOURCE_DIR}/cli/abstract/sin_noise.csv|--inputs|x|--output|y|--eps-p-column|eps_p|--pieces|4|-o|${_cli_out}/plot_sin.json|--plot|${_cli_out}/plot_sin"
    EXPECT_RC 0 STDOUT_REGEX "plot +.*slice_x\\.png"
    FILE ${_cli_out}/plot_sin/slice_x_slice.dat FILE_REGEX "# x f_lo_d f_up_d f_lo_pwa f_up_pwa\n[-0-9]")
  discern_cli_test(abstract.plot_bad_slice
    "abstract|${CMAKE_CURRENT_SOURCE_DIR}/cli/abstract/sin_noise.csv|--inputs|x|--output|y|-o|${_cli_out}/plot_bad.json|--plot|${_cli_out}/plot_bad|--slice|z=1"
    EXPECT_RC 2 STDERR_REGEX "--slice" ABSENT_FILE ${_cli_out}/plot_bad.json)
endif()

# ---- one command line across the subcommands (tests/cli/command_line, *.sh) -------------------
# Malformed input with its exit code and message, options checked with the option named and a
# readable range, warnings for options without effect, sizes refused up front, output files.
if(TARGET discern AND TARGET discern_discrimination)
  set(_cl ${CMAKE_CURRENT_SOURCE_DIR}/cli/command_line)
  set(_pair ${CMAKE_CURRENT_SOURCE_DIR}/cli/discrimination/scalar_pair.json)
  set(_sin ${CMAKE_CURRENT_SOURCE_DIR}/cli/abstract/sin_noise.csv)
  discern_cli_test(command_line.unknown_subcommand "bogus" EXPECT_RC 2
    STDERR_REGEX "unknown subcommand 'bogus'")
  # A Latin-1 NAME card: the answer is printed (min -x with x <= 3 by its bound and x <= 4 by its
  # row: objective -3), the name as U+FFFD.
  discern_cli_test(command_line.latin1_name_json "solve|${_cl}/latin1_name.mps|--json|--verify"
    EXPECT_RC 0 JSON_EXPECT "status=optimal|verified=ON" JSON_NEAR "objective=-3"
    STDOUT_REGEX "\"name\": \"CAF...\"")
  # Model JSON: each malformed file is refused naming the file and the key (exit 2).
  foreach(_case IN ITEMS "duplicate_key|models.0..regions.0..beta': duplicate key"
                         "unknown_key|models.1..state_bound': unknown field"
                         "unknown_region_key|models.1..regions.0..A_low': unknown field"
                         "number_out_of_range|number_out_of_range\\.json:10: .*out of the range of a double")
    discern_unpack("${_case}" _name _regex)  # (regex escapes do not survive the macro: '.')
    discern_cli_test(command_line.${_name} "detect|${_cl}/${_name}.json|--quiet" EXPECT_RC 2
      STDERR_REGEX "${_regex}" STDERR_NOT_REGEX "internal error")
  endforeach()
  discern_cli_test(command_line.model_is_folder "detect|${_cl}|--quiet" EXPECT_RC 2
    STDERR_REGEX "command_line: cannot open file: is a directory")
  # 1e300 next to 0 and 1 makes the Lemma 1 LP numerically hard: exit 4, the row named.
  discern_cli_test(command_line.csv_numerical
    "abstract|${_cl}/huge_value.csv|--inputs|x|--output|y|-o|${_cli_out}/huge_value.json"
    EXPECT_RC 4 STDERR_REGEX "numerical trouble: .*huge_value\\.csv:3: field 'y'"
    ABSENT_FILE ${_cli_out}/huge_value.json)
  discern_cli_test(command_line.export_mps_unwritable
    "detect|${_pair}|--quiet|--export-mps|${_cl}/latin1_name.mps/sub" EXPECT_RC 2
    STDERR_REGEX "latin1_name\\.mps/sub: field '--export-mps': cannot create folder")
  # Counts and noise bounds out of range: the option and a readable range.
  foreach(_case IN ITEMS "vehicles_zero|generate-highway|--vehicles|0|an integer >= 1"
                         "recordings_negative|generate-highway|--recordings|-1|an integer >= 1"
                         "pos_noise_negative|generate-highway|--pos-noise|-1|a finite number >= 0"
                         "threads_negative|detect|--threads|-3|an integer >= 0 .0: all cores., got '-3'"
                         "threads_huge|invalidate|--threads|1e400|an integer >= 0 .0: all cores., got '1e400'"
                         "window_zero|invalidate|--window|0|an integer >= 1"
                         "t_max_zero|intent|--t-max|0|an integer >= 1")
    discern_unpack("${_case}" _name _sub _option _value _regex)
    if(_sub STREQUAL "generate-highway")
      set(_args "generate-highway|-o|${_cli_out}/never_${_name}|${_option}|${_value}")
    elseif(_sub STREQUAL "invalidate")
      set(_args "invalidate|${_pair}|${CMAKE_CURRENT_SOURCE_DIR}/cli/discrimination/fast_trajectory.csv|${_option}|${_value}")
    elseif(_sub STREQUAL "intent")
      set(_args "intent|-o|${_cli_out}/never_${_name}|${_option}|${_value}")
    else()
      set(_args "${_sub}|${_pair}|${_option}|${_value}")
    endif()
    discern_cli_test(command_line.${_name} "${_args}" EXPECT_RC 2
      STDERR_REGEX "${_option}: expected ${_regex}" ABSENT_FILE ${_cli_out}/never_${_name})
  endforeach()
  # Sizes that cannot fit, refused before any work with an estimate.
  discern_cli_test(command_line.highway_too_large
    "generate-highway|-o|${_cli_out}/never_huge|--vehicles|1e8" EXPECT_RC 2
    STDERR_REGEX "--vehicles.*100000000 vehicles per recording need about .* GB .*--max-memory"
    ABSENT_FILE ${_cli_out}/never_huge)
  discern_cli_test(command_line.resolution_too_fine
    "abstract|${_sin}|--inputs|x|--output|y|-o|${_cli_out}/never_fine.json|--resolution|1e-7" EXPECT_RC 2
    STDERR_REGEX "--resolution 1e-07 on 1 inputs needs up to .* grid points .*--max-grid-points"
    ABSENT_FILE ${_cli_out}/never_fine.json)
  # Options without effect: a warning, the run unchanged.
  discern_cli_test(command_line.milp_options_on_lp "solve|${_demo}|--node-limit|5|--gap|0.1|--feasibility|--json"
    EXPECT_RC 0 JSON_EXPECT "status=optimal" JSON_NEAR "objective=27"
    STDERR_REGEX "--feasibility has no effect.*--node-limit has no effect.*--gap has no effect")
  discern_cli_test(command_line.scales_slice_unused
    "abstract|${_sin}|--inputs|x|--output|y|--eps-p-column|eps_p|-o|${_cli_out}/unused.json|--scales|2|--slice|x=1"
    EXPECT_RC 0 STDERR_REGEX "--scales has no effect without --scaling user.*--slice has no effect without --plot"
    FILE ${_cli_out}/unused.json)
  discern_cli_test(command_line.quiet_silences_warnings
    "solve|${_demo}|--node-limit|5|--quiet" EXPECT_RC 0 STDERR_NOT_REGEX "warning")
  # Each subcommand's help lists its own exit codes.
  discern_cli_test(command_line.detect_help_codes "detect|--help" EXPECT_RC 0
    STDOUT_REGEX "Exit codes:\n  0  every answer proven" STDOUT_NOT_REGEX "--verify|--feasibility")
  discern_cli_test(command_line.generate_help_codes "generate-highway|--help" EXPECT_RC 0
    STDOUT_REGEX "Exit codes:\n  0  the files are written" STDOUT_NOT_REGEX "  3  |  4  ")
  # Progress lines of a long stage at the default log level (here every millisecond), none with
  # --quiet.
  set(_fine "abstract|${_sin}|--inputs|x|--output|y|--eps-p-column|eps_p|--pieces|4|--resolution|0.0005|--progress-seconds|0.001")
  discern_cli_test(command_line.abstract_progress "${_fine}|-o|${_cli_out}/progress.json" EXPECT_RC 0
    STDERR_REGEX "\\[abstract +[0-9.]+ s\\] Alg. 3 with Alg. 2 \\(r = 0.0005\\)")
  discern_cli_test(command_line.abstract_progress_quiet "${_fine}|-o|${_cli_out}/progress_quiet.json|--quiet"
    EXPECT_RC 0 STDERR_NOT_REGEX "\\[abstract")
  discern_cli_test(command_line.highway_progress
    "generate-highway|-o|${_cli_out}/highway_progress|--vehicles|120|--progress-seconds|0.001" EXPECT_RC 0
    STDERR_REGEX "\\[generate-highway +[0-9.]+ s\\] recording 1")
  # abstract --json: one object with the summary.
  discern_cli_test(command_line.abstract_json
    "abstract|${_sin}|--inputs|x|--output|y|--eps-p-column|eps_p|--pieces|2|-o|${_cli_out}/abstract_json.json|--json"
    EXPECT_RC 0 JSON_EXPECT "regions=2|exit_code=0|mode=incremental|norm=inf"
    JSON_KEYS "lipschitz|theta|sigma|band|soundness|seconds|model|plots" FILE ${_cli_out}/abstract_json.json)
  # Output files (unique temporary names, an output that is an input), bytes that are not UTF-8,
  # unknown and duplicate keys in abstraction models, the exit codes of intent.
  add_test(NAME cli.command_line.output_files
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/output_files.sh $<TARGET_FILE:discern> ${PROJECT_SOURCE_DIR}
            ${_cli_out}/output_files)
  add_test(NAME cli.command_line.raw_bytes
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/raw_bytes.sh $<TARGET_FILE:discern> ${_demo} ${_cli_out}/raw_bytes)
  add_test(NAME cli.abstract.model_keys
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/abstract/model_keys.sh $<TARGET_FILE:discern> ${_sin}
            ${CMAKE_CURRENT_SOURCE_DIR}/cli/abstract/sin_points.csv ${_cli_out}/model_keys)
  add_test(NAME cli.intent.exit_codes
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/intent/intent_exit_codes.sh $<TARGET_FILE:discern>
            ${_cli_out}/intent_exit_codes)
  set_tests_properties(cli.command_line.output_files cli.command_line.raw_bytes cli.abstract.model_keys
    cli.intent.exit_codes PROPERTIES TIMEOUT 300 LABELS cli PASS_REGULAR_EXPRESSION ": ok")
endif()

# ---- the benchmark runner, on one small problem with the peers --------------------------------
if(TARGET discern_netlib_bench AND netlib IN_LIST DISCERN_MISSING_DATA_SETS)
  discern_data_skip(bench.netlib netlib)
elseif(TARGET discern_netlib_bench)
  add_test(NAME bench.netlib_afiro
    COMMAND discern_netlib_bench ${DISCERN_DATA_DIR}/netlib --filter "^(afiro|sc50a)$" --peers
            --time-limit 60)
  set_tests_properties(bench.netlib_afiro PROPERTIES TIMEOUT 300 LABELS bench
    PASS_REGULAR_EXPRESSION "solved \\(rel.err <= 1e-06 and verified\\): 2 / 2")
  add_test(NAME bench.netlib_subprocess
    COMMAND discern_netlib_bench ${DISCERN_DATA_DIR}/netlib --filter "^afiro$" --subprocess
            --time-limit 60)
  set_tests_properties(bench.netlib_subprocess PROPERTIES TIMEOUT 300 LABELS bench
    PASS_REGULAR_EXPRESSION "solved \\(rel.err <= 1e-06 and verified\\): 1 / 1")
endif()

# ---- the Python module: pytest (tests/python) ---------------------------------------------------
# One ctest entry per test file, run by the interpreter the module was built for (python/
# CMakeLists.txt), with the module of this build on PYTHONPATH. A sanitizer build has no module
# (the top-level CMakeLists.txt: an extension under ASan needs libasan preloaded), so these
# entries are registered only in the other builds. Files that read a shared test set carry its
# name as a data tag below; a missing set gives the visible skip of discern_data_skip, and a
# pytest skip (missing matplotlib, say) is reported by ctest as skipped ("SKIP: " reasons).
if(DISCERN_PYTHON_FOUND AND TARGET discern)
  set(_py_env "PYTHONPATH=${DISCERN_PYTHON_PATH}" "PYTHONDONTWRITEBYTECODE=1"
      "DISCERN_EXE=$<TARGET_FILE:discern>" "DISCERN_DATA_DIR=${DISCERN_DATA_DIR}"
      "DISCERN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  set(_py_data_tags "lp_netlib|netlib")
  file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(_file IN LISTS _py_tests)
    get_filename_component(_stem ${_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" _name "${_stem}")
    set(_set "")
    foreach(_tag IN LISTS _py_data_tags)
      discern_unpack("${_tag}" _tag_name _tag_set)
      if(_tag_name STREQUAL _name)
        set(_set ${_tag_set})
      endif()
    endforeach()
    if(_set AND _set IN_LIST DISCERN_MISSING_DATA_SETS)
      discern_data_skip(python.${_name} ${_set})
      continue()
    endif()
    add_test(NAME python.${_name}
      COMMAND ${DISCERN_PYTHON_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${_file})
    set_tests_properties(python.${_name} PROPERTIES ENVIRONMENT "${_py_env}" TIMEOUT 300 LABELS python
      SKIP_REGULAR_EXPRESSION "SKIP: ")
  endforeach()
  # The README's first Python line, exactly: the module of the build solves afiro.
  if(netlib IN_LIST DISCERN_MISSING_DATA_SETS)
    discern_data_skip(python.import_afiro netlib)
  else()
    add_test(NAME python.import_afiro
      COMMAND ${DISCERN_PYTHON_EXECUTABLE} -c
        "import discern; print(discern.solve('${DISCERN_DATA_DIR}/netlib/afiro.mps.gz').objective)")
    set_tests_properties(python.import_afiro PROPERTIES ENVIRONMENT "PYTHONPATH=${DISCERN_PYTHON_PATH}"
      LABELS python PASS_REGULAR_EXPRESSION "^-464\\.7531428")
  endif()
  # `cmake --install` puts the package where the interpreter finds it below the prefix.
  add_test(NAME python.install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/python_install
      -DPYTHON=${DISCERN_PYTHON_EXECUTABLE} -DBUILD_TYPE=$<CONFIG>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/python/install_check.cmake)
  set_tests_properties(python.install PROPERTIES TIMEOUT 300 LABELS "python;install")
elseif(TARGET discern)
  # One visible skip instead: the module is ${DISCERN_PYTHON_REASON}.
  add_test(NAME python COMMAND ${CMAKE_COMMAND} -E echo "SKIP: the Python module is ${DISCERN_PYTHON_REASON}")
  set_tests_properties(python PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: " LABELS python)
endif()

# ---- install + find_package(discern) from a downstream project --------------------------------
add_test(NAME install.downstream
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DDOWNSTREAM_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/downstream
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DBUILD_TYPE=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
set_tests_properties(install.downstream PROPERTIES TIMEOUT 600 LABELS install)
