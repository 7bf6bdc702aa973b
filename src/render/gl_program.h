#pragma once
// A linked GLSL program built from the embedded shader files. Internal to the renderer.

#include <Eigen/Core>
#include <initializer_list>

#include "gl_functions.h"

namespace vp::gl {

class Program {
  public:
    /// Compiles `vertexFile`, the concatenation of `fragmentFiles` and, when given,
    /// `geometryFile` (each prefixed with the GLSL 3.30 core version line, and with
    /// `#define FACE_INDEX_STAGE` when there is a geometry stage) and links them.
    /// \throw RenderError naming the file and quoting the driver's log.
    Program(const Functions& gl, const char* vertexFile,
            std::initializer_list<const char*> fragmentFiles, const char* geometryFile = nullptr);
    /// The same with a geometry stage of several files (e.g. lighting.glsl before its own).
    Program(const Functions& gl, const char* vertexFile,
            std::initializer_list<const char*> fragmentFiles,
            std::initializer_list<const char*> geometryFiles);
    ~Program();
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    /// Makes the program current.
    void use() const { gl_.UseProgram(id_); }
    void set(const char* name, int value) const;
    void set(const char* name, float value) const;
    void set(const char* name, const Eigen::Vector2f& value) const;
    void set(const char* name, const Eigen::Vector3f& value) const;
    void set(const char* name, const Eigen::Vector4f& value) const;
    void set(const char* name, const Eigen::Matrix4f& value) const;
    /// A vec3 array uniform of `count` elements.
    void set(const char* name, const Eigen::Vector3f* values, int count) const;

  private:
    GLint location(const char* name) const { return gl_.GetUniformLocation(id_, name); }

    const Functions& gl_;
    GLuint id_ = 0;
};

}  // namespace vp::gl
