#pragma once
// The depth step (docs/method.md §8): the depth of the preparation shown, by slider or spin box
// (0.10–1.50 mm, the core's range), the cumulative layers (default the study's 0.15 / 0.30 /
// 0.45 mm, editable), the depth profile (uniform, three zones or depth by enamel), and the core's
// report of the preparation shown: removed volume, depth
// accuracy, closedness.

#include <QWidget>
#include <array>
#include <optional>
#include <vector>

#include "design/preparation_report.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSlider;

namespace vp {

class DepthPanel : public QWidget {
    Q_OBJECT

  public:
    explicit DepthPanel(QWidget* parent = nullptr);

    double depthMm() const;
    /// Sets slider and spin box (clamped to the range); emits depthChanged when it moved.
    void setDepthMm(double depthMm);
    bool showPreparation() const;
    void setShowPreparation(bool show);
    /// The layers as listed, mm (the dentist keeps them increasing; the core checks).
    std::vector<double> layersMm() const;
    void setLayersMm(const std::vector<double>& layersMm);

    /// The three-zone depth profile (PreparationOptions::zoneWeights): relative depths of the
    /// cervical, middle and incisal thirds, unset for a uniform depth.
    std::optional<std::array<double, 3>> zoneWeights() const;
    /// Shows a profile without emitting profileEdited.
    void setZoneWeights(const std::optional<std::array<double, 3>>& weights);
    /// Depth by enamel (docs/method.md §28): the enamel reserve kept, unset when off.
    std::optional<double> enamelReserveMm() const;
    /// Shows it without emitting enamelProfileEdited.
    void setEnamelReserveMm(const std::optional<double>& reserveMm);
    /// The spin box of depth by enamel's reserve (its drags are one edit).
    QDoubleSpinBox* enamelReserveBox() const { return reserve_; }

    /// Shows the report of the preparation drawn, or a message why there is none.
    void setReport(const LayerReport& report);
    void setMessage(const QString& message);
    /// While the layers are prepared in the background: a progress bar and Cancel, the
    /// button disabled.
    void setPreparingLayers(bool busy);
    /// The fraction of the layers done (0 … 1) while they are prepared.
    void setLayersProgress(double fraction);
    /// What the last "Prepare all layers" gave, or why it failed.
    void setLayersMessage(const QString& message);
    QPushButton* prepareButton() const { return prepare_; }
    QPushButton* cancelLayersButton() const { return cancel_; }
    QProgressBar* layersProgress() const { return busy_; }
    QSlider* slider() const { return slider_; }
    QListWidget* layerList() const { return layers_; }

  signals:
    void depthChanged(double depthMm);
    /// The dentist drags the depth slider (sent before each depthChanged of the drag).
    void sliding();
    void showPreparationToggled(bool show);
    void prepareLayersRequested();
    void cancelLayersRequested();
    /// The dentist added, removed or edited a layer (not sent by setLayersMm).
    void layersEdited();
    /// The dentist switched the three-zone profile on or off or changed a zone's depth (not
    /// sent by setZoneWeights).
    void profileEdited(std::optional<std::array<double, 3>> weights);
    /// The dentist switched depth by enamel on or off or changed its reserve (not sent by
    /// setEnamelReserveMm).
    void enamelProfileEdited(std::optional<double> reserveMm);

  private:
    void addLayer();
    void removeLayer();

    QCheckBox* show_;
    QSlider* slider_;
    QDoubleSpinBox* spin_;
    QListWidget* layers_;
    QCheckBox* profile_;
    std::array<QDoubleSpinBox*, 3> zones_;
    QCheckBox* enamel_;
    QDoubleSpinBox* reserve_;
    QLabel* report_;
    QPushButton* prepare_;
    QPushButton* cancel_;
    QProgressBar* busy_;
    QLabel* layersMessage_;
};

}  // namespace vp
