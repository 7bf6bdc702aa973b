// One triangle covering the viewport, from gl_VertexID alone (no vertex buffer).
out vec2 screen;  // 0 … 1 across the viewport, y up

void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    screen = p;
    gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);
}
