#include "simulated_cut_panel.h"

#include <QBuffer>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFontMetrics>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "check_panel.h"
#include "mesh/errors.h"
#include "pointer_rest.h"
#include "render/overlay_shapes.h"
#include "user_messages.h"
#include "viewport_widget.h"

namespace vp {

namespace {

QString mark(bool good, const QString& text) {
    return QString("<font color=%1>%2 %3</font>")
        .arg(good ? "#208040" : "#c03020", good ? "✔" : "✘", text);
}

QString mm3(double value) {
    return QString::number(value, 'f', 3);
}

// The preview's frame as one mesh: the tooth before the layer where the frame does not
// replace it, the part the layer changed so far, and the ball at the bur's centre (faces of
// region NonPreparation, the bur's colour; the tooth's None, the enamel's).
std::shared_ptr<const TriangleMesh> previewMesh(const CutPreview& preview, double radiusMm,
                                                std::vector<FaceRegion>* regions) {
    const TriangleMesh& before = preview.before();
    const PreviewFrame& frame = preview.frame();
    const std::vector<std::uint8_t> shown = preview.beforeFacesShown();
    TriangleMesh out;
    out.positions = before.positions;
    out.triangles.reserve(before.triangles.size() + frame.changed.triangles.size() + 1280);
    for (size_t f = 0; f < shown.size(); ++f)
        if (shown[f]) out.triangles.push_back(before.triangles[f]);
    const auto append = [&](const std::vector<Vec3>& positions,
                            const std::vector<Triangle>& triangles) {
        const int base = out.vertexCount();
        out.positions.insert(out.positions.end(), positions.begin(), positions.end());
        for (const Triangle& t : triangles)
            out.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    };
    append(frame.changed.positions, frame.changed.triangles);
    const size_t toothFaces = out.triangles.size();
    const ShapeMesh ball = unitSphere(3);
    std::vector<Vec3> ballPositions;
    for (int v = 0; v < ball.vertexCount(); ++v)
        ballPositions.push_back(frame.burCentre +
                                radiusMm * Vec3(ball.vertices[6 * size_t(v)],
                                                ball.vertices[6 * size_t(v) + 1],
                                                ball.vertices[6 * size_t(v) + 2]));
    std::vector<Triangle> ballTriangles;
    for (size_t i = 0; i + 2 < ball.indices.size(); i += 3)
        ballTriangles.push_back(
            {int(ball.indices[i]), int(ball.indices[i + 1]), int(ball.indices[i + 2])});
    append(ballPositions, ballTriangles);
    regions->assign(toothFaces, FaceRegion::None);
    regions->resize(out.triangles.size(), FaceRegion::NonPreparation);
    return std::make_shared<const TriangleMesh>(std::move(out));
}

}  // namespace

float DeviationScale::mapped(double deviationMm) const {
    const double beyond = std::max(0.0, std::abs(deviationMm) - toleranceMm);
    return float(deviationMm > 0.0 ? -beyond : beyond);
}

DeviationLegend::DeviationLegend(QWidget* parent, const QString& title, const QString& objectName)
    : ColourLegend(objectName, parent), title_(title.isEmpty() ? tr("Simulated cut") : title) {
    setScale(scale_);
}

void DeviationLegend::setScale(const DeviationScale& scale) {
    scale_ = scale;
    const double s = scale_.saturationMm, t = scale_.toleranceMm, mid = 0.5 * (s + t);
    setContents(title_, ColourRampKind::Diverging,
                {tr("%1 mm overcut").arg(s, 0, 'f', 2), tr("%1 mm").arg(mid, 0, 'f', 2),
                 tr("±%1 mm on the design").arg(t, 0, 'f', 2), tr("%1 mm").arg(mid, 0, 'f', 2),
                 tr("%1 mm left").arg(s, 0, 'f', 2)});
}

SimulationMark::SimulationMark(QWidget* parent) : QLabel(parent) {
    setObjectName("simulationMark");
    setWordWrap(true);
    setMargin(4);
    hide();
}

void SimulationMark::setVerdict(const std::optional<SimulationVerdict>& verdict) {
    failed_ = verdict && !verdict->passed;
    setVisible(verdict.has_value());
    if (!verdict) return;
    setText(failed_ ? tr("Simulated cut FAILED: %1").arg(QString::fromStdString(verdict->figure))
                    : tr("Simulated cut: within the planner's limits"));
    setStyleSheet(failed_
                      ? "QLabel { background: rgb(200, 40, 30); color: white; font-weight: bold; }"
                      : "QLabel { background: rgb(200, 235, 200); color: rgb(20, 80, 30); }");
}

SimulatedCutPanel::SimulatedCutPanel(ViewportWidget* viewport, CheckPanel* check, QWidget* parent)
    : QWidget(parent), viewport_(viewport), check_(check) {
    setObjectName("simulatedCutPanel");
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    auto* title = new QLabel(tr("<b>Simulated cut</b>"), this);
    column->addWidget(title);
    auto* row = new QHBoxLayout;
    simulate_ = new QPushButton(tr("Simulate the cut"), this);
    simulate_->setObjectName("simulateCut");
    simulate_->setToolTip(
        tr("Cuts the plan's layers from a model of the tooth with the bur, ball and shank, and "
           "measures what is left against the design; every new plan is then simulated again"));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName("cancelSimulation");
    cancel_->setEnabled(false);
    resolution_ = new QComboBox(this);
    resolution_->setObjectName("simulationResolution");
    resolution_->setToolTip(tr("Spacing of the tooth's model: finer is slower"));
    for (const double mm : {0.05, 0.02, 0.01}) resolution_->addItem(tr("%1 mm").arg(mm), mm);
    resolution_->setCurrentIndex(1);
    row->addWidget(simulate_);
    row->addWidget(cancel_);
    row->addWidget(resolution_);
    row->addStretch(1);
    column->addLayout(row);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 1000);
    progress_->hide();
    column->addWidget(progress_);
    message_ = new QLabel(this);
    message_->setObjectName("simulationMessage");
    message_->setWordWrap(true);
    messageText_ = tr("Plan the bur path (Plan step) to simulate its cut.");
    message_->setText(messageText_);
    column->addWidget(message_);

