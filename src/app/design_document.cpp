#include "design_document.h"

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>

#include "design/tooth_number.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

std::string fileNameOf(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

// The file name without its last extension, as the exported layers and the simplified scan's
// name use it.
std::string baseNameOf(const std::string& path) {
    return std::filesystem::path(path).stem().string();
}

// A mesh as binary PLY bytes (exact coordinates), through a temporary file.
std::string plyBytes(const TriangleMesh& mesh) {
    std::string name = (std::filesystem::temp_directory_path() / "veneerprep-scan-XXXXXX.ply");
    const int fd = mkstemps(name.data(), 4);
    if (fd < 0) throw IoError(name, "cannot create a temporary file for the simplified scan");
    close(fd);
    try {
        writePly(name, mesh);
        std::string bytes = readFileBytes(name);
        std::filesystem::remove(name);
        return bytes;
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(name, ignored);
        throw;
    }
}

}  // namespace

void requirePermanentTooth(int fdiTooth) {
    if (!isPermanentFdiTooth(fdiTooth))
        throw InvalidInputError("tooth " + std::to_string(fdiTooth) +
                                " is no permanent FDI tooth (11-18, 21-28, 31-38, 41-48)");
}

OpenedScan DesignDocument::readScan(const std::string& path) {
    auto mesh = std::make_shared<TriangleMesh>(readMesh(path));
    validateMesh(*mesh);
    auto design = std::make_unique<ToothDesign>(*mesh);
    return {std::move(mesh), std::move(design)};
}

OpenedProject DesignDocument::readProject(const std::string& path, std::optional<int> fdiTooth) {
    OpenedProject opened;
    DesignProject& project = opened.project;
    project = vp::readProject(path);
    if (!isPermanentFdiTooth(project.fdiTooth))
        throw InvalidInputError("the project's tooth " + std::to_string(project.fdiTooth) +
                                " is no permanent FDI tooth (11-18, 21-28, 31-38, 41-48)");
    if (fdiTooth && *fdiTooth != project.fdiTooth)
        throw InvalidInputError("the project is for tooth " + std::to_string(project.fdiTooth) +
                                ", not tooth " + std::to_string(*fdiTooth) + " as given");
    auto mesh = std::make_shared<TriangleMesh>(loadProjectScan(project, path));
    validateMesh(*mesh);
    opened.scan.design = std::make_unique<ToothDesign>(*mesh);
    opened.scan.mesh = std::move(mesh);
    try {
        opened.scan.design->setEnamelModel(project.enamel);
        opened.scan.design->setDepthByEnamel(project.depthByEnamelMm);
    } catch (const InvalidInputError& e) {
        throw IoError(path, std::string("/depth/byEnamelReserveMm: depth by enamel cannot be "
                                        "applied to the scan: ") +
                                e.what());
    }
    return opened;
}

void DesignDocument::openScan(OpenedScan scan, const std::string& fileName,
                              const std::string& scanPath) {
    design_ = std::move(scan.design);
    scan_ = openedScan_ = std::move(scan.mesh);
    fileName_ = fileName;
    scanPath_ = scanPath;
    embeddedScan_.clear();
    projectPath_.clear();
    layers_.clear();
    unsavedChanges_ = false;
}

void DesignDocument::openProject(OpenedProject& opened, const std::string& projectPath,
                                 bool restored) {
    DesignProject& project = opened.project;
    design_ = std::move(opened.scan.design);
    scan_ = openedScan_ = std::move(opened.scan.mesh);
    design_->setFlipped(project.flipped);
    design_->setZoneWeights(project.zoneWeights);
    fdiTooth_ = project.fdiTooth;
    scanPath_ = project.scanPath;
    embeddedScan_ = std::move(project.embeddedScan);
    fileName_ = scanPath_.empty() ? project.scanName : scanPath_;
    // A restored autosave belongs to the project it was saved as, and is saved nowhere yet.
    projectPath_ = restored ? project.savedAs : projectPath;
    layers_.clear();
    unsavedChanges_ = restored;
}

void DesignDocument::replaceScan(std::shared_ptr<const TriangleMesh> scan,
                                 std::unique_ptr<ToothDesign> design) {
    design_ = std::move(design);
    scan_ = std::move(scan);
    layers_.clear();
}

std::string DesignDocument::shownScanName() const {
    return scan_ && scan_ != openedScan_ ? baseNameOf(fileName_) + "_simplified.ply"
                                         : fileNameOf(fileName_);
}

std::string DesignDocument::titleName() const {
    return fileNameOf(projectPath_.empty() ? fileName_ : projectPath_);
}

void DesignDocument::writeLayers(const std::string& directory) const {
    const std::filesystem::path base = std::filesystem::path(directory) / baseNameOf(fileName_);
    for (size_t k = 0; k < layers_.size(); ++k) {
        const std::string name = base.string() + "_layer" + std::to_string(k + 1);
        writeStl(name + ".stl", layers_[k].mesh);
        writePly(name + ".ply", layers_[k].mesh, &layers_[k].regions);
    }
}

std::optional<DesignProject> DesignDocument::project(const DesignSettings& settings) const {
    if (!design_) return std::nullopt;
    DesignProject project;
    project.scanPath = scanPath_;
    project.scanName = fileNameOf(fileName_);
    project.embeddedScan = embeddedScan_;
    if (scan_ && scan_ != openedScan_) {
        // Simplified since it was opened: the design is on the simplified scan, which then
        // goes into the project, as binary PLY (exact coordinates).
        if (simplifiedScan_.first.lock() != scan_) simplifiedScan_ = {scan_, plyBytes(*scan_)};
        project.scanPath.clear();
        project.scanName = shownScanName();
        project.embeddedScan = simplifiedScan_.second;
    }
    project.fdiTooth = fdiTooth_;
    project.marginPoints = settings.marginPoints;
    project.flipped = design_->flipped();
    project.depthMm = settings.depthMm;
    project.zoneWeights = design_->preparationOptions().zoneWeights;
    project.depthByEnamelMm = design_->depthByEnamelMm();
    project.enamel = design_->enamelModel();
    project.layersMm = settings.layersMm;
    project.plan = settings.plan;
    project.calibration = settings.calibration;
    project.calibrationScan = settings.calibrationScan;
    return project;
}

void DesignDocument::saved(const std::string& path) {
    projectPath_ = path;
    unsavedChanges_ = false;
    history_.setClean();
}

}  // namespace vp
