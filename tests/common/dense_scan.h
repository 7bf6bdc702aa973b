#pragma once
// The dense 456k-face scan is too large to ship in data/: it is read from the directory CMake's
// VENEERPREP_SHARED_DATA_DIR names; the tests that need it skip, naming the path, where it is
// absent.

#include <fstream>
#include <string>

namespace vp::test {

inline const std::string kDenseScan =
    std::string(VP_SHARED_DATA_DIR) + "/incisor_dense456k_fdi11.stl";

inline bool haveDenseScan() {
    return std::ifstream(kDenseScan).good();
}

}  // namespace vp::test
