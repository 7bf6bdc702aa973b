// Vertical gradient behind the scan, slightly darker towards the corners.
in vec2 screen;

uniform vec3 topColour;
uniform vec3 bottomColour;

layout(location = 0) out vec4 fragColour;

void main() {
    vec3 colour = mix(bottomColour, topColour, screen.y);
    vec2 c = screen - 0.5;
    fragColour = vec4(colour * (1.0 - 0.35 * dot(c, c)), 1.0);
}
