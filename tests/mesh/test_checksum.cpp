#include <gtest/gtest.h>

#include "mesh/checksum.h"

#include <string>

#include "mesh/mesh_io.h"
#include "test_helpers.h"

namespace vp {
namespace {

// The test vectors of FIPS 180-4's examples (NIST CSRC, "SHA256.pdf" and the long messages).
TEST(Checksum, Sha256MatchesTheStandardTestVectors) {
    EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(sha256Hex(std::string(1000000, 'a')),
              "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Checksum, Sha256ReadsEmbeddedZeroBytesAndTellsOneBitApart) {
    const std::string withZero("a\0b", 3);
    EXPECT_NE(sha256Hex(withZero), sha256Hex("ab"));
    std::string flipped = withZero;
    flipped[2] = 'c';
    EXPECT_NE(sha256Hex(withZero), sha256Hex(flipped));
    EXPECT_EQ(sha256Hex(withZero).size(), 64u);
}

// The expected digest is Python's hashlib.sha256 of struct.pack("<QQ", 3, 1) + the nine
// coordinates as "<3d" (−0 written as 0) + struct.pack("<3i", 0, 1, 2): the documented layout.
TEST(Checksum, MeshChecksumHashesTheDocumentedLittleEndianLayout) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1.5, -0.0, 0}, {0, 2.25, -3}};
    m.triangles = {{0, 1, 2}};
    EXPECT_EQ(meshChecksum(m), "62546d224bf3b4e3bb1e9cf6552a888cbeaced210cf414c1fc091fb66317b82a");
}

TEST(Checksum, MeshChecksumIsTheGeometryNotTheFileFormat) {
    const TriangleMesh scan = readMesh(test::dataPath("incisor_cbct_openfulljaw_p26_fdi11.stl"));
    const std::string ply = test::scratchPath("checksum_fdi11.ply");
    writePly(ply, scan);
    const std::string checksum = meshChecksum(scan);
    EXPECT_EQ(meshChecksum(readMesh(ply)), checksum);

    TriangleMesh moved = scan;
    moved.positions[1234].x() += 1e-9;  // one vertex by a nanometre
    EXPECT_NE(meshChecksum(moved), checksum);
    TriangleMesh turned = scan;
    std::swap(turned.triangles[7][0], turned.triangles[7][1]);  // one face flipped
    EXPECT_NE(meshChecksum(turned), checksum);
    EXPECT_NE(meshChecksum(readMesh(test::dataPath("incisor_cbct_openfulljaw_p26_fdi21.stl"))),
              checksum);
}

}  // namespace
}  // namespace vp