    auto* form = new QFormLayout;
    layer_ = new QComboBox(this);
    layer_->setObjectName("simulatedLayer");
    form->addRow(tr("Layer"), layer_);
    column->addLayout(form);
    map_ = new QCheckBox(tr("Show the simulated cut on the viewport"), this);
    map_->setObjectName("deviationMap");
    map_->setToolTip(
        tr("Colours the designed layer by what the bur leaves: blue material left, white on the "
           "design, red cut too deep or past the margin"));
    predicted_ = new QCheckBox(tr("The predicted tooth instead of the design"), this);
    predicted_->setObjectName("showPredictedTooth");
    column->addWidget(map_);
    column->addWidget(predicted_);
    figures_ = new QLabel(this);
    figures_->setObjectName("simulationFigures");
    figures_->setWordWrap(true);
    figures_->setTextFormat(Qt::RichText);
    figures_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(figures_);

    auto* previewRow = new QHBoxLayout;
    play_ = new QToolButton(this);
    play_->setObjectName("previewPlay");
    play_->setCheckable(true);
    play_->setText(tr("▶"));
    play_->setToolTip(tr("Plays the layer's path from the slider's point"));
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setObjectName("cutPreview");
    slider_->setToolTip(tr("The tooth as cut up to this point of the layer's path, the bur there"));
    position_ = new QLabel(this);
    position_->setObjectName("previewPosition");
    previewRow->addWidget(new QLabel(tr("Cut preview"), this));
    previewRow->addWidget(play_);
    previewRow->addWidget(slider_, 1);
    column->addLayout(previewRow);
    column->addWidget(position_);

