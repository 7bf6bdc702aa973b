in vec3 viewPosition;
in vec3 viewNormal;
in vec3 colour;

layout(location = 0) out vec4 fragColour;

void main() {
    fragColour = vec4(toDisplay(phong(toLinear(colour), viewPosition, viewNormal, true)), 1.0);
}
