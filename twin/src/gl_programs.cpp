// Both passes declare gl_Position invariant, so the colour and the id images
// rasterise the same triangles onto the same pixels.
#include "gl_programs.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace tandem::twin {

namespace {

constexpr const char* kColorVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;  // item frame, m
layout(location = 1) in vec3 a_normal;    // item frame, unit
uniform mat4 u_mvp;                       // clip from item
uniform mat3 u_R_W_item;                  // world from item, rotation only
out vec3 v_normal_W;
invariant gl_Position;  // colour and id passes must rasterise identically
void main() {
  gl_Position = u_mvp * vec4(a_position, 1.0);
  v_normal_W = u_R_W_item * a_normal;
}
)";

// Lambert with an ambient term, a headlight (towards the camera) and a fixed
// key light. Lit from both sides, so inward-wound source meshes still shade.
constexpr const char* kColorFragment = R"(#version 330 core
in vec3 v_normal_W;
uniform vec4 u_rgba;
uniform vec3 u_to_headlight_W;  // unit, world
uniform vec3 u_to_key_W;        // unit, world
out vec4 frag_color;
void main() {
  vec3 n = normalize(v_normal_W);
  if (!gl_FrontFacing) n = -n;
  float light = 0.22 + 0.58 * max(dot(n, u_to_headlight_W), 0.0)
                     + 0.35 * max(dot(n, u_to_key_W), 0.0);
  frag_color = vec4(min(u_rgba.rgb * light, vec3(1.0)), u_rgba.a);
}
)";

constexpr const char* kIdVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_mvp;
invariant gl_Position;
void main() { gl_Position = u_mvp * vec4(a_position, 1.0); }
)";

// The id's four bytes go to R, G, B, A (least significant first). k/255 maps
// back to exactly k in an RGBA8 target, so decoding is exact (see id_atlas.hpp).
constexpr const char* kIdFragment = R"(#version 330 core
uniform uint u_id;
out vec4 frag_color;
void main() {
  frag_color = vec4(float(u_id & 0xFFu), float((u_id >> 8) & 0xFFu),
                    float((u_id >> 16) & 0xFFu), float(u_id >> 24)) / 255.0;
}
)";

GLuint compileShader(GLenum type, const char* source, const char* name) {
  const GLuint shader = glCreateShader(type);
  if (shader == 0) checkGl("glCreateShader");
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 2048> log{};
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error(std::string("Renderer: compiling shader ") + name + " failed (GL error " +
                             hexCode(glGetError()) + "): " + log.data());
  }
  return shader;
}

GLuint linkProgram(const char* vertex, const char* fragment, const char* name) {
  const GLuint vs = compileShader(GL_VERTEX_SHADER, vertex, name);
  GLuint fs = 0;
  try {
    fs = compileShader(GL_FRAGMENT_SHADER, fragment, name);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);  // flagged; freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 2048> log{};
    glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteProgram(program);
    throw std::runtime_error(std::string("Renderer: linking program ") + name + " failed (GL error " +
                             hexCode(glGetError()) + "): " + log.data());
  }
  return program;
}

}  // namespace

ColorProgram makeColorProgram() {
  ColorProgram p;
  p.program = linkProgram(kColorVertex, kColorFragment, "colour");
  p.mvp = glGetUniformLocation(p.program, "u_mvp");
  p.rotation = glGetUniformLocation(p.program, "u_R_W_item");
  p.rgba = glGetUniformLocation(p.program, "u_rgba");
  p.headlight = glGetUniformLocation(p.program, "u_to_headlight_W");
  p.key = glGetUniformLocation(p.program, "u_to_key_W");
  return p;
}

IdProgram makeIdProgram() {
  IdProgram p;
  p.program = linkProgram(kIdVertex, kIdFragment, "id");
  p.mvp = glGetUniformLocation(p.program, "u_mvp");
  p.id = glGetUniformLocation(p.program, "u_id");
  return p;
}

void setMvp(GLint mvp_location, const Eigen::Matrix4d& VP, const Pose& X_W_item) {
  const Eigen::Matrix4f mvp = (VP * X_W_item.matrix()).cast<float>();
  glUniformMatrix4fv(mvp_location, 1, GL_FALSE, mvp.data());  // Eigen is column-major, like GL
}

}  // namespace tandem::twin
