#include "mesh/checksum.h"

#include <nettle/sha2.h>

#include <array>
#include <cstring>

namespace vp {

namespace {

class Sha256 {
  public:
    Sha256() { sha256_init(&context_); }
    void add(std::string_view bytes) {
        sha256_update(&context_, bytes.size(), reinterpret_cast<const uint8_t*>(bytes.data()));
    }
    // Little-endian whatever the host, so a checksum means the same on every machine.
    void addLittleEndian(uint64_t value, int bytes) {
        std::array<char, 8> out{};
        for (int k = 0; k < bytes; ++k) out[k] = char((value >> (8 * k)) & 0xff);
        add(std::string_view(out.data(), size_t(bytes)));
    }
    void addDouble(double value) {
        if (value == 0.0) value = 0.0;  // −0 == +0 as a coordinate
        uint64_t bits = 0;
        std::memcpy(&bits, &value, sizeof bits);
        addLittleEndian(bits, 8);
    }
    std::string hex() {
        std::array<uint8_t, SHA256_DIGEST_SIZE> digest{};
        sha256_digest(&context_, digest.size(), digest.data());
        static constexpr char kHexDigits[] = "0123456789abcdef";
        std::string out;
        out.reserve(2 * digest.size());
        for (uint8_t byte : digest) {
            out.push_back(kHexDigits[byte >> 4]);
            out.push_back(kHexDigits[byte & 0x0f]);
        }
        return out;
    }

  private:
    sha256_ctx context_;
};

}  // namespace

std::string sha256Hex(std::string_view bytes) {
    Sha256 hash;
    hash.add(bytes);
    return hash.hex();
}

std::string meshChecksum(const TriangleMesh& mesh) {
    Sha256 hash;
    hash.addLittleEndian(mesh.positions.size(), 8);
    hash.addLittleEndian(mesh.triangles.size(), 8);
    for (const Vec3& p : mesh.positions)
        for (int k = 0; k < 3; ++k) hash.addDouble(p[k]);
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) hash.addLittleEndian(uint32_t(t[k]), 4);
    return hash.hex();
}

}  // namespace vp