    legend_ = new DeviationLegend(viewport_);
    legend_->hide();
    worst_ = new QLabel(viewport_);
    worst_->setObjectName("worstMarginOvercut");
    worst_->setAttribute(Qt::WA_TransparentForMouseEvents);
    worst_->setStyleSheet(
        "QLabel { color: white; background: rgba(192, 32, 24, 215); padding: 1px 4px; "
        "font-weight: bold; }");
    worst_->hide();
    // Every frame: the mark follows the view, and the map goes when another design took its
    // place on the viewport.
    connect(viewport_, &ViewportWidget::frameDrawn, this, &SimulatedCutPanel::followViewport);

    poll_.setInterval(50);
    connect(&poll_, &QTimer::timeout, this, [this] {
        progress_->setValue(int(1000 * run_.fraction()));
        if (run_.ready()) finish();
    });
    connect(simulate_, &QPushButton::clicked, this, [this] { simulate(); });
    connect(cancel_, &QPushButton::clicked, this, &SimulatedCutPanel::cancel);
    connect(layer_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
        dropPreview();
        showFigures();
        updateView();
    });
    connect(map_, &QCheckBox::toggled, this, [this](bool on) {
        // The map turned off ends the preview: a step still waiting must not turn it on again.
        if (!on) previewStep_.stop();
        if (on && check_->isActive()) check_->setActive(false);
        if (on) mapDropped_ = false;
        updateView();
    });
    connect(predicted_, &QCheckBox::toggled, this, [this] { updateView(); });
    connect(check_, &CheckPanel::activeChanged, this, [this](bool on) {
        if (on) map_->setChecked(false);
    });
    previewStep_.setSingleShot(true);
    previewStep_.setInterval(0);
    connect(slider_, &QSlider::valueChanged, &previewStep_, [this] { previewStep_.start(); });
    connect(&previewStep_, &QTimer::timeout, this, [this] { setPreviewPoint(slider_->value()); });
    playTimer_.setInterval(40);
    connect(&playTimer_, &QTimer::timeout, this, [this] {
        const int step = std::max(1, slider_->maximum() / 150);
        if (slider_->value() >= slider_->maximum()) {
            play_->setChecked(false);
            return;
        }
        slider_->setValue(std::min(slider_->maximum(), slider_->value() + step));
    });
    connect(play_, &QToolButton::toggled, this, [this](bool on) {
        play_->setText(on ? tr("❚❚") : tr("▶"));
        if (on && slider_->value() >= slider_->maximum()) slider_->setValue(0);
        on ? playTimer_.start() : playTimer_.stop();
    });
    previewPoll_.setInterval(50);
    connect(&previewPoll_, &QTimer::timeout, this, [this] {
        if (previewBuild_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
        previewPoll_.stop();
        try {
            preview_ = previewBuild_.get();
            previewLayer_ = buildingLayer_;
        } catch (const std::exception& e) {
            position_->setText(tr("The preview failed: %1").arg(userMessage(e)));
            return;
        }
        if (previewLayer_ == layer_->currentIndex()) setPreviewPoint(slider_->value());
    });
    auto* rest = new PointerRest(
        viewport_, 0, [this] { return shown_ != nullptr; }, this);
    connect(rest, &PointerRest::rested, this, &SimulatedCutPanel::readPointer);
    fillLayers();
}

SimulatedCutPanel::~SimulatedCutPanel() = default;

void SimulatedCutPanel::setResolutionMm(double mm) {
    const int index = resolution_->findData(mm);
    if (index >= 0) resolution_->setCurrentIndex(index);
}

void SimulatedCutPanel::setPlan(std::shared_ptr<const PreparationPlan> plan,
                                std::shared_ptr<const TriangleMesh> scan) {
    if (plan == plan_ && scan == scan_) return;
    plan_ = std::move(plan);
    scan_ = std::move(scan);
    const bool hadMap = shown_ != nullptr;
    dropPreview();
    releaseView();
    if (run_.running()) {
        run_.cancel();  // finish() starts again for the new plan
    } else if (plan_ && follow_) {
        start();
    }
    if (hadMap && plan_ && follow_) {
        messageText_ =
            tr("The plan changed: the map of the plan before is no longer shown. "
               "Simulating the new plan's cut …");
        message_->setText(messageText_);
    }
    if (!plan_) {
        messageText_ = tr("Plan the bur path (Plan step) to simulate its cut.");
        message_->setText(messageText_);
    }
    fillLayers();
    emit simulated();
}

