// Picking pass: the face under each pixel; the depth attachment (32-bit float) holds its depth.
layout(location = 0) out int faceIndex;

void main() {
    faceIndex = gl_PrimitiveID;
}
