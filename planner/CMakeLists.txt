find_library(TANDEM_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
tandem_add_module(planner
  SOURCES
    src/alignment.cpp
    src/arm_checker.cpp
    src/body_boxes.cpp
    src/cartesian_path.cpp
    src/collision_aware_ik.cpp
    src/collision_checker.cpp
    src/constraint_hierarchy.cpp
    src/dynamics.cpp
    src/effort_level.cpp
    src/gripper_grasps.cpp
    src/handle_grasps.cpp
    src/human_hand_grasps.cpp
    src/human_model.cpp
    src/ik_sweep.cpp
    src/joint_path.cpp
    src/kinematic_chain.cpp
    src/knowledge_cache.cpp
    src/human_maps.cpp
    src/make_accessible.cpp
    src/place.cpp
    src/hide.cpp
    src/hold_in_space.cpp
    src/show.cpp
    src/give.cpp
    src/mesh_queries.cpp
    src/mightability_grid.cpp
    src/mightability_map.cpp
    src/mightability_update.cpp
    src/motion_planner.cpp
    src/never_colliding.cpp
    src/numeric_ik.cpp
    src/object_knowledge.cpp
    src/panda_ik.cpp
    src/payload_margin.cpp
    src/plan_annotations.cpp
    src/planner.cpp
    src/robot_model.cpp
    src/robot_workspace.cpp
    src/sight_lines.cpp
    src/simultaneous_grasps.cpp
    src/pick_place_motion.cpp
    src/pregrasp_posture.cpp
    src/pregrasp_setup.cpp
    src/pregrasp_rotate.cpp
    src/pregrasp_turning.cpp
    src/pivot_path.cpp
    src/pivot_reach.cpp
    src/space_orientations.cpp
    src/stable_placements.cpp
    src/time_parametrization.cpp
    src/visibility_reference.cpp
    src/visibility_score.cpp
  PUBLIC tandem_twin Eigen3::Eigen
  PRIVATE ${TANDEM_OMPL_LIBRARY})
# OMPL 1.5 exports no target, and its OMPL_LIBRARIES also names Boost's
# development symlinks (libboost_serialization.so, …) that Debian ships only
# in the -dev packages; libompl.so carries its own Boost dependencies, so only
# it is linked. Its headers stay private to the planner (motion_planner.cpp),
# and only OMPL's own include directory is added: the package's list also
# names /usr/include, which must not become -isystem.
target_include_directories(tandem_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
