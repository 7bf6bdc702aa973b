#pragma once
// The legend of a colour map drawn over the viewport (the removed depth, the simulated cut's
// deviation, the undercuts' block-out, the enamel left): a title over the ramp standing upright,
// its high end on top, each of its stops labelled. One widget for every map, so they read alike.

#include <QString>
#include <QStringList>
#include <QWidget>

#include "render/renderer.h"

namespace vp {

class ColourLegend : public QWidget {
    Q_OBJECT

  public:
    /// Hidden until shown; lets the mouse through to the viewport under it.
    explicit ColourLegend(const QString& objectName, QWidget* parent = nullptr);

    /// `title` over `ramp`, its kColourRampStops stops labelled `labels` from the top (the
    /// ramp's high end) down; resizes to fit. \pre labels.size() == kColourRampStops.
    void setContents(const QString& title, ColourRampKind ramp, const QStringList& labels);
    const QString& title() const { return title_; }
    /// The labels as drawn, top to bottom.
    const QStringList& labels() const { return labels_; }
    QSize sizeHint() const override;

  protected:
    void paintEvent(class QPaintEvent* event) override;

  private:
    QString title_;
    ColourRampKind ramp_ = ColourRampKind::Sequential;
    QStringList labels_;
};

/// The labels of a ramp whose bottom (blue) end stands for `bottomMm` and top (red) end for
/// `topMm`, in even steps from the top down, in mm with `digits` decimals ("0.150 mm").
QStringList evenLabelsMm(double bottomMm, double topMm, int digits = 3);

}  // namespace vp
