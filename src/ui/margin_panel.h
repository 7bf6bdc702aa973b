#pragma once
// The margin step (docs/method.md §5–7): how the margin points are placed on the scan (click to
// add, drag to move, right-click or Delete to remove), how many there are, whether they give a
// margin and what is wrong with them (the core's message and the shape warnings, numbered from
// 1), and the step's actions: load a margin file, flip the preparation side. The points
// themselves are edited in the viewport.

#include <QString>
#include <QStringList>
#include <QWidget>

class QLabel;
class QPushButton;

namespace vp {

class MarginPanel : public QWidget {
    Q_OBJECT

  public:
    explicit MarginPanel(QWidget* parent = nullptr);

    /// Shows `points` margin points, the core's complaint about them (empty: they give a
    /// margin, or there are fewer than 3) and the shape warnings.
    void setMargin(int points, const QString& error, const QStringList& warnings);
    QString statusText() const;

  signals:
    void loadRequested();
    void flipRequested();

  private:
    QLabel* status_;
    QPushButton* flip_;
};

}  // namespace vp