bool SimulatedCutPanel::simulate() {
    if (!plan_ || !scan_) {
        messageText_ = tr("Plan the bur path (Plan step) to simulate its cut.");
        message_->setText(messageText_);
        return false;
    }
    follow_ = true;
    if (run_.running()) return true;
    start();
    return true;
}

void SimulatedCutPanel::start() {
    CutSimulationOptions options;
    options.resolutionMm = resolution_->currentData().toDouble();
    dropPreview();  // the run uses the material model
    run_.start(plan_, scan_, options, result_);
    simulate_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    progress_->show();
    messageText_ = tr("Simulating the cut …");
    message_->setText(messageText_);
    poll_.start();
}

void SimulatedCutPanel::cancel() {
    if (!run_.running()) return;
    follow_ = false;
    run_.cancel();
}

void SimulatedCutPanel::finish() {
    poll_.stop();
    CutSimulationResult done = run_.take();
    progress_->hide();
    simulate_->setEnabled(true);
    cancel_->setEnabled(false);
    const bool forPlan = done.plan == plan_ && done.scan == scan_;
    if (!done.error) {
        result_ = std::make_shared<const CutSimulationResult>(std::move(done));
    } else if (forPlan) {
        bool cancelled = false;
        try {
            std::rethrow_exception(done.error);
        } catch (const CancelledError&) {
            cancelled = true;
        } catch (...) {
        }
        messageText_ = cancelled ? tr("Simulation cancelled.")
                                 : tr("Simulation failed.\n%1").arg(userMessage(done.error));
        message_->setText(messageText_);
    }
    if (!forPlan && plan_ && follow_) {
        start();  // the plan changed while it ran
        return;
    }
    if (forPlan && !done.error && mapDropped_) {
        // The new plan's map takes the place of the one dropped.
        mapDropped_ = false;
        const QSignalBlocker block(map_);
        map_->setChecked(true);
        if (check_->isActive()) check_->setActive(false);
    }
    if (forPlan && !done.error) {
        int reused = 0;
        for (const SimulatedLayer& layer : result_->layers) reused += layer.reused;
        const SimulationVerdict v = simulationVerdict(*result_);
        messageText_ =
            (result_->layers.size() == 1
                 ? tr("1 layer simulated in %2 s%3. %4")
                 : tr("%1 layers simulated in %2 s%3. %4").arg(result_->layers.size()))
                .arg(result_->seconds, 0, 'f', 1)
                .arg(reused ? tr(" (%1 kept from the plan before)").arg(reused) : QString())
                .arg(v.passed ? tr("Within the planner's limits.")
                              : tr("FAILED: %1.").arg(QString::fromStdString(v.figure)));
        message_->setText(messageText_);
    }
    fillLayers();
    emit simulated();
}

const CutSimulationResult* SimulatedCutPanel::result() const {
    return result_ && plan_ && result_->plan == plan_ && result_->scan == scan_ ? result_.get()
                                                                                : nullptr;
}

std::optional<SimulationVerdict> SimulatedCutPanel::verdict() const {
    if (const CutSimulationResult* r = result()) return simulationVerdict(*r);
    return std::nullopt;
}

