// The scan. Positions are relative to the mesh origin (kept small for float precision);
// modelView is rigid, so its rotation part transforms normals.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float scalar;  // per-vertex value of a colour map (0 when none)

uniform mat4 modelView;
uniform mat4 modelViewProjection;
// Clip planes (Renderer::setClipPlanes) in the mesh's coordinates: kept where dot(plane, p) ≥ 0.
uniform vec4 clipPlanes[2];

#ifdef FACE_INDEX_STAGE
out vec3 vertexViewPosition;
out vec3 vertexViewNormal;
out float vertexScalar;
#define viewPosition vertexViewPosition
#define viewNormal vertexViewNormal
#define scalarValue vertexScalar
#else
out vec3 viewPosition;
out vec3 viewNormal;
out float scalarValue;
#endif

// Depth peeling and picking compare depths across passes: the same vertex must land on the
// same depth in every pass.
invariant gl_Position;

void main() {
    viewPosition = (modelView * vec4(position, 1.0)).xyz;
    viewNormal = mat3(modelView) * normal;
    scalarValue = scalar;
    gl_Position = modelViewProjection * vec4(position, 1.0);
    gl_ClipDistance[0] = dot(clipPlanes[0], vec4(position, 1.0));
    gl_ClipDistance[1] = dot(clipPlanes[1], vec4(position, 1.0));
}
