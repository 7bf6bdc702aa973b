// libFuzzer target for one mesh reader, chosen at compile time by VP_FUZZ_READER
// (parseStl, parsePly or parseObj). Any exception but vp::IoError, any crash, leak or
// sanitizer report is a finding. Seed with tests/mesh/corpus.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const vp::TriangleMesh mesh = vp::VP_FUZZ_READER(bytes, "fuzz", {});
        vp::validateMesh(mesh);  // a successful parse must give a usable mesh
    } catch (const vp::IoError&) {
    }
    return 0;
}
