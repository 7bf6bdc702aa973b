// The scan's surface: mesh colour, the face's region colour (preparation / non-preparation
// area, SPEC.md §4) or a per-vertex scalar through the colour ramp (the Check step's removed
// depth, colour_ramp.h), Phong-lit. In a transparent pass every fragment not behind the layer
// peeled last is discarded (front-to-back depth peeling).
in vec3 viewPosition;
in vec3 viewNormal;
in float scalarValue;

uniform vec3 meshColour;
uniform float opacity;
uniform bool showRegions;
uniform usamplerBuffer faceRegions;  // one region per face, indexed by gl_PrimitiveID
uniform vec3 regionColours[3];       // [0] unused: region 0 keeps the mesh colour
uniform bool showScalars;            // the colour map replaces mesh and region colours
uniform vec2 scalarRange;            // values mapped to the ramp's ends
uniform vec3 rampColours[5];         // the ramp's stops at 0, 1/4, ..., 1 (display space)
uniform bool peelLayer;
uniform sampler2D peeledDepth;

layout(location = 0) out vec4 fragColour;

void main() {
    if (peelLayer && gl_FragCoord.z <= texelFetch(peeledDepth, ivec2(gl_FragCoord.xy), 0).r)
        discard;
    vec3 colour = meshColour;
    if (showScalars) {
        float x = 4.0 * clamp((scalarValue - scalarRange.x) / (scalarRange.y - scalarRange.x),
                              0.0, 1.0);
        int i = min(int(x), 3);
        colour = mix(rampColours[i], rampColours[i + 1], x - float(i));
    } else if (showRegions) {
        uint region = texelFetch(faceRegions, gl_PrimitiveID).r;
        if (region != 0u) colour = regionColours[region];
    }
    vec3 lit = phong(toLinear(colour), viewPosition, viewNormal, gl_FrontFacing);
    // A see-through surface grows opaque towards grazing angles, as glass and enamel do
    // (Schlick's Fresnel falloff, (1 − cos θ)^5): the outline stays readable, and a face seen
    // head-on keeps exactly the transparency the user set.
    float facing = abs(dot(normalize(viewNormal), normalize(-viewPosition)));
    float alpha = mix(opacity, 1.0, pow(1.0 - facing, 5.0));
    fragColour = vec4(toDisplay(lit), alpha);
}
