#pragma once
// The margin step's proposal (docs/method.md §5, §26), under the margin points' status: the
// core proposes a whole margin on the labial face from the scan and its tooth frame, with its
// three distances shown and editable (cervical offset, incisal offset, the proximal turn from
// labial), optionally from one click on the labial face. A proposal replaces the margin points
// as one undoable edit; when the core cannot propose one its message says why and the points
// stay.

#include <QWidget>
#include <functional>
#include <optional>

#include "design/margin_proposal.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace vp {

class MarginPointsModel;
class ToothSurface;
class ViewportWidget;

class MarginProposalPanel : public QWidget {
    Q_OBJECT

  public:
    /// Proposals replace `points`; a click for one is picked in `viewport`.
    MarginProposalPanel(MarginPointsModel* points, ViewportWidget* viewport,
                        QWidget* parent = nullptr);

    /// Where the scan the proposal is made on comes from: null before a scan is open.
    void setSurfaceSource(std::function<const ToothSurface*()> surface) {
        surface_ = std::move(surface);
    }
    /// The distances shown (MarginProposalOptions without a click).
    MarginProposalOptions options() const;
    void setOptions(const MarginProposalOptions& options);
    /// Proposes a margin with the distances shown and, when given, the labial point it must
    /// contain; on success replaces the margin points (one undoable edit). False, with the core's
    /// message shown, when there is no scan or the core refuses.
    bool propose(const std::optional<Vec3>& click = std::nullopt);
    /// What the last proposal gave or why it failed.
    QString message() const;
    QPushButton* proposeButton() const { return propose_; }
    QPushButton* clickButton() const { return click_; }

  private:
    void setMessage(const QString& text, bool error);

    MarginPointsModel* points_;
    ViewportWidget* viewport_;
    std::function<const ToothSurface*()> surface_;
    QDoubleSpinBox* cervical_;
    QDoubleSpinBox* incisal_;
    QDoubleSpinBox* proximal_;
    QPushButton* propose_;
    QPushButton* click_;
    QLabel* message_;
};

}  // namespace vp
