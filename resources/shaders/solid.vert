// Opaque overlay shapes (the picked points' spheres, the feed-axis arrow), instanced: each
// instance places and scales the shape and gives its colour.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 placement;  // xyz offset from the mesh origin, w scale
layout(location = 3) in vec3 instanceColour;

uniform mat4 modelView;
uniform mat4 projection;

out vec3 viewPosition;
out vec3 viewNormal;
out vec3 colour;

void main() {
    vec4 p = modelView * vec4(placement.xyz + placement.w * position, 1.0);
    viewPosition = p.xyz;
    viewNormal = mat3(modelView) * normal;
    colour = instanceColour;
    gl_Position = projection * p;
}
