// The scan's surface (surface_colour.glsl), Phong-lit per pixel. In a transparent pass every
// fragment not behind the layer peeled last is discarded (front-to-back depth peeling).
in vec3 viewPosition;
in vec3 viewNormal;
in float scalarValue;

uniform float opacity;
uniform bool peelLayer;
uniform sampler2D peeledDepth;

layout(location = 0) out vec4 fragColour;

void main() {
    if (peelLayer && gl_FragCoord.z <= texelFetch(peeledDepth, ivec2(gl_FragCoord.xy), 0).r)
        discard;
    vec3 colour = surfaceColour(scalarValue, gl_PrimitiveID);
    vec3 lit = phong(toLinear(colour), viewPosition, viewNormal, gl_FrontFacing);
    fragColour = vec4(toDisplay(lit), surfaceAlpha(opacity, viewPosition, viewNormal));
}
