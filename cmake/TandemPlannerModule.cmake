# tandem_planner_module(NAME [USES module...] [PRIVATE libs...] SOURCES ...)
#
# One room of the planner: an OBJECT library tandem_planner_NAME built from
# planner/src/NAME/, whose public headers are planner/include/tandem/planner/NAME/.
# It compiles against a view of the planner's headers that holds only its own
# folder and the folders of the modules it USES (and theirs, transitively):
# symbolic links under the build tree, so an include of any other module's
# header is "No such file or directory". Each module also sees twin and Eigen.
#
# The property TANDEM_PLANNER_CLOSURE on tandem_planner_NAME lists NAME and
# every module it uses, lowest first: what a test of NAME links
# (tandem_planner_link_modules).
function(tandem_planner_module name)
  cmake_parse_arguments(ARG "" "" "USES;PRIVATE;SOURCES" ${ARGN})
  set(closure "")
  foreach(dep IN LISTS ARG_USES)
    if(NOT TARGET tandem_planner_${dep})
      message(FATAL_ERROR "planner module '${name}' uses '${dep}', which is not defined before it")
    endif()
    get_target_property(dep_closure tandem_planner_${dep} TANDEM_PLANNER_CLOSURE)
    list(APPEND closure ${dep_closure})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  list(APPEND closure ${name})

  set(view ${CMAKE_CURRENT_BINARY_DIR}/include_view/${name})
  file(REMOVE_RECURSE ${view})
  file(MAKE_DIRECTORY ${view}/tandem/planner)
  foreach(visible IN LISTS closure)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/include/tandem/planner/${visible}
         ${view}/tandem/planner/${visible} SYMBOLIC)
  endforeach()

  add_library(tandem_planner_${name} OBJECT ${ARG_SOURCES})
  set_target_properties(tandem_planner_${name} PROPERTIES TANDEM_PLANNER_CLOSURE "${closure}")
  target_include_directories(tandem_planner_${name} PUBLIC ${view})
  target_link_libraries(tandem_planner_${name} PUBLIC tandem_twin Eigen3::Eigen
                        PRIVATE tandem_warnings ${ARG_PRIVATE})
endfunction()

# tandem_planner_module_headers(TARGET MODULE)
# Compiles TARGET against MODULE's view of the planner's headers (and twin
# and Eigen) without linking any planner objects: for a static library of
# test support whose planner symbols the test executable that links it
# provides (tandem_planner_link_modules).
function(tandem_planner_module_headers target module)
  if(NOT TARGET tandem_planner_${module})
    message(FATAL_ERROR "${target}: no planner module '${module}'")
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_BINARY_DIR}/planner/include_view/${module})
  target_link_libraries(${target} PUBLIC tandem_twin Eigen3::Eigen)
endfunction()

# tandem_planner_link_modules(TARGET MODULE)
# Links TARGET (a test) with MODULE's objects and those of every module it
# uses, and the libraries those modules link, and compiles it against
# MODULE's view of the headers: a test sees exactly what the module it tests
# may see. TARGET must not also link tandem_planner (the same objects twice).
function(tandem_planner_link_modules target module)
  tandem_planner_module_headers(${target} ${module})
  get_target_property(closure tandem_planner_${module} TANDEM_PLANNER_CLOSURE)
  foreach(m IN LISTS closure)
    target_sources(${target} PRIVATE $<TARGET_OBJECTS:tandem_planner_${m}>)
    get_target_property(libs tandem_planner_${m} LINK_LIBRARIES)
    target_link_libraries(${target} PRIVATE ${libs})
  endforeach()
endfunction()
