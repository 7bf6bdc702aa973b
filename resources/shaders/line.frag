// A line's colour; a dashed line (dashMm > 0) is drawn along the first half of every dashMm
// of its length and left out along the second.
in float alongMm;

uniform vec4 lineColour;  // display space; alpha < 1 for the hidden part of a line
uniform float dashMm;     // 0: solid

layout(location = 0) out vec4 fragColour;

void main() {
    if (dashMm > 0.0 && fract(alongMm / dashMm) >= 0.5) discard;
    fragColour = lineColour;
}
