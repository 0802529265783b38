cmake_minimum_required(VERSION 3.25)  # policies NEW: quoted arguments are never variables
# Runs `TANDEM run SCENARIO --no-images --out OUT` (without --no-images when
# IMAGES is set; it must exit 0: every step
# succeeded and every expectation of the file held), then reads OUT/report.json
# and checks, for each object in OBJECTS (a ;-list), that its top vector in the
# world after the last step (steps[-1].world_after.objects.<name>.top_world,
# the object as it rests in the twin) has a z component of at least MIN_TOP_Z,
# i.e. the top is within acos(MIN_TOP_Z) of world up.
set(no_images --no-images)
if(IMAGES)
  set(no_images)
endif()
execute_process(COMMAND "${TANDEM}" run "${SCENARIO}" ${no_images} --out "${OUT}"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 280)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "tandem run exited ${code}\nstdout: ${out}\nstderr: ${err}")
endif()
file(READ "${OUT}/report.json" report)
string(JSON steps LENGTH "${report}" steps)
math(EXPR last "${steps} - 1")
foreach(object IN LISTS OBJECTS)
  string(JSON z GET "${report}" steps ${last} world_after objects "${object}" top_world 2)
  message(STATUS "${object}: top_world z = ${z} (at least ${MIN_TOP_Z})")
  if(z LESS MIN_TOP_Z)
    message(FATAL_ERROR "${object}'s top is tilted from world up: top_world z = ${z} < ${MIN_TOP_Z}")
  endif()
endforeach()
