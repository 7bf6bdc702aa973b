#pragma once
// The design document the window edits (docs/method.md §5–11) with its edit history and its
// margin points: the scan and where it came from (a file, or bytes embedded in a project; once
// simplified, the simplified scan, kept in a project as PLY), the project file it was opened from
// or saved to, the tooth, the layers of the last "Prepare all layers" and whether anything is
// unsaved. Scans and projects are read with every check done before the document changes, so a
// refused file leaves the design as it was. The DesignProject that saving, the autosave and the
// report use is assembled here. Qt-free.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "edit_history.h"
#include "margin_point_list.h"
#include "project_file.h"
#include "tooth_design.h"

namespace vp {

/// A scan read and checked, with the design prepared on it.
struct OpenedScan {
    std::shared_ptr<const TriangleMesh> mesh;
    std::unique_ptr<ToothDesign> design;
};

/// A project read and checked, with its scan.
struct OpenedProject {
    DesignProject project;
    OpenedScan scan;
};

/// What the window's steps hold of the design that a project keeps besides the document.
struct DesignSettings {
    std::vector<Vec3> marginPoints;
    double depthMm = 0.0;
    std::vector<double> layersMm;
    PlanSettings plan;
    std::vector<PointPair> calibration;
    std::optional<ScanIdentity> calibrationScan;
};

/// \throw InvalidInputError when `fdiTooth` is no permanent FDI tooth (isPermanentFdiTooth),
/// naming it and the valid ranges.
void requirePermanentTooth(int fdiTooth);

class DesignDocument {
  public:
    DesignDocument() = default;
    DesignDocument(const DesignDocument&) = delete;
    DesignDocument& operator=(const DesignDocument&) = delete;

    /// Reads a scan (readMesh), checks it (validateMesh) and prepares its design.
    /// \throw IoError, InvalidInputError, TopologyError.
    static OpenedScan readScan(const std::string& path);
    /// Reads a project (readProject), checks its tooth (a permanent FDI tooth; `fdiTooth`
    /// when given), loads and checks its scan and prepares its design with the project's
    /// enamel model and depth by enamel.
    /// \throw IoError naming the file and the member at fault, InvalidInputError.
    static OpenedProject readProject(const std::string& path, std::optional<int> fdiTooth = {});

    /// The design on a scan opened as `fileName` (as the dentist named it; `scanPath` the
    /// same, absolute): no project, nothing unsaved, no layers.
    void openScan(OpenedScan scan, const std::string& fileName, const std::string& scanPath);
    /// The design of a project opened from `projectPath` (absolute), with its side and depth
    /// profile, or restored from an autosave (`restored`: the design then belongs to the
    /// project it was saved as, and is unsaved). Takes the design, the scan and the embedded
    /// scan bytes out of `opened`; the rest of opened.project stays for the window's steps.
    void openProject(OpenedProject& opened, const std::string& projectPath, bool restored);
    /// The design moved onto another scan (a simplification or its undo).
    void replaceScan(std::shared_ptr<const TriangleMesh> scan, std::unique_ptr<ToothDesign> design);

    /// The design on the open scan; null before a scan is open.
    ToothDesign* design() { return design_.get(); }
    const ToothDesign* design() const { return design_.get(); }
    /// The scan the design is on (simplified or as opened); null before one is open.
    const std::shared_ptr<const TriangleMesh>& scan() const { return scan_; }
    /// The scan as opened, before any simplification.
    const std::shared_ptr<const TriangleMesh>& openedScan() const { return openedScan_; }
    /// The scan's file as opened (or, embedded in a project, its name).
    const std::string& fileName() const { return fileName_; }
    /// The name of the scan shown: its file's, or NAME_simplified.ply once simplified.
    std::string shownScanName() const;
    /// The project file the design was last opened from or saved to, absolute; empty if none.
    const std::string& projectPath() const { return projectPath_; }
    /// The name the window's title shows: the project's file, else the scan's.
    std::string titleName() const;

    /// The design's one edit history: margin points, depth, profile, layers, side, tooth, the
    /// simplification, the Plan step's settings and the calibration table.
    EditHistory& history() { return history_; }
    const EditHistory& history() const { return history_; }
    /// The dentist's margin points, edited through the history.
    MarginPointList& marginPoints() { return marginPoints_; }
    const MarginPointList& marginPoints() const { return marginPoints_; }

    int fdiTooth() const { return fdiTooth_; }
    /// \pre requirePermanentTooth(fdiTooth) passed.
    void setTooth(int fdiTooth) { fdiTooth_ = fdiTooth; }

    /// The layers of the last "Prepare all layers", for the current design; empty once it
    /// changed.
    const std::vector<PreparationLayer>& layers() const { return layers_; }
    void setLayers(std::vector<PreparationLayer> layers) { layers_ = std::move(layers); }
    void clearLayers() { layers_.clear(); }
    /// Writes DIR/NAME_layerK.stl and .ply (with the regions) for every layer, K from 1, NAME
    /// the scan file's base name. \throw IoError.
    void writeLayers(const std::string& directory) const;

    /// The design as a project file holds it; nothing before a scan is open.
    std::optional<DesignProject> project(const DesignSettings& settings) const;

    /// A change the edit history does not show (a restored design, calibration pairs set
    /// from outside the Robot step, a change undone past the saved state).
    void markChanged() { unsavedChanges_ = true; }
    /// The design was saved as `path` (absolute): it is the project's file, nothing unsaved,
    /// the history's clean state.
    void saved(const std::string& path);
    /// Whether closing would lose work (the title's mark): a design with unsaved changes or
    /// edits after the history's clean state.
    bool modified() const { return design_ && (unsavedChanges_ || !history_.isClean()); }
    bool unsavedChanges() const { return unsavedChanges_; }

  private:
    EditHistory history_;
    MarginPointList marginPoints_{history_};
    std::unique_ptr<ToothDesign> design_;
    std::shared_ptr<const TriangleMesh> scan_;
    std::shared_ptr<const TriangleMesh> openedScan_;
    std::string fileName_;
    /// The scan as the project refers to it: its file, absolute, or (opened from a project
    /// that embeds it) its bytes.
    std::string scanPath_;
    std::string embeddedScan_;
    /// The simplified scan as PLY bytes, written once per simplification for the project.
    mutable std::pair<std::weak_ptr<const TriangleMesh>, std::string> simplifiedScan_;
    std::string projectPath_;
    int fdiTooth_ = 11;
    std::vector<PreparationLayer> layers_;
    bool unsavedChanges_ = false;
};

}  // namespace vp
