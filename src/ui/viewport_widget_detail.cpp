// The viewport's interaction level of detail (docs/method.md §40): frames drawn while the view
// moves, the simplified copies made in the background and which of them fits the mesh shown.
#include <QTimer>
#include <algorithm>

#include "background_task.h"
#include "user_messages.h"
#include "viewport_widget.h"

namespace vp {

void ViewportWidget::beginInteraction() {
    interacting_ = true;
    if (renderer_) renderer_->setMoving(true);
    restTimer_->start();
    update();
}

// The view rests: the full mesh with multisampling, uploaded now if a drag held it back.
void ViewportWidget::settle() {
    interacting_ = false;
    if (renderer_) renderer_->setMoving(false);
    if (uploadPending_ && renderer_)
        uploadMesh();
    else
        update();
    emit rested();
}

int ViewportWidget::interactionFaces() const {
    return renderer_ ? renderer_->interactionFaces() : 0;
}

RenderStats ViewportWidget::renderStats() const {
    return renderer_ ? renderer_->stats() : RenderStats{};
}

bool ViewportWidget::extendsScan(const TriangleMesh& m) const {
    return mesh_ && m.positions.size() >= mesh_->positions.size() &&
           std::equal(mesh_->positions.begin(), mesh_->positions.end(), m.positions.begin());
}

// The copy is made on a pool thread from a shared copy of the mesh; a newer scan or preparation
// cancels it through its progress callback.
void ViewportWidget::startInteractionDetail(std::shared_ptr<const TriangleMesh> mesh,
                                            bool preparation) {
    if (!mesh || mesh->faceCount() < kInteractionMinFaces) return;
    auto cancel = cancelDetails_;
    auto detail = std::make_shared<InteractionDetail>();
    runInBackground(
        this,
        [mesh, cancel, detail] {
            *detail = makeInteractionDetail(*mesh, kInteractionFaces,
                                            [cancel](double) { return !*cancel; });
        },
        [this, mesh, cancel, detail, preparation](std::exception_ptr error) {
            if (error || *cancel) return;  // cancelled, or no copy: the full mesh is drawn
            if (preparation) {
                preparationDetail_ = detail;
                preparationDetailSource_ = mesh;
            } else {
                scanDetail_ = detail;
            }
            applyInteractionDetail();
            emit interactionDetailReady();
        });
}

// The copy for the mesh uploaded: the preparation's when it has the triangles the copy was made
// from, else the scan's over a mesh that keeps the scan's vertices first.
void ViewportWidget::applyInteractionDetail() {
    if (!renderer_ || !meshUploaded_ || uploadPending_) return;
    const TriangleMesh& shown = *shownMesh();
    const InteractionDetail* detail = nullptr;
    if (preparation_) {
        if (preparationDetail_ && preparationDetailSource_->triangles == preparation_->triangles)
            detail = preparationDetail_.get();
    } else if (scanDetail_ && extendsScan(shown)) {
        detail = scanDetail_.get();
    }
    makeCurrent();
    try {
        if (detail)
            renderer_->setInteractionMesh(
                detail->triangles, interactionRegions(shown, shownRegions(), detail->triangles));
        else
            renderer_->setInteractionMesh({}, {});
    } catch (const std::exception& e) {
        emit failed(tr("Showing the scan"), userMessage(e));
    }
    doneCurrent();
    update();
}

void ViewportWidget::updateInteractionRegions() {
    const bool copyKept = preparationDetail_ && renderer_->interactionFaces() > 0 &&
                          preparationDetailSource_->triangles == preparation_->triangles;
    if (!copyKept) {
        applyInteractionDetail();
        return;
    }
    makeCurrent();
    renderer_->setInteractionRegions(
        interactionRegions(*preparation_, preparationRegions_, preparationDetail_->triangles));
    doneCurrent();
}

}  // namespace vp
