// Phong reflection of one point light in camera space (SPEC.md §4): an ambient term, a
// Lambert diffuse term and a specular lobe (R·V)^shininess. Colours arrive in display (sRGB)
// space and are lit in linear space, so highlights and shading fall off as on a real surface.
uniform vec3 lightPosition;  // camera space, mm
uniform float ambientLevel;
uniform float diffuseLevel;
uniform float specularLevel;
uniform float shininess;

vec3 toLinear(vec3 c) {
    return pow(c, vec3(2.2));
}

vec3 toDisplay(vec3 c) {
    return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2));
}

// Two-sided: a back face (seen through a transparent tooth or inside an open scan) is lit
// with its normal turned towards the viewer.
vec3 phong(vec3 linearColour, vec3 position, vec3 normal, bool frontFacing) {
    vec3 n = normalize(frontFacing ? normal : -normal);
    vec3 v = normalize(-position);
    vec3 l = normalize(lightPosition - position);
    float lambert = max(dot(n, l), 0.0);
    float lobe = lambert > 0.0 ? pow(max(dot(reflect(-l, n), v), 0.0), shininess) : 0.0;
    return linearColour * (ambientLevel + diffuseLevel * lambert) + vec3(specularLevel * lobe);
}
