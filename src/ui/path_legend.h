#pragma once
// The bur path's legend in a corner of the viewport (docs/method.md §41): a sample of each style
// the path is drawn in, in the renderer's colours and dashes, with its name.

#include <QWidget>

#include "render/renderer.h"

namespace vp {

class PathLegend : public QWidget {
    Q_OBJECT

  public:
    explicit PathLegend(QWidget* parent = nullptr);
    /// The colours, dashes and widths of the styles (RenderSettings::path…).
    void setStyles(const RenderSettings& settings);
    /// Whether the Done row (the part the robot has cut) is listed.
    void setShowsDone(bool shows);
    bool showsDone() const { return showsDone_; }
    /// The name a style is listed under.
    static QString styleName(PathStyle style);
    /// Where a style's sample line starts and ends, in the legend's coordinates (the first
    /// dash is drawn from its start). \pre the style is listed.
    QLine sampleLine(PathStyle style) const;
    QSize sizeHint() const override;

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    int rows() const { return showsDone_ ? kPathStyles : kPathStyles - 1; }

    RenderSettings styles_;
    bool showsDone_ = false;
};

}  // namespace vp
