#include "gl_program.h"

#include <string>
#include <vector>

#include "render_error.h"
#include "shader_sources.h"

namespace vp::gl {

namespace {

const char* source(const char* file) {
    const char* text = shaderSource(file);
    if (!text) throw RenderError(std::string("shader ") + file + " is not embedded");
    return text;
}

// A shader's compile status and a program's link status are read, logged and cleaned up alike
// (the GL entry points of both kinds share their signatures): on failure the object is deleted
// and the driver's log is thrown after `failure`.
void requireStatus(GLuint object, GLenum status, PFNGLGETSHADERIVPROC getStatus,
                   PFNGLGETSHADERINFOLOGPROC getLog, PFNGLDELETESHADERPROC remove,
                   const std::string& failure) {
    GLint ok = GL_FALSE;
    getStatus(object, status, &ok);
    if (ok) return;
    char log[4096] = {};
    getLog(object, sizeof log, nullptr, log);
    remove(object);
    throw RenderError(failure + ": " + log);
}

GLuint compile(const Functions& gl, GLenum stage, const std::vector<const char*>& files,
               bool geometryStage) {
    std::vector<const char*> texts = {
        geometryStage ? "#version 330 core\n#define FACE_INDEX_STAGE\n" : "#version 330 core\n"};
    std::string names;
    for (const char* f : files) {
        texts.push_back(source(f));
        names += (names.empty() ? "" : "+") + std::string(f);
    }
    const GLuint shader = gl.CreateShader(stage);
    gl.ShaderSource(shader, static_cast<GLsizei>(texts.size()), texts.data(), nullptr);
    gl.CompileShader(shader);
    requireStatus(shader, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog, gl.DeleteShader,
                  "shader " + names + " does not compile");
    return shader;
}

}  // namespace

Program::Program(const Functions& gl, const char* vertexFile,
                 std::initializer_list<const char*> fragmentFiles, const char* geometryFile)
    : Program(gl, vertexFile, fragmentFiles,
              geometryFile ? std::initializer_list<const char*>{geometryFile}
                           : std::initializer_list<const char*>{}) {}

Program::Program(const Functions& gl, const char* vertexFile,
                 std::initializer_list<const char*> fragmentFiles,
                 std::initializer_list<const char*> geometryFiles)
    : gl_(gl) {
    const bool geometry = geometryFiles.size() > 0;
    std::vector<GLuint> shaders;
    try {
        shaders.push_back(compile(gl, GL_VERTEX_SHADER, {vertexFile}, geometry));
        shaders.push_back(compile(gl, GL_FRAGMENT_SHADER, fragmentFiles, geometry));
        if (geometry) shaders.push_back(compile(gl, GL_GEOMETRY_SHADER, geometryFiles, true));
    } catch (...) {
        for (GLuint s : shaders) gl.DeleteShader(s);
        throw;
    }
    id_ = gl.CreateProgram();
    for (GLuint s : shaders) gl.AttachShader(id_, s);
    gl.LinkProgram(id_);
    for (GLuint s : shaders) gl.DeleteShader(s);
    requireStatus(id_, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog, gl.DeleteProgram,
                  std::string("program ") + vertexFile + " does not link");
}

Program::~Program() {
    gl_.DeleteProgram(id_);
}

void Program::set(const char* name, int value) const {
    gl_.Uniform1i(location(name), value);
}

void Program::set(const char* name, float value) const {
    gl_.Uniform1f(location(name), value);
}

void Program::set(const char* name, const Eigen::Vector2f& value) const {
    gl_.Uniform2f(location(name), value.x(), value.y());
}

void Program::set(const char* name, const Eigen::Vector3f& value) const {
    gl_.Uniform3f(location(name), value.x(), value.y(), value.z());
}

void Program::set(const char* name, const Eigen::Vector4f& value) const {
    gl_.Uniform4f(location(name), value.x(), value.y(), value.z(), value.w());
}

void Program::set(const char* name, const Eigen::Matrix4f& value) const {
    gl_.UniformMatrix4fv(location(name), 1, GL_FALSE, value.data());
}

void Program::set(const char* name, const Eigen::Vector3f* values, int count) const {
    gl_.Uniform3fv(location(name), count, values->data());
}

}  // namespace vp::gl