void SimulatedCutPanel::fillLayers() {
    const QSignalBlocker block(layer_);
    const int keep = layer_->currentIndex();
    layer_->clear();
    if (const CutSimulationResult* r = result())
        for (const SimulatedLayer& layer : r->layers)
            layer_->addItem(tr("%1 mm").arg(layer.depthMm, 0, 'f', 2));
    layer_->setCurrentIndex(keep >= 0 && keep < layer_->count() ? keep : 0);
    const bool any = layer_->count() > 0;
    layer_->setEnabled(any);
    map_->setEnabled(any);
    predicted_->setEnabled(any);
    slider_->setEnabled(any);
    play_->setEnabled(any);
    if (!any) play_->setChecked(false);
    dropPreview();
    showFigures();
    updateView();
}

int SimulatedCutPanel::shownLayer() const {
    return layer_->currentIndex();
}

void SimulatedCutPanel::showLayer(int layer) {
    if (layer >= 0 && layer < layer_->count()) layer_->setCurrentIndex(layer);
}

void SimulatedCutPanel::setMapShown(bool shown) {
    map_->setChecked(shown);
}

bool SimulatedCutPanel::mapShown() const {
    return map_->isChecked();
}

void SimulatedCutPanel::setPredictedToothShown(bool shown) {
    predicted_->setChecked(shown);
}

bool SimulatedCutPanel::confirmSend() {
    const std::optional<SimulationVerdict> v = verdict();
    if (!v || v->passed) return true;
    const QString text =
        tr("The simulated cut of this plan fails: %1.\n\nSend the layers to the robot anyway?")
            .arg(QString::fromStdString(v->figure));
    if (ask_) return ask_(text);
    return QMessageBox::warning(this, tr("Send layers to robot"), text,
                                QMessageBox::Yes | QMessageBox::No,
                                QMessageBox::No) == QMessageBox::Yes;
}

