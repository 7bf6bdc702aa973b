// The moving view's shading (docs/method.md §40): the same colour and Phong light as
// mesh.frag, evaluated at the triangle's corners and interpolated across it (Gouraud), so a
// fragment costs a mix instead of the lighting. Passes the triangle through unchanged.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 vertexViewPosition[];
in vec3 vertexViewNormal[];
in float vertexScalar[];
out vec4 litColour;  // display space, alpha as surfaceAlpha

uniform float opacity;

void main() {
    // Counter-clockwise on screen is the front, as OpenGL decides for the fragments.
    vec2 a = gl_in[0].gl_Position.xy / gl_in[0].gl_Position.w;
    vec2 b = gl_in[1].gl_Position.xy / gl_in[1].gl_Position.w;
    vec2 c = gl_in[2].gl_Position.xy / gl_in[2].gl_Position.w;
    vec2 ab = b - a, ac = c - a;
    bool front = ab.x * ac.y - ab.y * ac.x > 0.0;
    for (int k = 0; k < 3; ++k) {
        vec3 colour = surfaceColour(vertexScalar[k], gl_PrimitiveIDIn);
        vec3 lit = phong(toLinear(colour), vertexViewPosition[k], vertexViewNormal[k], front);
        litColour = vec4(toDisplay(lit),
                         surfaceAlpha(opacity, vertexViewPosition[k], vertexViewNormal[k]));
        gl_Position = gl_in[k].gl_Position;
        gl_ClipDistance[0] = gl_in[k].gl_ClipDistance[0];  // the clip planes, as mesh.vert set them
        gl_ClipDistance[1] = gl_in[k].gl_ClipDistance[1];
        gl_PrimitiveID = gl_PrimitiveIDIn;
        EmitVertex();
    }
    EndPrimitive();
}
