# tandem test on a directory: its *.yaml scenarios run in name order, YAML
# files without a top-level sequence: are skipped with a line saying so,
# other files and subdirectories are ignored; a failed expectation is named
# with its measured value; exit 1 when any scenario fails. Then one passing
# file without --out: exit 0, its output in a fresh directory under the
# system temp, named on the first line.
# Inputs: TANDEM (the executable), SOURCE (the source tree), DATA (tests/data),
# OUT (a scratch directory).
file(REMOVE_RECURSE "${OUT}")
set(in "${OUT}/in")
file(MAKE_DIRECTORY "${in}/sub")
file(READ "${SOURCE}/scenarios/place_on_box.yaml" place)
file(WRITE "${in}/b_place.yaml" "${place}")
string(REPLACE "max_top_tilt: \"5deg\",\n       held: false}" "max_top_tilt: \"5deg\",\n       held: true}" failing
       "${place}")
if(failing STREQUAL place)
  message(FATAL_ERROR "place_on_box.yaml changed: cannot add the failing expectation")
endif()
file(WRITE "${in}/c_fails.yaml" "${failing}")
file(WRITE "${in}/a_notes.yaml" "# not a scenario\nnotes: [one, two]\n")
file(WRITE "${in}/README.md" "sequence: not YAML by name\n")
file(WRITE "${in}/sub/d_nested.yaml" "${place}")

execute_process(COMMAND "${TANDEM}" test "${in}" --out "${OUT}/run" --asset-path "${SOURCE}/scenarios"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(NOT code EQUAL 1)
  message(FATAL_ERROR "expected exit code 1 (one scenario fails), got '${code}'\nstdout: ${out}\nstderr: ${err}")
endif()
foreach(pattern
    "skipping [^\n]*a_notes\\.yaml: not a scenario"
    "\\[1/2\\] [^\n]*b_place\\.yaml \\.\\.\\."
    "\\[1/2\\] b_place: pass in [0-9.]+ s \\(2/2 steps succeeded, 11/11 expectations met"
    "\\[2/2\\] [^\n]*c_fails\\.yaml \\.\\.\\."
    "\\[2/2\\] c_fails: FAIL in [0-9.]+ s \\(2/2 steps succeeded, 10/11 expectations met"
    "expectation failed: mug held: the gripper holds nothing, expected held"
    "\nb_place +pass +[0-9.]+ s +2/2 +11/11"
    "\nc_fails +FAIL +[0-9.]+ s +2/2 +10/11"
    "tandem test: 1 passed, 1 failed, 0 bad input of 2 scenarios")
  if(NOT out MATCHES "${pattern}")
    message(FATAL_ERROR "stdout does not match '${pattern}':\n${out}")
  endif()
endforeach()
if(out MATCHES "d_nested|README")
  message(FATAL_ERROR "a file outside the directory's *.yaml ran:\n${out}")
endif()
foreach(report "${OUT}/run/b_place/report.json" "${OUT}/run/c_fails/report.json")
  if(NOT EXISTS "${report}")
    message(FATAL_ERROR "missing ${report}")
  endif()
endforeach()
file(GLOB pictures "${OUT}/run/b_place/*.png")
if(pictures)
  message(FATAL_ERROR "pictures were written without --images: ${pictures}")
endif()

execute_process(COMMAND "${TANDEM}" test "${in}/b_place.yaml" --asset-path "${SOURCE}/scenarios"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "expected exit code 0, got '${code}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT out MATCHES "^tandem test: 1 scenario; output in ([^\n]*tandem-test-[^\n]*)\n")
  message(FATAL_ERROR "the first line does not name a temporary output directory:\n${out}")
endif()
set(temp_out "${CMAKE_MATCH_1}")
if(NOT EXISTS "${temp_out}/b_place/report.json")
  message(FATAL_ERROR "no report in ${temp_out}/b_place")
endif()
file(REMOVE_RECURSE "${temp_out}")
message(STATUS "ok")
