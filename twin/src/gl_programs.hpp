#pragma once
// The renderer's two GLSL 3.30 programs and their uniforms: the shaded
// colour pass and the object-id pass. Private to the twin library.
#include <tandem/twin/types.hpp>

#include "gl_check.hpp"

namespace tandem::twin {

/// Lambert shading with an ambient term, a headlight and a fixed key light.
struct ColorProgram {
  GLuint program{0};
  GLint mvp{-1};        ///< mat4 u_mvp: clip from item
  GLint rotation{-1};   ///< mat3 u_R_W_item: world from item, rotation only
  GLint rgba{-1};       ///< vec4 u_rgba: the item's colour
  GLint headlight{-1};  ///< vec3 u_to_headlight_W: unit, world, towards the light
  GLint key{-1};        ///< vec3 u_to_key_W: unit, world, towards the light
};

/// Writes each item's id, least significant byte first, into RGBA8.
struct IdProgram {
  GLuint program{0};
  GLint mvp{-1};  ///< mat4 u_mvp: clip from item
  GLint id{-1};   ///< uint u_id: the item's id
};

/// Compile and link the programs in the current context and look up their
/// uniforms. Throw std::runtime_error with the GL info log on failure.
[[nodiscard]] ColorProgram makeColorProgram();
[[nodiscard]] IdProgram makeIdProgram();

/// Uploads VP · X_W_item (clip from item; double on the CPU, float only here)
/// to the mat4 uniform at `mvp_location` of the program in use.
void setMvp(GLint mvp_location, const Eigen::Matrix4d& VP, const Pose& X_W_item);

}  // namespace tandem::twin
