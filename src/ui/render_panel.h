#pragma once
// The rendering panel (docs/method.md §4): mesh colour, transparency, light position, ambient and
// specular levels, antialiasing, the moving view's level of detail, the bur path's contact track
// and the feed-axis arrow, all applied live.

#include <QWidget>

#include "render/renderer.h"

class QCheckBox;
class QFormLayout;
class QPushButton;
class QSlider;

namespace vp {

class RenderPanel : public QWidget {
    Q_OBJECT

  public:
    explicit RenderPanel(const RenderSettings& initial, QWidget* parent = nullptr);
    const RenderSettings& settings() const { return settings_; }

  signals:
    void settingsChanged(const RenderSettings& settings);
    void feedAxisToggled(bool visible);
    /// Draw the cutting passes at the ball's contact on the surface (true) or its centre.
    void contactTrackToggled(bool onSurface);

  private:
    QSlider* addSlider(QFormLayout* form, const QString& label, int min, int max, int value);
    void showColour();
    void apply();

    RenderSettings settings_;
    QPushButton* colour_;
    QSlider *transparency_, *lightX_, *lightY_, *lightZ_, *ambient_, *specular_;
    QCheckBox *antialiasing_, *simplify_;
};

}  // namespace vp
