#pragma once
// The VeneerPrep window: the viewport with the scan, the rendering panel, File → Open and drag
// and drop of scans, standard views, and undo/redo of every margin-point edit.

#include <QMainWindow>
#include <QString>
#include <exception>

class QComboBox;

namespace vp {

class MarginPointsModel;
class RenderPanel;
class ViewportWidget;

class MainWindow : public QMainWindow {
    Q_OBJECT

  public:
    explicit MainWindow(QWidget* parent = nullptr);

    /// Opens a scan (STL, PLY, OBJ); on failure keeps the current one and reports why.
    bool openFile(const QString& path);
    /// Which tooth the scan is, as an FDI number (default 11). On failure reports why.
    bool setTooth(int fdiTooth);

    ViewportWidget* viewport() const { return viewport_; }
    MarginPointsModel* marginPoints() const { return points_; }
    /// The last error shown to the user, empty when there was none.
    const QString& lastError() const { return lastError_; }

  signals:
    /// An error was reported to the user (also on stderr when the window is not interactive).
    void errorReported(const QString& message);

  protected:
    void dragEnterEvent(class QDragEnterEvent* event) override;
    void dropEvent(class QDropEvent* event) override;

  private:
    void createActions();
    void reportError(const QString& action, const std::exception& error);
    void reportMessage(const QString& action, const QString& message);
    void updateStatus();

    MarginPointsModel* points_;
    ViewportWidget* viewport_;
    RenderPanel* panel_;
    QComboBox* tooth_ = nullptr;
    QString fileName_;
    QString lastError_;
};

}  // namespace vp
