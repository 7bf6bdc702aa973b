#pragma once
// The scans the benches run on: the bundled ones in data/ and the dense 456k-face scan, which
// is too big to ship and lives in the shared data folder ($VENEERPREP_SHARED_DATA_DIR when set,
// else the folder configured at build time).

#include <cstdlib>
#include <string>

namespace vp::bench {

/// A file shipped in data/.
inline std::string dataFile(const std::string& name) {
    return std::string(VP_DATA_DIR) + "/" + name;
}

/// The bundled CBCT scan of tooth 11 and the example margin points drawn on it.
inline std::string bundledScan() {
    return dataFile("incisor_cbct_openfulljaw_p26_fdi11.stl");
}
inline std::string exampleMargin() {
    return dataFile("incisor_cbct_openfulljaw_p26_fdi11.margin.csv");
}

/// The dense scan (the subdivided fdi11 scan, in its frame: the example margin fits it too).
inline std::string denseScan() {
    const char* dir = std::getenv("VENEERPREP_SHARED_DATA_DIR");
    return std::string(dir ? dir : VP_SHARED_DATA_DIR) + "/incisor_dense456k_fdi11.stl";
}

}  // namespace vp::bench
