#pragma once
// The status bar's readout of what lies under the pointer (docs/method.md §5): the surface
// position in mm in the scan's (model) frame when over the scan, and over the preparation the
// local removed depth too. The point comes from the viewport's depth-buffer unprojection
// (docs/method.md §5), the same as a click: the picking pass is rendered once per camera or mesh
// change and each move then reads back one pixel, so the readout costs no full pick per move.
// Moves are coalesced (one readout per pass of the event loop) and skipped while a button is
// held, when the camera may be moving.

#include <QElapsedTimer>
#include <QObject>
#include <QPointF>
#include <QTimer>
#include <functional>
#include <optional>

#include "mesh/triangle_mesh.h"

class QLabel;

namespace vp {

class ViewportWidget;

class PointerReadout : public QObject {
    Q_OBJECT

  public:
    /// Removed depth (mm) at a point of the preparation shown, or none.
    using DepthAt = std::function<std::optional<double>(const Vec3&)>;
    /// Watches the viewport's mouse moves (turns on its mouse tracking); the text goes to
    /// `label` (a permanent widget of the status bar).
    PointerReadout(ViewportWidget* viewport, QLabel* label, DepthAt depthAt);

    /// The point shown, if the pointer is over the mesh.
    const std::optional<Vec3>& point() const { return point_; }
    /// Readouts done and their mean cost (pick + depth), ms, for reports.
    int readouts() const { return readouts_; }
    double meanReadoutMs() const { return readouts_ ? totalMs_ / readouts_ : 0.0; }

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void readOut();

    ViewportWidget* viewport_;
    QLabel* label_;
    DepthAt depthAt_;
    QTimer coalesce_;
    QPointF position_;
    bool inside_ = false;
    std::optional<Vec3> point_;
    int readouts_ = 0;
    double totalMs_ = 0.0;
};

}  // namespace vp
