// The moving view's surface: the colour lit at the corners (moving_lighting.geom). Depth
// peeling as in mesh.frag.
in vec4 litColour;

uniform bool peelLayer;
uniform sampler2D peeledDepth;

layout(location = 0) out vec4 fragColour;

void main() {
    if (peelLayer && gl_FragCoord.z <= texelFetch(peeledDepth, ivec2(gl_FragCoord.xy), 0).r)
        discard;
    fragColour = litColour;
}
