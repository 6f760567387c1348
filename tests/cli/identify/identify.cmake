# End-to-end test of `discern intent --save-models` + `discern identify` (batch and --follow):
# the saved models identify a generated recording they were not learned from, no lane change
# wrongly (exit 0); the live feed, the same tracks file in frame order on standard input, prints
# the same verdict changes as the batch's 01_verdicts.csv; bad input exits 2 naming the file
# and leaves no output folder.
#   -DEXE=discern -DWORK=folder -DBAD=folder of a malformed highD recording
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK}")
function(run_ok what)
  execute_process(COMMAND "${EXE}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} exited with ${rc}:\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
run_ok("intent" intent --vehicles 24 --seed 3 --regions 2 --t-max 60 --time-limit 2 --no-figures --quiet
       --out "${WORK}/report" --save-models "${WORK}/models")
if(NOT EXISTS "${WORK}/models/models_N2.json")
  message(FATAL_ERROR "no models_N2.json written")
endif()
run_ok("generate-highway" generate-highway --out "${WORK}/data" --vehicles 6 --seed 11)
run_ok("identify" identify --models "${WORK}/models" --data "${WORK}/data" --out "${WORK}/out" --threads 2 --quiet)
message(STATUS "identify:\n${out}")
foreach(f 01_verdicts.csv 01_vehicles.csv summary.json summary.md)
  if(NOT EXISTS "${WORK}/out/${f}")
    message(FATAL_ERROR "missing ${f}")
  endif()
endforeach()
file(READ "${WORK}/out/01_vehicles.csv" vehicles)
if(vehicles MATCHES ",wrong," OR vehicles MATCHES ",unobserved,")
  message(FATAL_ERROR "a lane change identified wrongly or not observed:\n${vehicles}")
endif()
file(READ "${WORK}/out/summary.json" js)
string(JSON lane_changes GET "${js}" lane_changes)
if(NOT lane_changes EQUAL 4)
  message(FATAL_ERROR "summary.json: ${lane_changes} lane changes, the 6 generated vehicles make 4")
endif()

# --follow: the tracks in frame order through a pipe.
execute_process(COMMAND sh -c "(head -n 1 '${WORK}/data/01_tracks.csv'; tail -n +2 '${WORK}/data/01_tracks.csv' | sort -t, -s -k1,1n) | '${EXE}' identify --follow --models '${WORK}/models/models_N2.json'"
  RESULT_VARIABLE rc OUTPUT_VARIABLE live ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "identify --follow exited with ${rc}:\n${live}\n${err}")
endif()
if(NOT live MATCHES "# latency per frame \\(ms\\): median [0-9.]+, p99 [0-9.]+, max [0-9.]+")
  message(FATAL_ERROR "identify --follow printed no latency line:\n${live}")
endif()
string(REGEX REPLACE "#[^\n]*\n" "" live "${live}")
string(REGEX REPLACE "\n$" "" live "${live}")
string(REPLACE "\n" ";" live "${live}")
list(SORT live)
file(STRINGS "${WORK}/out/01_verdicts.csv" batch)
list(REMOVE_AT batch 0)
list(SORT batch)
if(NOT live STREQUAL batch)
  message(FATAL_ERROR "--follow and the batch differ:\nfollow: ${live}\nbatch:  ${batch}")
endif()

# Bad input: exit 2, the file named, no output folder.
execute_process(COMMAND "${EXE}" identify --models "${WORK}/no_models.json" --data "${WORK}/data" --out "${WORK}/none"
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no_models\\.json")
  message(FATAL_ERROR "missing models: exit ${rc}, stderr: ${err}")
endif()
execute_process(COMMAND "${EXE}" identify --models "${WORK}/models" --data "${BAD}" --out "${WORK}/bad"
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "01_tracks\\.csv:3: field 'x'")
  message(FATAL_ERROR "malformed CSV: exit ${rc}, stderr: ${err}")
endif()
foreach(d none bad)
  if(EXISTS "${WORK}/${d}")
    message(FATAL_ERROR "an output folder ${d} was written on bad input")
  endif()
endforeach()
