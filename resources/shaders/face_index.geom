// Passes each triangle through unchanged and hands its index to the fragment shader. GLSL 1.50
// defines gl_PrimitiveID in a fragment shader without a geometry shader too, but some drivers
// (Mesa's softpipe) then draw nothing, so the mesh passes always run this stage.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 vertexViewPosition[];
in vec3 vertexViewNormal[];
in float vertexScalar[];
out vec3 viewPosition;
out vec3 viewNormal;
out float scalarValue;

void main() {
    for (int k = 0; k < 3; ++k) {
        gl_Position = gl_in[k].gl_Position;
        gl_ClipDistance[0] = gl_in[k].gl_ClipDistance[0];  // the clip planes, as mesh.vert set them
        gl_ClipDistance[1] = gl_in[k].gl_ClipDistance[1];
        viewPosition = vertexViewPosition[k];
        viewNormal = vertexViewNormal[k];
        scalarValue = vertexScalar[k];
        gl_PrimitiveID = gl_PrimitiveIDIn;
        EmitVertex();
    }
    EndPrimitive();
}
