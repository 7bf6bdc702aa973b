#pragma once
// The status bar's line about the design (triangles, margin points, the margin's state and
// the update times): one line cut with "…" to the width it has, so that it never runs into the
// pointer readout beside it, with the whole text in its tooltip. Temporary messages
// (QStatusBar::showMessage) cover it while they last.

#include <QLabel>
#include <QString>

namespace vp {

class StatusLine : public QLabel {
  public:
    explicit StatusLine(QWidget* parent = nullptr);

    /// The whole text; the label shows as much of it as fits.
    void setFullText(const QString& text);
    const QString& fullText() const { return fullText_; }
    /// Any width: the line gives way to the widgets beside it.
    QSize minimumSizeHint() const override;

  protected:
    void resizeEvent(QResizeEvent* event) override;

  private:
    void elide();

    QString fullText_;
};

}  // namespace vp
