// The bur path in the viewport: a layer's passes in their styles (docs/method.md §41), on the
// surface shown when asked, and the legend of the styles.
#include "app/preparation_plan.h"
#include "path_display.h"
#include "path_legend.h"
#include "viewport_widget.h"

namespace vp {

void ViewportWidget::setBurPath(std::vector<std::vector<Vec3>> polylines) {
    toolPath_ = LayerPath{};
    styledPath_.clear();
    legend_->hide();
    burPath_ = std::move(polylines);
    updateOverlays();
}

void ViewportWidget::setToolPath(LayerPath layer) {
    toolPath_ = std::move(layer);
    burPath_ =
        toolPath_.passes.empty() ? std::vector<std::vector<Vec3>>{} : passPolylines(toolPath_);
    pointsDone_ = 0;
    if (toolPath_.passes.empty()) bur_.reset();
    updateToolPath();
}

void ViewportWidget::setContactTrack(bool onSurface) {
    contactTrack_ = onSurface;
    updateToolPath();
}

void ViewportWidget::setPointsDone(std::size_t pointsDone) {
    pointsDone_ = pointsDone;
    updateToolPath();
}

void ViewportWidget::setBur(std::optional<BurShape> bur) {
    bur_ = bur;
    updateOverlays();
}

// The styled path, its cutting points on the surface shown when asked (the closest points on
// it, from a tree built once per mesh), and the legend.
void ViewportWidget::updateToolPath() {
    PathPlacement place;
    const TriangleMesh* surface = shownMesh();
    if (contactTrack_ && surface && !toolPath_.passes.empty()) {
        const std::shared_ptr<const TriangleMesh> shown = preparation_ ? preparation_
                                                          : cutScan_   ? cutScan_
                                                                       : mesh_;
        if (shown != contactMesh_) {
            contactTree_ = std::make_unique<ClosestPointTree>(*shown);
            contactMesh_ = shown;
        }
        place = [tree = contactTree_.get()](const Vec3& centre) {
            return tree->closest(centre).point;
        };
    }
    styledPath_ = styledLayerPath(toolPath_, pointsDone_, place);
    legend_->setShowsDone(pointsDone_ > 0);
    legend_->setVisible(!toolPath_.passes.empty());
    placeLegend();
    updateOverlays();
}

void ViewportWidget::placeLegend() {
    legend_->move(8, height() - legend_->height() - 8);
    legend_->raise();
}

}  // namespace vp
