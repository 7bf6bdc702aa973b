// The scan's colour before lighting (display space): the mesh colour, the face's region
// colour (preparation / non-preparation area, SPEC.md §4) or a per-vertex scalar through the
// colour ramp (the Check step's removed depth, colour_ramp.h).
uniform vec3 meshColour;
uniform bool showRegions;
uniform usamplerBuffer faceRegions;  // one region per face, indexed by the primitive's index
uniform vec3 regionColours[3];       // [0] unused: region 0 keeps the mesh colour
uniform bool showScalars;            // the colour map replaces mesh and region colours
uniform vec2 scalarRange;            // values mapped to the ramp's ends
uniform vec3 rampColours[5];         // the ramp's stops at 0, 1/4, ..., 1 (display space)

vec3 surfaceColour(float scalarValue, int primitive) {
    vec3 colour = meshColour;
    if (showScalars) {
        float x = 4.0 * clamp((scalarValue - scalarRange.x) / (scalarRange.y - scalarRange.x),
                              0.0, 1.0);
        int i = min(int(x), 3);
        colour = mix(rampColours[i], rampColours[i + 1], x - float(i));
    } else if (showRegions) {
        uint region = texelFetch(faceRegions, primitive).r;
        if (region != 0u) colour = regionColours[region];
    }
    return colour;
}

// A see-through surface grows opaque towards grazing angles, as glass and enamel do (Schlick's
// Fresnel falloff, (1 − cos θ)^5): the outline stays readable, and a face seen head-on keeps
// exactly the transparency the user set.
float surfaceAlpha(float opacity, vec3 viewPosition, vec3 viewNormal) {
    float facing = abs(dot(normalize(viewNormal), normalize(-viewPosition)));
    return mix(opacity, 1.0, pow(1.0 - facing, 5.0));
}
