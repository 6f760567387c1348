# `discern abstract` then `discern abstract eval` (cmake -P with -D options):
#   EXE      the program
#   SAMPLES  the sample CSV;  POINTS  the CSV to evaluate at
#   ARGS     further arguments of `discern abstract`, separated by '|'
#   WORK     directory for the model and the output
# Checks: both exit 0, the model is written, every output row is finite and satisfies
# f_lo_pwa <= f_lo_d <= f_up_d <= f_up_pwa (the middle one within 1e-9, the soundness check's
# tolerance: where L is attained exactly, f_lo_d and f_up_d may meet and cross by one rounding).
cmake_minimum_required(VERSION 3.25)
string(REPLACE "|" ";" _args "${ARGS}")
file(MAKE_DIRECTORY "${WORK}")
set(_model "${WORK}/model.json")
set(_out "${WORK}/bounds.csv")
file(REMOVE "${_model}" "${_out}")

execute_process(COMMAND "${EXE}" abstract "${SAMPLES}" ${_args} -o "${_model}"
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _so ERROR_VARIABLE _se TIMEOUT 120)
message(STATUS "abstract: exit ${_rc}\n${_so}${_se}")
if(NOT _rc EQUAL 0 OR NOT EXISTS "${_model}")
  message(FATAL_ERROR "discern abstract failed (exit ${_rc})")
endif()
if(NOT _so MATCHES "preprocessed.*lipschitz.*regions.*theta.*sigma.*soundness +largest violation.*: ok.*time")
  message(FATAL_ERROR "the summary lacks a line")
endif()

execute_process(COMMAND "${EXE}" abstract eval "${_model}" "${POINTS}" -o "${_out}"
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _so ERROR_VARIABLE _se TIMEOUT 120)
message(STATUS "abstract eval: exit ${_rc}\n${_so}${_se}")
if(NOT _rc EQUAL 0 OR NOT EXISTS "${_out}")
  message(FATAL_ERROR "discern abstract eval failed (exit ${_rc})")
endif()

# awk: header check, then the sandwich on every row (last four columns).
execute_process(COMMAND awk -F, "
  NR == 1 { if ($(NF-3) != \"f_lo_pwa\" || $(NF-2) != \"f_lo_d\" || $(NF-1) != \"f_up_d\" || $NF != \"f_up_pwa\") { print \"bad header: \" $0; bad = 1 }; next }
  { rows++; a = $(NF-3); b = $(NF-2); c = $(NF-1); d = $NF;
    if (a !~ /^[-+0-9.eE]+$/ || b !~ /^[-+0-9.eE]+$/ || c !~ /^[-+0-9.eE]+$/ || d !~ /^[-+0-9.eE]+$/) { print \"row \" NR \" not finite: \" $0; bad = 1; next }
    if (!(a + 0 <= b + 0 && b + 0 <= c + 1e-9 && c + 0 <= d + 0)) { print \"row \" NR \" violates the sandwich: \" $0; bad = 1 } }
  END { print rows \" rows checked\"; if (rows == 0) bad = 1; exit bad }" "${_out}"
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _so)
message(STATUS "${_so}")
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "sandwich check failed")
endif()
