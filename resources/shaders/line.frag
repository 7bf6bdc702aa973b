uniform vec4 lineColour;  // display space; alpha < 1 for the hidden part of a line

layout(location = 0) out vec4 fragColour;

void main() {
    fragColour = lineColour;
}
