# Test support: the fixtures tests share (headers in include/tandem_test/) and
# the test references that used to ship in the planner, one static library
# per layer so that the support respects the layering it tests:
#   tandem_test_support         twin only: scenes, meshes, arm configurations
#                               from the twin's forward kinematics;
#   tandem_test_support_motion  the motion module's view: the via-point joint
#                               path and the constant-speed timing;
#   tandem_test_support_human   the human module's view: the ray-cast
#                               visibility reference.
# The header-only fixtures that need a planner module (chain_sampling.hpp:
# kinematics, motion_fixtures.hpp: collision, pivot_fixtures.hpp: pregrasp,
# hold_fixtures.hpp: tasks, search_stages.hpp: search) compile only in a test
# whose module may see that module. The planner libraries link no planner
# objects: the test executable provides them (tandem_planner_link_modules).
add_library(tandem_test_support STATIC arm_fixtures.cpp)
target_include_directories(tandem_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tandem_test_support PUBLIC tandem_twin Eigen3::Eigen PRIVATE tandem_warnings)
# Tests find scenario assets and test data through these definitions.
target_compile_definitions(tandem_test_support PUBLIC TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           TANDEM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

add_library(tandem_test_support_motion STATIC motion/joint_path_reference.cpp)
tandem_planner_module_headers(tandem_test_support_motion motion)
target_link_libraries(tandem_test_support_motion PUBLIC tandem_test_support PRIVATE tandem_warnings)

add_library(tandem_test_support_human STATIC human/visibility_reference.cpp)
tandem_planner_module_headers(tandem_test_support_human human)
target_link_libraries(tandem_test_support_human PUBLIC tandem_test_support PRIVATE tandem_warnings)
