#pragma once
// The check step (docs/method.md §8–11, §23): the removed depth over the prepared tooth as
// a colour map with its legend in mm, the removed volume, and the preparation's checks — closed,
// manifold, consistently oriented, self-intersections and depth accuracy from the core's
// report; and a cross-section along a line dragged over the viewport (cross_section_view.h).
// The map's range runs from 0 (blue) through the layer's depth (green) to twice it
// (red), so the aimed-at depth reads green and any excess stands out.

#include <QWidget>
#include <vector>

#include "colour_legend.h"

#include "design/preparation.h"
#include "design/preparation_report.h"

class QCheckBox;
class QLabel;

namespace vp {

class CrossSectionView;
class ViewportWidget;

/// The removed-depth map's legend: the ramp with its values in mm, drawn over the viewport.
class DepthLegend : public ColourLegend {
    Q_OBJECT

  public:
    explicit DepthLegend(QWidget* parent = nullptr);
    void setRange(double lowMm, double highMm);
    double highMm() const { return high_; }

  private:
    double high_ = 1.0;
};

class CheckPanel : public QWidget {
    Q_OBJECT

  public:
    /// The colour map goes to `viewport`, the legend over its top-left corner.
    explicit CheckPanel(ViewportWidget* viewport, QWidget* parent = nullptr);

    /// Whether the dentist asked for the check (the colour map ticked).
    bool isActive() const;
    void setActive(bool active);
    /// Checks the preparation shown in the viewport: `removedDepthMm` per vertex of
    /// layer.mesh (removedDepthPerVertex), `report` from PreparationReporter. Runs the
    /// core's self-intersection check of the layer. \pre the viewport shows layer.mesh.
    void showCheck(const PreparationLayer& layer, const LayerReport& report,
                   const std::vector<double>& removedDepthMm);
    /// No preparation to check (none shown, or it failed): map and legend go. `why` is shown
    /// while the check is ticked; unticked, the panel keeps saying how to start one.
    void clear(const QString& why);
    const DepthLegend* legend() const { return legend_; }
    CrossSectionView* crossSection() const { return section_; }
    QString checksText() const;
    /// Self-intersecting face pairs of the last check (−1 before one).
    int selfIntersectingPairs() const { return selfIntersections_; }

  signals:
    void activeChanged(bool active);

  private:
    ViewportWidget* viewport_;
    QCheckBox* active_;
    QLabel* checks_;
    DepthLegend* legend_;
    CrossSectionView* section_;
    int selfIntersections_ = -1;
};

}  // namespace vp
