// Final image of a transparent pass: the peeled layers over the opaque scene behind them.
uniform sampler2D accumulated;
uniform sampler2D opaqueScene;

layout(location = 0) out vec4 fragColour;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 a = texelFetch(accumulated, p, 0);
    fragColour = vec4(a.rgb + a.a * texelFetch(opaqueScene, p, 0).rgb, 1.0);
}
