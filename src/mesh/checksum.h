#pragma once
// SHA-256 digests, for recognising data again: the scan a calibration was made on, the path a
// plan checked. Behind this header so that the hash library (Nettle) stays in one .cpp.

#include <string>
#include <string_view>

#include "triangle_mesh.h"

namespace vp {

/// The SHA-256 digest (FIPS 180-4) of \p bytes as 64 lower-case hexadecimal digits, e.g.
/// sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad".
std::string sha256Hex(std::string_view bytes);

/// The checksum of a mesh's geometry: sha256Hex of its vertex count and face count (unsigned
/// 64-bit), every vertex's x, y, z (IEEE-754 binary64, −0 written as +0) and every face's three
/// vertex indices (signed 32-bit), all little-endian, in the mesh's order. Of the geometry, not
/// of the file: the same scan read from STL, from the binary PLY a project embeds, or from a
/// copy under another name has one checksum; any moved vertex or changed face changes it.
std::string meshChecksum(const TriangleMesh& mesh);

}  // namespace vp
