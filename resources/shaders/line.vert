// Polylines (margin, bur path) as screen-space ribbons of constant pixel width: each segment
// is a quad whose corners are pushed sideways by half the width, and half a width past its
// ends so consecutive segments overlap at the joints.
layout(location = 0) in vec3 position;  // this end of the segment, from the mesh origin
layout(location = 1) in vec3 other;     // the segment's other end
layout(location = 2) in float side;     // −1 or +1 across the segment
layout(location = 3) in float distanceMm;  // along the polyline from its first point

out float alongMm;

uniform mat4 modelView;
uniform mat4 projection;
uniform vec2 viewportSize;
uniform float widthPixels;
uniform float depthBiasMm;  // moves the line towards the eye so a line on the surface shows

vec4 clipPosition(vec3 p) {
    vec4 v = modelView * vec4(p, 1.0);
    v.xyz += normalize(-v.xyz) * depthBiasMm;
    return projection * v;
}

void main() {
    vec4 a = clipPosition(position);
    vec4 b = clipPosition(other);
    vec2 halfViewport = 0.5 * viewportSize;
    vec2 d = b.xy / b.w * halfViewport - a.xy / a.w * halfViewport;
    vec2 along = length(d) > 1e-6 ? normalize(d) : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x);
    vec2 offsetPixels = (side * across - along) * 0.5 * widthPixels;
    a.xy += offsetPixels / halfViewport * a.w;
    gl_Position = a;
    alongMm = distanceMm;
}
