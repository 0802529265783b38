tandem_add_module(twin
  SOURCES
    src/asset_resolver.cpp
    src/convex_hull.cpp
    src/convex_mesh_hull.cpp
    src/human_body.cpp
    src/input_error.cpp
    src/mesh.cpp
    src/mesh_loader.cpp
    src/placement_check.cpp
    src/png_io.cpp
    src/renderer_egl.cpp
    src/robot_description.cpp
    src/scenario_loader.cpp
    src/scenario_loader_checks.cpp
    src/scenario_loader_expectations.cpp
    src/scenario_loader_scene.cpp
    src/scenario_loader_sequence.cpp
    src/scene.cpp
    src/urdf_loader.cpp
    src/world.cpp
    src/world_build.cpp
    src/world_physical_hold.cpp
    src/world_query.cpp
    src/yaml_reader.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:tandem_bullet> urdfdom::urdfdom_model assimp::assimp yaml-cpp PNG::PNG
          OpenGL::EGL OpenGL::OpenGL)
