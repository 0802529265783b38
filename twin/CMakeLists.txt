tandem_add_module(twin
  SOURCES
    src/asset_resolver.cpp
    src/convex_hull.cpp
    src/convex_mesh_faces.cpp
    src/convex_mesh_hull.cpp
    src/convex_mesh_proof.cpp
    src/egl_context.cpp
    src/framebuffer.cpp
    src/gl_check.cpp
    src/gl_programs.cpp
    src/gpu_mesh.cpp
    src/human_body.cpp
    src/id_atlas.cpp
    src/input_error.cpp
    src/mesh.cpp
    src/mesh_loader.cpp
    src/placement_check.cpp
    src/png_io.cpp
    src/render_camera.cpp
    src/renderer_egl.cpp
    src/robot_description.cpp
    src/scenario_loader.cpp
    src/scene.cpp
    src/urdf_loader.cpp
    src/world.cpp
    src/world_build.cpp
    src/world_physical_hold.cpp
    src/world_query.cpp
    src/world_query_parts.cpp
    src/world_query_tree.cpp
    src/yaml_reader.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:tandem_bullet> urdfdom::urdfdom_model assimp::assimp yaml-cpp PNG::PNG
          OpenGL::EGL OpenGL::OpenGL)
