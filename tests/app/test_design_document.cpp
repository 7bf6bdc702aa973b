// The design document without the window (app/design_document.h), on the bundled fdi11 scan
// and its example margin: a scan and a project read with every check before anything changes,
// the project assembled from the document and the steps' values, a simplified scan kept as PLY,
// the layers written to files.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/design_document.h"
#include "design/margin_points.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "mesh/simplification.h"

namespace vp {
namespace {

namespace fs = std::filesystem;

const std::string kScan = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl";
const std::string kMargin = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.margin.csv";

fs::path freshDirectory(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("vp_test_design_document_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

DesignSettings settings() {
    DesignSettings s;
    s.marginPoints = readMarginPoints(kMargin);
    s.depthMm = 0.3;
    s.layersMm = {0.3, 0.5};
    s.calibration = {{Vec3(1, 2, 3), Vec3(230, 1, -40)}};
    return s;
}

TEST(DesignDocument, OpensAScanAndAssemblesItsProject) {
    DesignDocument document;
    EXPECT_FALSE(document.project(settings()));  // no scan yet
    OpenedScan scan = DesignDocument::readScan(kScan);
    ASSERT_TRUE(scan.design);
    const size_t faces = scan.mesh->faceCount();
    document.openScan(std::move(scan), kScan, fs::absolute(kScan).string());
    EXPECT_EQ(document.scan()->faceCount(), faces);
    EXPECT_EQ(document.shownScanName(), "incisor_cbct_openfulljaw_p26_fdi11.stl");
    EXPECT_EQ(document.titleName(), "incisor_cbct_openfulljaw_p26_fdi11.stl");
    EXPECT_FALSE(document.modified());
    document.marginPoints().insert(0, Vec3(1, 2, 3));
    EXPECT_TRUE(document.modified());  // an edit after the history's clean state
    document.history().undo();
    EXPECT_FALSE(document.modified());

    document.setTooth(21);
    const std::optional<DesignProject> project = document.project(settings());
    ASSERT_TRUE(project);
    EXPECT_EQ(project->scanPath, fs::absolute(kScan).string());
    EXPECT_TRUE(project->embeddedScan.empty());
    EXPECT_EQ(project->fdiTooth, 21);
    EXPECT_EQ(project->marginPoints, settings().marginPoints);
    EXPECT_EQ(project->layersMm, settings().layersMm);
    EXPECT_EQ(project->calibration.size(), 1u);
}

TEST(DesignDocument, RefusesABadScanOrToothNamingThem) {
    EXPECT_THROW(DesignDocument::readScan(VP_DATA_DIR "/no_such_scan.stl"), IoError);
    try {
        requirePermanentTooth(19);
        FAIL() << "tooth 19 accepted";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("tooth 19 is no permanent FDI tooth"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_NO_THROW(requirePermanentTooth(48));
}

// A project saved, then read back: with the tooth it was made for, and refused (before anything
// changes) for another tooth given on opening.
TEST(DesignDocument, ReadsAProjectBackAndRefusesAnotherTooth) {
    const fs::path dir = freshDirectory("project");
    DesignDocument document;
    document.openScan(DesignDocument::readScan(kScan), kScan, fs::absolute(kScan).string());
    const std::string path = (dir / "design.vprep").string();
    writeProject(path, *document.project(settings()), false);
    document.saved(path);
    EXPECT_EQ(document.projectPath(), path);
    EXPECT_EQ(document.titleName(), "design.vprep");
    EXPECT_FALSE(document.modified());
    document.markChanged();
    EXPECT_TRUE(document.modified());

    OpenedProject opened = DesignDocument::readProject(path, 11);
    EXPECT_EQ(opened.project.marginPoints.size(), settings().marginPoints.size());
    DesignDocument reopened;
    reopened.openProject(opened, path, false);
    EXPECT_EQ(reopened.projectPath(), path);
    EXPECT_FALSE(reopened.modified());
    EXPECT_EQ(reopened.scan()->faceCount(), document.scan()->faceCount());
    EXPECT_EQ(opened.project.layersMm, settings().layersMm);  // left for the window's steps

    try {
        DesignDocument::readProject(path, 21);
        FAIL() << "tooth 21 accepted for a project of tooth 11";
    } catch (const InvalidInputError& e) {
        EXPECT_EQ(std::string(e.what()), "the project is for tooth 11, not tooth 21 as given");
    }
}

// A restored autosave belongs to the project it was saved as, and is unsaved.
TEST(DesignDocument, ARestoredAutosaveIsUnsavedAndBelongsToItsProject) {
    const fs::path dir = freshDirectory("autosave");
    DesignDocument document;
    document.openScan(DesignDocument::readScan(kScan), kScan, fs::absolute(kScan).string());
    DesignProject project = *document.project(settings());
    project.savedAs = (dir / "design.vprep").string();
    const std::string autosave = (dir / "autosave.vprep").string();
    writeProject(autosave, project, false);
    OpenedProject opened = DesignDocument::readProject(autosave);
    DesignDocument restored;
    restored.openProject(opened, autosave, true);
    EXPECT_EQ(restored.projectPath(), project.savedAs);
    EXPECT_TRUE(restored.modified());
}

// Once simplified, the design is on the simplified scan: the project carries it as PLY bytes
// that read back to the same mesh, named NAME_simplified.ply.
TEST(DesignDocument, KeepsASimplifiedScanInTheProjectAsPly) {
    DesignDocument document;
    document.openScan(DesignDocument::readScan(kScan), kScan, fs::absolute(kScan).string());
    SimplifyOptions options;
    options.targetFaces = int(document.scan()->faceCount() / 2);
    auto simplified =
        std::make_shared<const TriangleMesh>(simplifyMesh(*document.scan(), options).mesh);
    document.replaceScan(simplified, std::make_unique<ToothDesign>(*simplified));
    EXPECT_EQ(document.shownScanName(), "incisor_cbct_openfulljaw_p26_fdi11_simplified.ply");
    const DesignProject project = *document.project(settings());
    EXPECT_TRUE(project.scanPath.empty());
    EXPECT_EQ(project.scanName, "incisor_cbct_openfulljaw_p26_fdi11_simplified.ply");
    const TriangleMesh back = parsePly(project.embeddedScan, project.scanName);
    EXPECT_EQ(back.faceCount(), simplified->faceCount());
    EXPECT_EQ(back.positions, simplified->positions);
}

// The prepared layers as STL and PLY with their regions, named after the scan, from 1.
TEST(DesignDocument, WritesTheLayersNamedAfterTheScan) {
    const fs::path dir = freshDirectory("layers");
    DesignDocument document;
    OpenedScan scan = DesignDocument::readScan(kScan);
    scan.design->updateMargin(readMarginPoints(kMargin));
    const PreparationLayer layer = scan.design->preparation(0.3);
    document.openScan(std::move(scan), kScan, fs::absolute(kScan).string());
    document.setLayers({layer, layer});
    document.writeLayers(dir.string());
    for (int k : {1, 2}) {
        const std::string name =
            (dir / ("incisor_cbct_openfulljaw_p26_fdi11_layer" + std::to_string(k))).string();
        EXPECT_EQ(readMesh(name + ".stl").faceCount(), layer.mesh.faceCount());
        EXPECT_EQ(readMesh(name + ".ply").faceCount(), layer.mesh.faceCount());
    }
    document.clearLayers();
    EXPECT_TRUE(document.layers().empty());
}

}  // namespace
}  // namespace vp
