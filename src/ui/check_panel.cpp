#include "check_panel.h"

#include <QCheckBox>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>

#include "cross_section_view.h"
#include "design/preparation_check.h"
#include "mesh/adjacency.h"
#include "viewport_widget.h"

namespace vp {

namespace {

QString mark(bool good, const QString& text) {
    return QString("<font color=%1>%2 %3</font>")
        .arg(good ? "#208040" : "#c03020", good ? "✔" : "✘", text);
}

}  // namespace

DepthLegend::DepthLegend(QWidget* parent) : ColourLegend("depthLegend", parent) {
    setRange(0.0, high_);
}

void DepthLegend::setRange(double lowMm, double highMm) {
    high_ = highMm;
    setContents(tr("Removed depth"), ColourRampKind::Sequential, evenLabelsMm(lowMm, highMm));
}

CheckPanel::CheckPanel(ViewportWidget* viewport, QWidget* parent)
    : QWidget(parent), viewport_(viewport) {
    auto* column = new QVBoxLayout(this);
    active_ = new QCheckBox(tr("Colour map of the removed depth"), this);
    active_->setObjectName("removedDepthMap");
    active_->setToolTip(
        tr("Colours the prepared tooth by how deep it cuts: blue none, green the layer's "
           "depth, red twice it"));
    column->addWidget(active_);
    checks_ = new QLabel(this);
    checks_->setObjectName("preparationChecks");
    checks_->setWordWrap(true);
    checks_->setTextFormat(Qt::RichText);
    checks_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(checks_);
    auto* sectionOn = new QCheckBox(tr("Cross-section along a dragged line"), this);
    sectionOn->setObjectName("crossSectionTool");
    sectionOn->setToolTip(
        tr("While ticked, a left drag in the viewport cuts scan and "
           "preparation along the line instead of editing the margin"));
    column->addWidget(sectionOn);
    section_ = new CrossSectionView(viewport_, this);
    section_->hide();
    column->addWidget(section_, 1);
    connect(sectionOn, &QCheckBox::toggled, this, [this](bool on) {
        section_->setArmed(on);
        section_->setVisible(on);
    });
    column->addStretch(1);
    legend_ = new DepthLegend(viewport_);
    legend_->move(10, 10);
    legend_->hide();
    connect(active_, &QCheckBox::toggled, this, [this](bool on) {
        if (!on) clear(QString());
        emit activeChanged(on);
    });
    clear(QString());
}

bool CheckPanel::isActive() const {
    return active_->isChecked();
}

void CheckPanel::setActive(bool active) {
    active_->setChecked(active);
}

QString CheckPanel::checksText() const {
    return checks_->text();
}

void CheckPanel::clear(const QString& why) {
    selfIntersections_ = -1;
    legend_->hide();
    if (viewport_->showsPreparation() && !viewport_->vertexScalars().empty())
        viewport_->setVertexScalars({}, 0.0f, 1.0f);
    checks_->setText((isActive() ? why : tr("Tick the colour map to check the preparation shown."))
                         .toHtmlEscaped());
    section_->refresh();
}

void CheckPanel::showCheck(const PreparationLayer& layer, const LayerReport& report,
                           const std::vector<double>& removedDepthMm) {
    const double high = 2.0 * layer.depthMm;
    viewport_->setVertexScalars(std::vector<float>(removedDepthMm.begin(), removedDepthMm.end()),
                                0.0f, float(high));
    legend_->setRange(0.0, high);
    legend_->resize(legend_->sizeHint());
    legend_->show();
    legend_->raise();

    section_->refresh();
    selfIntersections_ = static_cast<int>(preparationSelfIntersections(layer).size());
    const MeshAdjacency adjacency(layer.mesh);
    const bool manifold =
        adjacency.nonManifoldEdgeCount() == 0 && adjacency.nonManifoldVertexCount() == 0;
    const double deepest = removedDepthMm.empty()
                               ? 0.0
                               : *std::max_element(removedDepthMm.begin(), removedDepthMm.end());
    const QString volume = report.removedVolumeMm3
                               ? tr("%1 mm³").arg(*report.removedVolumeMm3, 0, 'f', 2)
                               : tr("— (the scan is open)");
    checks_->setText(
        tr("<b>Check of the preparation at %1 mm</b><br>Removed volume: %2<br>Deepest cut: "
           "%3 mm<br>%4<br>%5<br>%6<br>%7<br>%8")
            .arg(layer.depthMm, 0, 'f', 2)
            .arg(volume)
            .arg(deepest, 0, 'f', 3)
            .arg(mark(report.closed, report.closed ? tr("closed") : tr("not closed")))
            .arg(mark(manifold, manifold ? tr("manifold")
                                         : tr("%1 non-manifold edges, %2 vertices")
                                               .arg(adjacency.nonManifoldEdgeCount())
                                               .arg(adjacency.nonManifoldVertexCount())))
            .arg(mark(report.consistentlyOriented, report.consistentlyOriented
                                                       ? tr("consistently oriented")
                                                       : tr("inconsistent orientation")))
            .arg(mark(selfIntersections_ == 0,
                      tr("%1 self-intersecting face pairs").arg(selfIntersections_)))
            .arg(mark(report.depthErrorP99Mm <= kDepthToleranceMm,
                      tr("depth error median %1, 99th percentile %2, max %3 mm (%4 vertices "
                         "beyond %5 mm of the margin)")
                          .arg(report.depthErrorP50Mm, 0, 'f', 3)
                          .arg(report.depthErrorP99Mm, 0, 'f', 3)
                          .arg(report.depthErrorMaxMm, 0, 'f', 3)
                          .arg(report.depthSamples)
                          .arg(kDepthStatisticsMarginMm, 0, 'f', 1))));
}

}  // namespace vp