std::vector<ReportImage> SimulatedCutPanel::reportMaps() {
    std::vector<ReportImage> maps;
    const CutSimulationResult* r = result();
    if (!r) return maps;
    const ViewportWidget::ViewState view = viewport_->viewState();
    const int layer = layer_->currentIndex();
    const bool map = map_->isChecked(), predicted = predicted_->isChecked();
    const bool dropped = mapDropped_;
    const bool depthMap = check_->isActive();
    predicted_->setChecked(false);
    map_->setChecked(true);
    viewport_->setView(ToothView::Labial);
    for (int k = 0; k < int(r->layers.size()); ++k) {
        layer_->setCurrentIndex(k);
        QImage image = viewport_->grabFramebuffer();
        if (image.isNull()) continue;
        QPainter painter(&image);
        legend_->render(&painter, QPoint(10, 10));
        placeWorstMark();
        if (!worst_->isHidden()) worst_->render(&painter, worst_->pos());
        painter.end();
        QByteArray png;
        QBuffer buffer(&png);
        if (!buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG")) continue;
        maps.push_back({tr("Simulated cut at %1 mm: blue material left, white on the design "
                           "(±%2 mm), red overcut")
                            .arg(r->layers[size_t(k)].depthMm, 0, 'f', 2)
                            .arg(r->options.toleranceMm, 0, 'f', 2)
                            .toStdString(),
                        std::string(png.constData(), size_t(png.size()))});
    }
    layer_->setCurrentIndex(layer);
    predicted_->setChecked(predicted);
    map_->setChecked(map);
    mapDropped_ = dropped;
    if (depthMap) check_->setActive(true);
    viewport_->setViewState(view);
    return maps;
}

QString SimulatedCutPanel::figuresText() const {
    return figures_->text();
}

void SimulatedCutPanel::showFigures() {
    const CutSimulationResult* r = result();
    const int k = layer_->currentIndex();
    if (!r || k < 0 || k >= int(r->layers.size())) {
        figures_->setText(plan_ && !run_.running()
                              ? tr("Simulate the cut to see what the planned path leaves.")
                              : QString());
        slider_->setRange(0, 0);
        position_->clear();
        return;
    }
    const SimulatedLayer& layer = r->layers[size_t(k)];
    const LayerDeviation& d = layer.deviation;
    const PlanOptions& options = r->plan->settings.plan;
    const double tol = r->options.toleranceMm;
    const double marginLimit = marginOvercutLimitMm(options);
    const double floorLimit = floorOvercutLimitMm(options, r->options);
    const auto islands = [](const std::vector<DeviationIsland>& list) {
        if (list.empty()) return tr("none");
        return tr("%1, largest %2 mm², up to %3 mm")
            .arg(list.size())
            .arg(list.front().areaMm2, 0, 'f', 3)
            .arg(mm3(list.front().maxMm));
    };
    const Vec3& at = d.marginOvercutWorstAt;
    QString rows;
    const auto row = [&rows](const QString& name, const QString& value) {
        rows += QString("<tr><td>%1</td><td>%2</td></tr>").arg(name, value);
    };
    row(tr("Removed volume"), tr("%1 mm³ (designed %2)")
                                  .arg(layer.removedVolumeMm3, 0, 'f', 2)
                                  .arg(layer.designRemovedVolumeMm3, 0, 'f', 2));
    row(tr("Material left"),
        tr("max %1, p95 %2 mm").arg(mm3(d.residual.maxMm), mm3(d.residual.p95Mm)));
    row(QString(), tr("%1 mm² beyond %2 mm").arg(d.residual.areaMm2, 0, 'f', 2).arg(mm3(tol)));
    row(tr("&nbsp;&nbsp;axial / band / wall"),
        tr("max %1 / %2 / %3 mm")
            .arg(mm3(d.residualAxial.maxMm), mm3(d.residualBand.maxMm), mm3(d.residualWall.maxMm)));
    row(tr("Cut past the design"), tr("max %1, p95 %2 mm; %3 mm²")
                                       .arg(mm3(d.overcut.maxMm), mm3(d.overcut.p95Mm))
                                       .arg(d.overcut.areaMm2, 0, 'f', 2));
    row(tr("Past the margin"),
        mark(d.marginOvercutMaxMm <= marginLimit,
             tr("max %1 mm (limit %2)").arg(mm3(d.marginOvercutMaxMm), mm3(marginLimit))));
    row(QString(), tr("at x %1, y %2, z %3 mm")
                       .arg(at.x(), 0, 'f', 2)
                       .arg(at.y(), 0, 'f', 2)
                       .arg(at.z(), 0, 'f', 2));
    row(tr("Below the floor (gouge)"),
        mark(layer.floorOvercutMm <= floorLimit,
             tr("%1 mm (limit %2)").arg(mm3(layer.floorOvercutMm), mm3(floorLimit))));
    row(tr("Islands of material left"), islands(d.residualIslands));
    row(tr("Islands cut past"), islands(d.overcutIslands));
    figures_->setText(tr("<b>Layer %1 mm</b> (model %2 mm, tolerance %3 mm)"
                         "<table cellspacing=2>%4</table>")
                          .arg(layer.depthMm, 0, 'f', 2)
                          .arg(r->options.resolutionMm)
                          .arg(mm3(tol), rows));
    const int points = pointCount(r->plan->path.layers[size_t(k)]);
    const QSignalBlocker block(slider_);
    slider_->setRange(0, points);
    slider_->setValue(points);
    position_->setText(tr("The whole layer: %1 points").arg(points));
}

int SimulatedCutPanel::previewPointCount() const {
    const CutSimulationResult* r = result();
    const int k = layer_->currentIndex();
    return r && k >= 0 && k < int(r->layers.size()) ? pointCount(r->plan->path.layers[size_t(k)])
                                                    : 0;
}

void SimulatedCutPanel::setPreviewPoint(int point) {
    const CutSimulationResult* r = result();
    const int k = layer_->currentIndex();
    if (!r || k < 0 || k >= int(r->layers.size()) || run_.running() || !run_.model()) return;
    const LayerPath& path = r->plan->path.layers[size_t(k)];
    point = std::clamp(point, 0, pointCount(path));
    if (slider_->value() != point) {
        const QSignalBlocker block(slider_);
        slider_->setValue(point);
    }
    if (!preview_ || previewLayer_ != k) {
        preparePreview();
        return;
    }
    if (!map_->isChecked()) {
        const QSignalBlocker block(map_);
        map_->setChecked(true);
        if (check_->isActive()) check_->setActive(false);
    }
    QElapsedTimer timer;
    timer.start();
    preview_->seek(point);
    std::vector<FaceRegion> regions;
    takeViewport();
    shown_ = previewMesh(*preview_, r->plan->settings.plan.bur.radius(), &regions);
    legend_->hide();
    viewport_->setPreparation(shown_, std::move(regions));
    previewMs_ = timer.nsecsElapsed() / 1e6;
    // The pass the bur is in: the point's, counted from 1 over the passes in order.
    int pass = 0, before = 0;
    while (pass + 1 < int(path.passes.size()) &&
           before + int(path.passes[size_t(pass)].points.size()) < std::max(point, 1))
        before += int(path.passes[size_t(pass++)].points.size());
    position_->setText(tr("Point %1 of %2, pass %3 of %4 (%5)")
                           .arg(point)
                           .arg(pointCount(path))
                           .arg(pass + 1)
                           .arg(path.passes.size())
                           .arg(passKindName(path.passes[size_t(pass)].kind)));
}

// The preview cuts the layer once, keeping checkpoints, and meshes the tooth before it: a few
// seconds, off the window's thread.
void SimulatedCutPanel::preparePreview() {
    const CutSimulationResult* r = result();
    const int k = layer_->currentIndex();
    if (previewBuild_.valid() || !r) return;
    dropPreview();
    previewModel_ = run_.model();
    const std::shared_ptr<const CutState> before =
        k == 0 ? MaterialModel::uncut() : r->layers[size_t(k) - 1].state;
    previewBuild_ = std::async(
        std::launch::async, [model = previewModel_, before, layer = r->plan->path.layers[size_t(k)],
                             bur = r->plan->settings.plan.bur, up = shankDirection(*r->plan)] {
            return std::make_unique<CutPreview>(*model, before, layer, bur, up);
        });
    buildingLayer_ = k;
    position_->setText(tr("Preparing the preview of the layer …"));
    previewPoll_.start();
}

void SimulatedCutPanel::dropPreview() {
    previewPoll_.stop();
    if (previewBuild_.valid()) previewBuild_.wait();
    previewBuild_ = {};
    preview_.reset();
    previewModel_.reset();
    previewLayer_ = -1;
}

void SimulatedCutPanel::updateView() {
    const CutSimulationResult* r = result();
    const int k = layer_->currentIndex();
    worst_->hide();
    if (!map_->isChecked() || !r || k < 0 || k >= int(r->layers.size())) {
        releaseView();
        return;
    }
    play_->setChecked(false);
    const SimulatedLayer& layer = r->layers[size_t(k)];
    if (predicted_->isChecked()) {
        takeViewport();
        shown_ = layer.predictedTooth;
        legend_->hide();
        viewport_->setPreparation(shown_, {});
        return;
    }
    const PreparationLayer& design = r->plan->layers[size_t(k)];
    takeViewport();
    shown_ = std::shared_ptr<const TriangleMesh>(r->plan, &design.mesh);
    viewport_->setPreparation(shown_, faceRegions(design.regions));
    DeviationScale scale;
    scale.toleranceMm = r->options.toleranceMm;
    std::vector<float> values(layer.deviation.deviationMm.size());
    for (size_t v = 0; v < values.size(); ++v)
        values[v] = scale.mapped(layer.deviation.deviationMm[v]);
    viewport_->setVertexScalars(std::move(values), scale.low(), scale.high(),
                                ColourRampKind::Diverging);
    legend_->setScale(scale);
    legend_->move(10, 10);
    legend_->show();
    legend_->raise();
    placeWorstMark();
}

// The worst cut past the margin, where the map shows it: a cross at the point with the value
// beside it (docs/method.md §33).
void SimulatedCutPanel::placeWorstMark() {
    const CutSimulationResult* r = result();
    const int k = layer_->currentIndex();
    if (!r || k < 0 || k >= int(r->layers.size()) || !shown_ ||
        shown_.get() != &r->plan->layers[size_t(k)].mesh) {
        worst_->hide();
        return;
    }
    const LayerDeviation& d = r->layers[size_t(k)].deviation;
    if (!(d.marginOvercutMaxMm > r->options.toleranceMm)) {
        worst_->hide();
        return;
    }
    worst_->setText(tr("✕ %1 mm past the margin").arg(mm3(d.marginOvercutMaxMm)));
    worst_->adjustSize();
    // The cross's centre on the point.
    const QPointF at = viewport_->widgetPosition(d.marginOvercutWorstAt);
    const QFontMetrics metrics(worst_->font());
    worst_->move(int(std::lround(at.x())) - 4 - metrics.horizontalAdvance("✕") / 2,
                 int(std::lround(at.y())) - worst_->height() / 2);
    worst_->show();
    worst_->raise();
}

void SimulatedCutPanel::followViewport() {
    if (!shown_) return;
    if (viewport_->preparation() == shown_.get()) {
        if (!worst_->isHidden()) placeWorstMark();
        return;
    }
    // Another design took the map's place: the map is not of what the viewport shows.
    legend_->hide();
    worst_->hide();
    shown_.reset();
    if (viewport_->burPath().empty()) viewport_->setBurPath(std::move(burPath_));
    burPath_.clear();
    if (map_->isChecked()) {
        mapDropped_ = true;
        const QSignalBlocker block(map_);
        map_->setChecked(false);
        messageText_ =
            tr("The design on the viewport changed: the simulated cut's map, which "
               "was measured on the plan's design, is no longer shown. The next "
               "plan's simulation shows its own.");
        message_->setText(messageText_);
    }
}

// Before this panel draws on the viewport: the bur path's lines would hide the map.
void SimulatedCutPanel::takeViewport() {
    if (shown_) return;
    burPath_ = viewport_->burPath();
    viewport_->setBurPath({});
}

void SimulatedCutPanel::releaseView() {
    legend_->hide();
    worst_->hide();
    if (!shown_) return;
    const bool ours = viewport_->preparation() == shown_.get();
    shown_.reset();
    if (ours && viewport_->burPath().empty()) viewport_->setBurPath(std::move(burPath_));
    burPath_.clear();
    if (ours) emit viewReleased();
}

std::optional<double> SimulatedCutPanel::deviationAt(const Vec3& point) const {
    const CutSimulationResult* r = result();
    const int k = layer_->currentIndex();
    if (!r || k < 0 || k >= int(r->layers.size()) || !shown_ ||
        shown_.get() != &r->plan->layers[size_t(k)].mesh ||
        viewport_->preparation() != shown_.get())
        return std::nullopt;
    const TriangleMesh& mesh = r->plan->layers[size_t(k)].mesh;
    if (!designTree_ || treeLayer_ != k) {
        auto* self = const_cast<SimulatedCutPanel*>(this);
        self->designTree_ = std::make_unique<ClosestPointTree>(mesh);
        self->treeLayer_ = k;
    }
    return valueAtClosest(mesh, designTree_->closest(point),
                          r->layers[size_t(k)].deviation.deviationMm);
}

void SimulatedCutPanel::readPointer(const QPoint& at) {
    const std::optional<Vec3> p = viewport_->surfacePointAt(at);
    const std::optional<double> d = p ? deviationAt(*p) : std::nullopt;
    if (!d) return;
    const double tol = result()->options.toleranceMm;
    emit statusMessage(
        *d > tol ? tr("Simulated cut: %1 mm of material left above the design").arg(mm3(*d))
        : *d < -tol
            ? tr("Simulated cut: %1 mm past the design").arg(mm3(-*d))
            : tr("Simulated cut: on the design (%1 mm, within ±%2 mm)").arg(mm3(*d), mm3(tol)));
}

}  // namespace vp
