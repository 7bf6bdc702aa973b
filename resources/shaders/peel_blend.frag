// Adds one peeled layer under the layers in front of it (front-to-back "under" operator):
// the accumulation holds premultiplied colour in rgb and the remaining transmittance in alpha;
// blending is (DST_ALPHA, ONE) for colour and (ZERO, ONE_MINUS_SRC_ALPHA) for transmittance.
uniform sampler2D layer;

layout(location = 0) out vec4 fragColour;

void main() {
    vec4 c = texelFetch(layer, ivec2(gl_FragCoord.xy), 0);
    fragColour = vec4(c.rgb * c.a, c.a);
}
