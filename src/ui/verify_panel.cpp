#include "verify_panel.h"

#include <QBuffer>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "background_task.h"
#include "mesh/checksum.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "pointer_rest.h"
#include "simulated_cut_panel.h"
#include "table_cells.h"
#include "user_messages.h"
#include "viewport_widget.h"

namespace vp {

namespace {

QString mm3(double value) {
    return QString::number(value, 'f', 3);
}

QString percent(double fraction) {
    return QString::number(100.0 * fraction, 'f', 1);
}

QString pointText(const Vec3& p, int decimals = 2) {
    return QString("%1, %2, %3")
        .arg(p.x(), 0, 'f', decimals)
        .arg(p.y(), 0, 'f', decimals)
        .arg(p.z(), 0, 'f', decimals);
}

Vec3 centroidOf(const TriangleMesh& mesh) {
    Vec3 sum = Vec3::Zero();
    for (const Vec3& p : mesh.positions) sum += p;
    return mesh.positions.empty() ? sum : Vec3(sum / double(mesh.positions.size()));
}

// The design and the registered scan as one mesh: the design in the preparation's colour, the
// scan in the tooth's, so that where material is left the scan shows and where the bur cut
// deeper the design does.
std::shared_ptr<const TriangleMesh> overlayMesh(const TriangleMesh& design,
                                                const TriangleMesh& scan,
                                                std::vector<FaceRegion>* regions) {
    TriangleMesh out = design;
    const int base = out.vertexCount();
    out.positions.insert(out.positions.end(), scan.positions.begin(), scan.positions.end());
    for (const Triangle& t : scan.triangles)
        out.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    regions->assign(size_t(design.faceCount()), FaceRegion::Preparation);
    regions->resize(out.triangles.size(), FaceRegion::None);
    return std::make_shared<const TriangleMesh>(std::move(out));
}

QString tableRow(const QStringList& cells, const char* tag = "td") {
    QString row = "<tr>";
    for (int k = 0; k < cells.size(); ++k)
        row += QString("<%1%2>%3</%1>").arg(tag, k ? " align=right" : "", cells[k]);
    return row + "</tr>";
}

// The fit's figures against their limits, rows of a table.
QString fitRows(double rmsMm, double inlierFraction, double overlapMm2, double coverage) {
    const ScanRegistrationOptions limits;
    QString rows;
    const auto row = [&rows](const QString& name, const QString& value) {
        rows += QString("<tr><td>%1</td><td>%2</td></tr>").arg(name, value);
    };
    row(VerifyPanel::tr("RMS over the inliers"),
        VerifyPanel::tr("%1 mm (≤ %2)").arg(mm3(rmsMm), mm3(limits.maxRmsMm)));
    row(VerifyPanel::tr("Inliers"),
        VerifyPanel::tr("%1 % of the scan").arg(percent(inlierFraction)));
    row(VerifyPanel::tr("Overlap"), VerifyPanel::tr("%1 mm² (≥ %2)")
                                        .arg(overlapMm2, 0, 'f', 1)
                                        .arg(limits.minOverlapMm2, 0, 'f', 0));
    row(VerifyPanel::tr("Preparation covered"), VerifyPanel::tr("%1 %").arg(percent(coverage)));
    return rows;
}

// The deviation's figures measured and, when there is a prediction, predicted at the same
// places, in two columns (docs/method.md §50).
QString deviationTable(const DeviationFigures& residual, const DeviationFigures& overcut,
                       double toleranceMm, const ScanPrediction* predicted) {
    QString html = "<table cellspacing=1 cellpadding=2>";
    html += tableRow(
        predicted ? QStringList{"", VerifyPanel::tr("Measured"), VerifyPanel::tr("Predicted")}
                  : QStringList{"", VerifyPanel::tr("Measured")},
        "th");
    const auto rows = [&](const QString& what, const DeviationFigures& m,
                          const DeviationFigures* p) {
        html += QString("<tr><td colspan=3><b>%1</b></td></tr>").arg(what);
        const auto row = [&](const QString& name, const QString& measured,
                             const QString& predictedText) {
            const QString indented = "&nbsp;&nbsp;" + name;
            html += tableRow(predicted ? QStringList{indented, measured, predictedText}
                                       : QStringList{indented, measured});
        };
        const auto area = [](double mm2) { return VerifyPanel::tr("%1 mm²").arg(mm2, 0, 'f', 2); };
        row(VerifyPanel::tr("max"), VerifyPanel::tr("%1 mm").arg(mm3(m.maxMm)),
            p ? VerifyPanel::tr("%1 mm").arg(mm3(p->maxMm)) : QString());
        row(VerifyPanel::tr("p95"), VerifyPanel::tr("%1 mm").arg(mm3(m.p95Mm)),
            p ? VerifyPanel::tr("%1 mm").arg(mm3(p->p95Mm)) : QString());
        row(VerifyPanel::tr("area"), area(m.areaMm2), p ? area(p->areaMm2) : QString());
    };
    rows(VerifyPanel::tr("Material left"), residual, predicted ? &predicted->residual : nullptr);
    rows(VerifyPanel::tr("Cut too deep"), overcut, predicted ? &predicted->overcut : nullptr);
    html += QString("<tr><td colspan=3>%1</td></tr>")
                .arg(VerifyPanel::tr("area: where it is beyond %1 mm").arg(mm3(toleranceMm)));
    return html + "</table>";
}

// What refused an input, after the panel's own words that it was refused: the core's message
// alone for a refusal (said once), userMessage's sentence for any other failure.
QString refusalDetail(std::exception_ptr error) {
    try {
        std::rethrow_exception(error);
    } catch (const InvalidInputError& e) {
        return errorDetail(e);
    } catch (...) {
        return userMessage(std::current_exception());
    }
}

// A deviation in words: material left, cut too deep, or on the design within the tolerance.
QString deviationWords(double d, double toleranceMm) {
    return d > toleranceMm ? VerifyPanel::tr("%1 mm of material left above the design").arg(mm3(d))
           : d < -toleranceMm ? VerifyPanel::tr("%1 mm deeper than the design").arg(mm3(-d))
                              : VerifyPanel::tr("on the design (%1 mm, within ±%2 mm)")
                                    .arg(mm3(d), mm3(toleranceMm));
}

// How far from the target a view of half-height r sits: Camera::fit of a cube of half-size r.
constexpr double kFitMargin = 1.1;
// The flight lasts as long however slowly the frames come.
constexpr double kFlightMs = 300.0;
constexpr int kFlightStepMs = 25;

}  // namespace

VerifyPanel::VerifyPanel(ViewportWidget* viewport, QWidget* parent)
    : QWidget(parent), viewport_(viewport) {
    setObjectName("verifyPanel");
    auto* column = new QVBoxLayout(this);
    auto* intro = new QLabel(
        tr("Scan the cut tooth and compare it with the design: it is fitted on the surface the "
           "bur must not have touched, then coloured by what is left."),
        this);
    intro->setWordWrap(true);
    column->addWidget(intro);
    auto* form = new QFormLayout;
    layer_ = new QComboBox(this);
    layer_->setObjectName("verifyLayer");
    layer_->setToolTip(tr("The designed layer the cut tooth is measured against"));
    form->addRow(tr("Compare with layer"), layer_);
    column->addLayout(form);
    auto* row = new QHBoxLayout;
    import_ = new QPushButton(tr("Import scan of the cut tooth…"), this);
    import_->setObjectName("importCutScan");
    import_->setToolTip(tr("An STL, PLY or OBJ scan of the tooth after cutting, in any frame"));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName("cancelComparison");
    cancel_->setEnabled(false);
    row->addWidget(import_);
    row->addStretch(1);
    column->addLayout(row);
    pairsButton_ = new QPushButton(tr("Fit from point pairs…"), this);
    pairsButton_->setObjectName("showPointPairs");
    pairsButton_->setToolTip(
        tr("Pick 3 or more points on the untouched surface, each on the tooth's scan and on the "
           "cut tooth's scan, as the fit's start instead of the automatic search"));
    pairsButton_->setEnabled(false);
    column->addWidget(pairsButton_, 0, Qt::AlignLeft);
    // The progress and Cancel under it: the column is narrow on a 1024 × 768 screen.
    auto* progressRow = new QHBoxLayout;
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 100);
    progress_->hide();
    progressRow->addWidget(progress_, 1);
    progressRow->addWidget(cancel_);
    column->addLayout(progressRow);
    message_ = new QLabel(this);
    message_->setObjectName("verifyMessage");
    message_->setWordWrap(true);
    column->addWidget(message_);
    figures_ = new QLabel(this);
    figures_->setObjectName("verifyFigures");
    figures_->setWordWrap(true);
    figures_->setTextFormat(Qt::RichText);
    column->addWidget(figures_);

    map_ = new QCheckBox(tr("Deviation map on the cut tooth"), this);
    map_->setObjectName("verifyMap");
    map_->setToolTip(
        tr("Colours the registered scan by its distance to the designed layer: blue "
           "material left, white within the tolerance, red cut too deep"));
    overlay_ = new QCheckBox(tr("Cut tooth over the design"), this);
    overlay_->setObjectName("verifyOverlay");
    overlay_->setToolTip(
        tr("Draws the registered scan (tooth colour) over the designed layer (preparation "
           "colour): the scan shows where material is left, the design where the bur cut "
           "deeper"));
    column->addWidget(map_);
    column->addWidget(overlay_);

    regionTable_ = new QTableWidget(0, 5, this);
    regionTable_->setObjectName("verifyRegions");
    regionTable_->setHorizontalHeaderLabels(
        {tr("Region"), tr("Max (mm)"), tr("Predicted"), tr("mm²"), tr("At x, y, z (mm)")});
    regionTable_->horizontalHeaderItem(2)->setToolTip(
        tr("What the simulated cut predicted at the place of the region's largest deviation, mm, "
           "in the same sense as Max: material left, or cut past the design"));
    regionTable_->verticalHeader()->hide();
    regionTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    regionTable_->setSelectionMode(QAbstractItemView::SingleSelection);
    regionTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    regionTable_->horizontalHeader()->setStretchLastSection(true);
    regionTable_->setToolTip(tr("Click a region to fly the camera to it"));
    regionTable_->setMinimumHeight(90);
    regionTable_->setMaximumHeight(150);
    column->addWidget(regionTable_);

    touchUpButton_ = new QPushButton(tr("Plan touch-up"), this);
    touchUpButton_->setObjectName("planTouchUp");
    touchUpButton_->setToolTip(
        tr("A path over the material left above the tolerance only, down to the designed floor, "
           "with the plan's bur and checks; the Robot step sends it like a layer"));
    column->addWidget(touchUpButton_, 0, Qt::AlignLeft);
    touchUpLabel_ = new QLabel(this);
    touchUpLabel_->setObjectName("touchUpMessage");
    touchUpLabel_->setWordWrap(true);
    column->addWidget(touchUpLabel_);
    column->addWidget(createPairsBox());
    column->addStretch(1);

    legend_ = new DeviationLegend(viewport_, tr("Cut tooth"), "cutToothLegend");
    auto* rest = new PointerRest(
        viewport_, 60, [this] { return shown_ != nullptr; }, this);
    connect(rest, &PointerRest::rested, this, &VerifyPanel::readPointer);
    poll_.setInterval(50);
    flight_.setInterval(kFlightStepMs);

    connect(import_, &QPushButton::clicked, this, &VerifyPanel::chooseScan);
    connect(cancel_, &QPushButton::clicked, this, &VerifyPanel::cancel);
    connect(&poll_, &QTimer::timeout, this, [this] {
        progress_->setValue(int(100.0 * run_.fraction()));
        if (run_.ready()) finish();
    });
    connect(map_, &QCheckBox::toggled, this, [this](bool on) {
        if (on) overlay_->setChecked(false);
        updateView();
    });
    connect(overlay_, &QCheckBox::toggled, this, [this](bool on) {
        if (on) map_->setChecked(false);
        updateView();
    });
    connect(regionTable_, &QTableWidget::cellClicked, this,
            [this](int row, int) { flyToRegion(row); });
    connect(touchUpButton_, &QPushButton::clicked, this, &VerifyPanel::planTouchUpPass);
    connect(pairsButton_, &QPushButton::clicked, this, &VerifyPanel::showPairs);
    connect(&flight_, &QTimer::timeout, this, &VerifyPanel::flyStep);
    setMessage(
        tr("Plan the bur path (Plan step) first: the cut tooth is measured against the "
           "plan's layers."));
    showFit();
    import_->setEnabled(false);
}

VerifyPanel::~VerifyPanel() {
    touchUpFuture_.waitForFinished();
}

QWidget* VerifyPanel::createPairsBox() {
    auto* box = new QGroupBox(tr("Point pairs by hand"), this);
    pairsBox_ = box;
    box->setObjectName("verifyPairs");
    auto* column = new QVBoxLayout(box);
    auto* help = new QLabel(tr("When the automatic fit is refused: pick 3 or more points on the "
                               "untouched surface, each on the tooth's scan and the same point "
                               "on the cut tooth's scan, as the fit's start."),
                            box);
    help->setWordWrap(true);
    column->addWidget(help);
    pairTable_ = new QTableWidget(0, 2, box);
    pairTable_->setObjectName("verifyPairTable");
    pairTable_->setHorizontalHeaderLabels({tr("Tooth's scan (mm)"), tr("Cut tooth's scan (mm)")});
    pairTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    pairTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    pairTable_->setSelectionMode(QAbstractItemView::SingleSelection);
    pairTable_->setMaximumHeight(120);
    column->addWidget(pairTable_);
    // Two to a row: the step's column is narrow on a 1024 × 768 screen.
    auto* buttons = new QGridLayout;
    auto* onTooth = new QPushButton(tr("Pick on tooth"), box);
    onTooth->setObjectName("pickPairOnTooth");
    auto* onCut = new QPushButton(tr("Pick on cut scan"), box);
    onCut->setObjectName("pickPairOnCutScan");
    auto* remove = new QPushButton(tr("Remove"), box);
    remove->setObjectName("removePair");
    fitPairs_ = new QPushButton(tr("Fit from pairs"), box);
    fitPairs_->setObjectName("fitFromPairs");
    buttons->addWidget(onTooth, 0, 0);
    buttons->addWidget(onCut, 0, 1);
    buttons->addWidget(remove, 1, 0);
    buttons->addWidget(fitPairs_, 1, 1);
    buttons->setColumnStretch(2, 1);
    column->addLayout(buttons);
    connect(onTooth, &QPushButton::clicked, this,
            [this] { pickPairPoint(pairRowToPick(false), false); });
    connect(onCut, &QPushButton::clicked, this,
            [this] { pickPairPoint(pairRowToPick(true), true); });
    connect(pairTable_, &QTableWidget::cellClicked, this,
            [this](int row, int) { clickedPair_ = row; });
    connect(remove, &QPushButton::clicked, this, [this] {
        const int selected = pairTable_->currentRow();
        if (selected < 0 || selected >= int(pairs_.size())) return;
        pairs_.erase(pairs_.begin() + selected);
        clickedPair_ = -1;
        fillPairs();
    });
    connect(fitPairs_, &QPushButton::clicked, this, &VerifyPanel::fitFromPairs);
    box->hide();
    return box;
}

void VerifyPanel::setPlan(std::shared_ptr<const PreparationPlan> plan,
                          std::shared_ptr<const SegmentedTooth> tooth) {
    if (plan == plan_ && tooth == tooth_) return;
    if (run_.running()) {
        run_.cancel();
        run_.take();
        poll_.stop();
        restoring_ = false;
    }
    plan_ = std::move(plan);
    tooth_ = std::move(tooth);
    const bool had = accepted_ || last_;
    accepted_.reset();
    acceptedRecord_.reset();
    prediction_.reset();
    last_.reset();
    scanTree_.reset();
    pairs_.clear();
    clickedPair_ = -1;
    dropTouchUp(QString());
    fillLayers();
    setMessage(!plan_ ? tr("Plan the bur path (Plan step) first: the cut tooth is measured "
                           "against the plan's layers.")
               : had  ? tr("A new plan: import the scan of the cut tooth again.")
                      : tr("Import the scan of the cut tooth."));
    import_->setEnabled(plan_ != nullptr);
    pairsButton_->setEnabled(false);
    progress_->hide();
    cancel_->setEnabled(false);
    // A reopened project's comparison is measured again against the plan made again.
    if (plan_ && saved_ && !savedShown_) remeasureSaved();
    showFit();
    fillRegions();
    fillPairs();
    updateView();
    emit compared();
}

void VerifyPanel::fillLayers() {
    const QSignalBlocker block(layer_);
    layer_->clear();
    if (plan_)
        for (size_t k = 0; k < plan_->layers.size(); ++k)
            layer_->addItem(tr("%1: %2 mm").arg(k + 1).arg(plan_->layers[k].depthMm, 0, 'f', 2));
    layer_->setCurrentIndex(layer_->count() - 1);
    layer_->setEnabled(layer_->count() > 1);
}

void VerifyPanel::setLayer(int layer) {
    if (layer >= 0 && layer < layer_->count()) layer_->setCurrentIndex(layer);
}

int VerifyPanel::layer() const {
    return layer_->currentIndex();
}

void VerifyPanel::setToleranceMm(double mm) {
    toleranceMm_ = mm;
}

void VerifyPanel::chooseScan() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import scan of the cut tooth"), QString(),
        tr("Meshes (*.stl *.ply *.obj *.STL *.PLY *.OBJ);;All files (*)"));
    if (!path.isEmpty()) importScan(path);
}

bool VerifyPanel::importScan(const QString& path, bool usePairs) {
    if (run_.running()) return false;
    if (!plan_ || !tooth_ || layer_->currentIndex() < 0) {
        setMessage(
            tr("Plan the bur path (Plan step) first: the cut tooth is measured against "
               "the plan's layers."));
        return false;
    }
    AfterCutRequest request;
    request.afterScanPath = path.toStdString();
    request.plan = plan_;
    request.tooth = tooth_;
    request.layer = layer_->currentIndex();
    request.toleranceMm = toleranceMm_;
    if (usePairs) request.pairs = pairs_;
    return startRun(std::move(request), usePairs
                                            ? tr("Fitting %1 from %2 point pairs …")
                                                  .arg(QFileInfo(path).fileName())
                                                  .arg(pairs_.size())
                                            : tr("Fitting %1 onto the tooth's untouched surface …")
                                                  .arg(QFileInfo(path).fileName()));
}

bool VerifyPanel::startRun(AfterCutRequest request, const QString& what) {
    runPath_ = QString::fromStdString(request.afterScanPath);
    run_.start(std::move(request));
    progress_->setValue(0);
    progress_->show();
    import_->setEnabled(false);
    fitPairs_->setEnabled(false);
    cancel_->setEnabled(true);
    setMessage(what);
    poll_.start();
    return true;
}

// The saved comparison against the plan made again: the same plan (by its digest) and the same
// file (by its SHA-256), then the map made again from the file with the saved fit as the start
// (docs/method.md §50).
void VerifyPanel::remeasureSaved() {
    const AfterCutRecord& saved = *saved_;
    const QString path = QString::fromStdString(saved.afterScanPath);
    if (planDigest(*plan_) != saved.planSha256 || saved.layer >= int(plan_->layers.size())) {
        keepSaved(tr("it was measured against another plan than the one made now"));
        return;
    }
    if (!QFileInfo::exists(path)) {
        keepSaved(tr("its file %1 is missing").arg(path));
        return;
    }
    try {
        if (sha256Hex(readFileBytes(saved.afterScanPath)) != saved.afterScanSha256) {
            keepSaved(tr("its file %1 has changed since the comparison was saved").arg(path));
            return;
        }
    } catch (const std::exception&) {
        keepSaved(tr("its file %1 cannot be read").arg(path));
        return;
    }
    AfterCutRequest request;
    request.afterScanPath = saved.afterScanPath;
    request.plan = plan_;
    request.tooth = tooth_;
    request.layer = saved.layer;
    request.toleranceMm = saved.toleranceMm;
    request.savedFit = saved.scanToDesign;
    layer_->setCurrentIndex(saved.layer);
    restoring_ = true;
    startRun(std::move(request), tr("Measuring %1 again from its file with the project's saved "
                                    "fit …")
                                     .arg(QFileInfo(path).fileName()));
}

void VerifyPanel::keepSaved(const QString& why) {
    savedShown_ = true;
    savedNote_ = why;
    setMessage(tr("The project's comparison of the cut tooth is shown as it was saved: %1. Import "
                  "the scan of the cut tooth to compare it anew.")
                   .arg(why));
}

void VerifyPanel::restoreRecord(std::optional<AfterCutRecord> saved) {
    if (run_.running() && restoring_) {
        run_.cancel();
        run_.take();
        poll_.stop();
        progress_->hide();
        cancel_->setEnabled(false);
        import_->setEnabled(plan_ != nullptr);
    }
    restoring_ = false;
    saved_ = std::move(saved);
    savedShown_ = false;
    savedNote_.clear();
    // Measured again when the plan is made again (setPlan), never against the plan on screen
    // before the project opened.
    if (saved_)
        setMessage(tr("The project's comparison of %1 is measured again from its file once the "
                      "plan is made again (Plan step).")
                       .arg(QFileInfo(QString::fromStdString(saved_->afterScanPath)).fileName()));
    showFit();
    fillRegions();
    emit compared();
}

std::optional<AfterCutRecord> VerifyPanel::record() const {
    if (acceptedRecord_) return acceptedRecord_;
    return saved_;
}

const AfterCutRecord* VerifyPanel::savedRecord() const {
    return !accepted_ && saved_ ? &*saved_ : nullptr;
}

void VerifyPanel::cancel() {
    if (run_.running()) run_.cancel();
}

void VerifyPanel::finish() {
    poll_.stop();
    auto done = std::make_shared<const AfterCutComparison>(run_.take());
    progress_->hide();
    cancel_->setEnabled(false);
    import_->setEnabled(plan_ != nullptr);
    pairsButton_->setEnabled(done->after != nullptr);
    const QString name = QFileInfo(runPath_).fileName();
    last_ = done;
    if (restoring_) {
        restoring_ = false;
        finishRestore(done);
    } else if (!done->error) {
        accept(done);
        saved_.reset();
        savedShown_ = false;
        setMessage(tr("%1 fitted in %2 s and measured against layer %3 mm.")
                       .arg(name)
                       .arg(done->seconds, 0, 'f', 1)
                       .arg(done->depthMm(), 0, 'f', 2));
        pairsBox_->setVisible(!pairs_.empty());
        emit recordChanged();
    } else {
        try {
            std::rethrow_exception(done->error);
        } catch (const CancelledError&) {
            setMessage(tr("Cancelled: nothing changed."));
        } catch (const InvalidInputError& e) {
            setMessage(tr("The scan %1 is refused, so nothing was changed.\n%2\nIs it a scan "
                          "of this tooth? If so, pick 3 or more point pairs below as the fit's "
                          "start.")
                           .arg(name, errorDetail(e)));
            pairsBox_->show();
        } catch (const std::exception& e) {
            setMessage(tr("The scan %1 could not be compared, so nothing was changed.\n%2")
                           .arg(name, userMessage(e)));
        }
    }
    fillPairs();
    showFit();
    fillRegions();
    updateView();
    emit compared();
}

void VerifyPanel::accept(const std::shared_ptr<const AfterCutComparison>& done) {
    accepted_ = done;
    acceptedRecord_ = recordOf(*done);
    scanTree_.reset();
    dropTouchUp(QString());
    updatePrediction();
    if (!map_->isChecked() && !overlay_->isChecked()) map_->setChecked(true);
}

// The saved comparison measured again: the same as saved, or what differs; refused or
// cancelled, the saved record stays shown.
void VerifyPanel::finishRestore(const std::shared_ptr<const AfterCutComparison>& done) {
    const QString name = QFileInfo(runPath_).fileName();
    if (done->error) {
        QString why = tr("measuring it again was cancelled");
        try {
            std::rethrow_exception(done->error);
        } catch (const CancelledError&) {
        } catch (const InvalidInputError& e) {
            why = tr("measured again, its fit is refused (%1)").arg(errorDetail(e));
        } catch (const std::exception& e) {
            why = tr("measuring it again failed (%1)").arg(userMessage(e));
        }
        keepSaved(why);
        return;
    }
    const AfterCutRecord saved = *saved_;
    accept(done);
    saved_.reset();
    savedShown_ = false;
    const std::string difference = recordDifference(saved, *acceptedRecord_);
    if (difference.empty())
        setMessage(tr("Reopened with the project: %1 (SHA-256 %2…) measured again from its file "
                      "with the saved fit, identical to the saved comparison.")
                       .arg(name, QString::fromStdString(saved.afterScanSha256.substr(0, 12))));
    else {
        setMessage(tr("Reopened with the project: %1 measured again from its file, but not as "
                      "saved (%2). The figures below are the new ones.")
                       .arg(name, QString::fromStdString(difference)));
        emit recordChanged();
    }
}

void VerifyPanel::setMessage(const QString& text) {
    messageText_ = text;
    message_->setText(text);
    message_->setStyleSheet(text.contains(tr("nothing was changed"))
                                ? "QLabel { color: rgb(180, 30, 20); font-weight: bold; }"
                                : QString());
}

QString VerifyPanel::figuresText() const {
    return figures_->text();
}

void VerifyPanel::showFit() {
    const AfterCutComparison* c = comparison();
    touchUpButton_->setEnabled(c != nullptr && !touchUpBusy_);
    map_->setEnabled(c != nullptr);
    overlay_->setEnabled(c != nullptr);
    if (!c && saved_) {
        const AfterCutRecord& r = *saved_;
        figures_->setText(
            tr("<b>From the project's saved comparison</b> (%1): %2, layer %3 mm"
               "<table cellspacing=2>%4</table><b>Deviation</b>"
               "%5<i>%6</i>")
                .arg((savedShown_ ? savedNote_ : tr("being measured again")).toHtmlEscaped(),
                     QFileInfo(QString::fromStdString(r.afterScanPath)).fileName().toHtmlEscaped())
                .arg(r.depthMm, 0, 'f', 2)
                .arg(fitRows(r.rmsMm, r.inlierFraction, r.overlapMm2, r.preparationCoverage),
                     deviationTable(r.residual, r.overcut, r.toleranceMm, nullptr),
                     noPredictionText().toHtmlEscaped()));
        return;
    }
    if (!c) {
        figures_->clear();
        return;
    }
    const AfterScanFaults& faults = c->after->faults;
    const AfterCutDeviation& d = c->deviation;
    QString rows =
        fitRows(c->fit.rmsMm, c->fit.inlierFraction, c->fit.overlapMm2, c->fit.preparationCoverage);
    const Eigen::AngleAxisd turn(c->fit.scanToDesign.rotation);
    rows += QString("<tr><td>%1</td><td>%2</td></tr>")
                .arg(tr("Moved by"), tr("%1° and %2 mm")
                                         .arg(turn.angle() * 180.0 / M_PI, 0, 'f', 2)
                                         .arg(c->fit.scanToDesign.translation.norm(), 0, 'f', 2));
    QString notes = tr("%1 vertices, %2 faces")
                        .arg(c->after->mesh.vertexCount())
                        .arg(c->after->mesh.faceCount());
    if (faults.nonManifoldEdges || faults.nonManifoldVertices || faults.degenerateFaces ||
        faults.selfIntersectingFaces > 0)
        notes += tr("; kept as they are: %1 non-manifold edges, %2 non-manifold vertices, %3 "
                    "degenerate faces%4")
                     .arg(faults.nonManifoldEdges)
                     .arg(faults.nonManifoldVertices)
                     .arg(faults.degenerateFaces)
                     .arg(faults.selfIntersectingFaces > 0
                              ? tr(", %1 self-intersecting faces").arg(faults.selfIntersectingFaces)
                              : QString());
    if (c->fit.facesInward) notes += tr("; its faces turned inward, turned back");
    const QString predictedNote =
        prediction() ? tr("Predicted: the plan's simulated cut read at the same places.")
                     : noPredictionText();
    figures_->setText(
        tr("<b>Fit</b> (untouched surface, %1 mm past the margin left out)"
           "<table cellspacing=2>%2</table>%3<br><br><b>Deviation</b> from the layer "
           "%4 mm%5<i>%6</i>")
            .arg(mm3(c->bandMm), rows, notes.toHtmlEscaped())
            .arg(c->depthMm(), 0, 'f', 2)
            .arg(deviationTable(d.residual, d.overcut, c->request.toleranceMm, prediction()),
                 predictedNote.toHtmlEscaped()));
}

void VerifyPanel::setSimulationSource(std::function<const CutSimulationResult*()> source) {
    simulation_ = std::move(source);
    simulationChanged();
}

void VerifyPanel::simulationChanged() {
    updatePrediction();
    showFit();
    fillRegions();
}

void VerifyPanel::updatePrediction() {
    prediction_.reset();
    const CutSimulationResult* simulated = simulation_ ? simulation_() : nullptr;
    if (accepted_ && simulated) prediction_ = predictionAtScan(*accepted_, *simulated);
}

QString VerifyPanel::noPredictionText() const {
    if (prediction_) return QString();
    if (!accepted_ && saved_)
        return tr(
            "The simulated cut's prediction is read at the places of the scan: it shows "
            "once the scan is measured again.");
    const CutSimulationResult* simulated = simulation_ ? simulation_() : nullptr;
    if (simulated)
        return tr(
            "The simulated cut of this plan has no result for this layer: simulate the cut "
            "again in the Check step to see its prediction here.");
    return tr(
        "No prediction beside it: this plan's cut has not been simulated. Press Simulate "
        "the cut in the Check step to see here what the plan said the bur would leave.");
}

void VerifyPanel::fillRegions() {
    regionList_.clear();
    const AfterCutComparison* c = comparison();
    const ScanPrediction* p = prediction();
    const std::vector<DeviationIsland>* residual = c        ? &c->deviation.residualIslands
                                                   : saved_ ? &saved_->residualIslands
                                                            : nullptr;
    const std::vector<DeviationIsland>* overcut = c        ? &c->deviation.overcutIslands
                                                  : saved_ ? &saved_->overcutIslands
                                                           : nullptr;
    const auto add = [this](const std::vector<DeviationIsland>* islands, bool isResidual,
                            const std::vector<double>* predictedMm) {
        if (!islands) return;
        for (size_t k = 0; k < islands->size(); ++k) {
            Region region{isResidual, (*islands)[k], std::nullopt};
            // In the region's sense, as its max: material left, or how far past the design.
            if (predictedMm && k < predictedMm->size())
                region.predictedMm = isResidual ? (*predictedMm)[k] : -(*predictedMm)[k];
            regionList_.push_back(region);
        }
    };
    add(residual, true, p ? &p->residualAtPeakMm : nullptr);
    add(overcut, false, p ? &p->overcutAtPeakMm : nullptr);
    regionTable_->setRowCount(int(regionList_.size()));
    regionTable_->setColumnHidden(2, p == nullptr);
    int residualCount = 0, overcutCount = 0;
    for (int r = 0; r < int(regionList_.size()); ++r) {
        const Region& region = regionList_[size_t(r)];
        auto* name =
            new QTableWidgetItem(region.residual ? tr("Material left %1").arg(++residualCount)
                                                 : tr("Cut too deep %1").arg(++overcutCount));
        name->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
        name->setForeground(region.residual ? QColor(30, 70, 200) : QColor(190, 30, 20));
        regionTable_->setItem(r, 0, name);
        regionTable_->setItem(r, 1, resultCell(mm3(region.island.maxMm)));
        regionTable_->setItem(r, 2,
                              resultCell(region.predictedMm ? mm3(*region.predictedMm) : tr("—")));
        regionTable_->setItem(r, 3, resultCell(QString::number(region.island.areaMm2, 'f', 2)));
        regionTable_->setItem(r, 4, resultCell(pointText(region.island.centroid, 1)));
    }
    regionTable_->setEnabled(!regionList_.empty());
}

void VerifyPanel::flyToRegion(int row) {
    if (row < 0 || row >= int(regionList_.size()) || !viewport_->mesh()) return;
    const DeviationIsland& island = regionList_[size_t(row)].island;
    const Camera& camera = viewport_->camera();
    flyFrom_ = camera.target();
    flyFromRadiusMm_ = camera.distance() * std::tan(0.5 * camera.fieldOfViewY()) / kFitMargin;
    flyTo_ = island.centroid;
    // The region with a millimetre of its surroundings, never closer than a 3 mm field.
    flyToRadiusMm_ = std::max(1.5, std::sqrt(island.areaMm2 / M_PI) + 1.0);
    flightClock_.start();
    flight_.start();
    if (regionTable_->currentRow() != row) regionTable_->selectRow(row);
}

void VerifyPanel::flyStep() {
    const double s = std::min(1.0, double(flightClock_.elapsed()) / kFlightMs);
    const double t = s * s * (3.0 - 2.0 * s);  // eased in and out
    const Vec3 centre = flyFrom_ + t * (flyTo_ - flyFrom_);
    const double radius = flyFromRadiusMm_ * std::pow(flyToRadiusMm_ / flyFromRadiusMm_, t);
    ViewportWidget::ViewState state = viewport_->viewState();
    const Camera& c = state.camera;
    state.camera.fit(
        {centre + radius * c.right(), centre - radius * c.right(), centre + radius * c.up(),
         centre - radius * c.up(), centre + radius * c.backward(), centre - radius * c.backward()},
        kFitMargin);
    state.navigated = true;
    viewport_->setViewState(state);
    if (s >= 1.0) flight_.stop();
}

bool VerifyPanel::planTouchUpPass() {
    const AfterCutComparison* c = comparison();
    if (!c || touchUpBusy_) return false;
    touchUpBusy_ = true;
    touchUpButton_->setEnabled(false);
    touchUpLabel_->setText(tr("Planning the touch-up …"));
    auto planned = std::make_shared<TouchUp>();
    const std::optional<Vec3> up = up_ ? up_() : std::nullopt;
    touchUpFuture_ = runInBackground(
        this, [comparison = accepted_, up, planned] { *planned = planTouchUpOf(*comparison, up); },
        [this, comparison = accepted_, planned](std::exception_ptr error) {
            touchUpBusy_ = false;
            touchUpButton_->setEnabled(comparison == accepted_ && accepted_);
            if (comparison != accepted_) return;  // a new scan or plan meanwhile
            if (error) {
                dropTouchUp(tr("The touch-up is refused.\n%1").arg(refusalDetail(error)));
                return;
            }
            const double tol = comparison->request.toleranceMm;
            if (planned->layer.passes.empty()) {
                dropTouchUp(
                    planned->residualPoints.empty()
                        ? tr("Nothing to touch up: no material is left above %1 mm.").arg(mm3(tol))
                        : tr("Nothing the bur can reach: the %1 floor points with material left "
                             "lie in a groove tighter than the ball.")
                              .arg(planned->unreachable));
                return;
            }
            touchUp_ = std::make_shared<const LayerPath>(planned->layer);
            touchUpText_ =
                tr("Touch-up planned: %1 passes, %2 points in %3 level(s), %4 mm of path, about "
                   "%5 s. Send it in the Robot step (Check path, then its Touch-up row).")
                    .arg(touchUp_->passes.size())
                    .arg(pointCount(*touchUp_))
                    .arg(planned->levels)
                    .arg(pathLength(*touchUp_), 0, 'f', 1)
                    .arg(estimatedSeconds(*touchUp_), 0, 'f', 0);
            touchUpLabel_->setText(touchUpText_);
            emit touchUpChanged();
        });
    return true;
}

void VerifyPanel::dropTouchUp(const QString& why) {
    const bool had = touchUp_ != nullptr;
    touchUp_.reset();
    touchUpText_ = why;
    touchUpLabel_->setText(why);
    if (had || !why.isEmpty()) emit touchUpChanged();
}

const ColourLegend* VerifyPanel::legend() const {
    return legend_;
}

QString VerifyPanel::touchUpText() const {
    return touchUpText_;
}

void VerifyPanel::setPairs(const std::vector<PointPair>& pairs) {
    pairs_ = pairs;
    clickedPair_ = -1;
    pairsBox_->show();
    fillPairs();
}

void VerifyPanel::fillPairs() {
    pairTable_->setRowCount(int(pairs_.size()));
    for (int r = 0; r < int(pairs_.size()); ++r) {
        const PointPair& p = pairs_[size_t(r)];
        pairTable_->setItem(r, 0, resultCell(p.model.allFinite() ? pointText(p.model) : tr("—")));
        pairTable_->setItem(r, 1, resultCell(p.robot.allFinite() ? pointText(p.robot) : tr("—")));
    }
    int complete = 0;
    for (const PointPair& p : pairs_) complete += p.model.allFinite() && p.robot.allFinite();
    fitPairs_->setEnabled(complete >= 3 && !run_.running());
}

int VerifyPanel::pairRowToPick(bool onCutScan) const {
    if (clickedPair_ >= 0 && clickedPair_ < int(pairs_.size())) return clickedPair_;
    for (int r = 0; r < int(pairs_.size()); ++r) {
        const PointPair& p = pairs_[size_t(r)];
        if (!(onCutScan ? p.robot : p.model).allFinite()) return r;
    }
    return int(pairs_.size());
}

void VerifyPanel::showPairs() {
    pairsBox_->show();
    setMessage(
        tr("Pick 3 or more pairs: Pick on tooth, then click the point on the tooth's scan; "
           "Pick on cut scan, then click the same point on the cut tooth's scan. Then Fit "
           "from pairs."));
}

void VerifyPanel::pickPairPoint(int row, bool onCutScan) {
    if (row < 0 || row > int(pairs_.size())) return;
    const AfterCutComparison* read = last_ && last_->after ? last_.get() : nullptr;
    if (onCutScan && !read) {
        setMessage(tr("Import the scan of the cut tooth first, then pick on it."));
        return;
    }
    if (onCutScan)
        showCutScanForPicking();
    else
        releaseView();
    setMessage(onCutScan ? tr("Click the point of pair %1 on the cut tooth's scan.").arg(row + 1)
                         : tr("Click the point of pair %1 on the tooth's scan.").arg(row + 1));
    viewport_->pickSurfacePoint([this, row, onCutScan](const Vec3& picked) {
        if (row == int(pairs_.size())) pairs_.push_back({Vec3::Constant(NAN), Vec3::Constant(NAN)});
        if (row >= int(pairs_.size())) return;
        if (onCutScan)
            pairs_[size_t(row)].robot = picked - pickOffset_;
        else
            pairs_[size_t(row)].model = picked;
        // The next pick goes into the next pair unless the dentist clicks a row again.
        clickedPair_ = -1;
        fillPairs();
        pairTable_->selectRow(row);
        setMessage(tr("Pair %1: %2 picked.")
                       .arg(row + 1)
                       .arg(onCutScan ? tr("cut tooth's point") : tr("tooth's point")));
        if (onCutScan) releaseView();
        updateView();
    });
}

bool VerifyPanel::fitFromPairs() {
    std::vector<PointPair> complete;
    for (const PointPair& p : pairs_)
        if (p.model.allFinite() && p.robot.allFinite()) complete.push_back(p);
    if (complete.size() < 3 || runPath_.isEmpty()) {
        setMessage(tr("The fit from pairs needs the cut tooth's scan imported and 3 or more "
                      "complete pairs (%1 now).")
                       .arg(complete.size()));
        return false;
    }
    pairs_ = complete;
    fillPairs();
    return importScan(runPath_, true);
}

// The cut tooth's scan as read, moved beside the tooth (centroid on centroid) so that it is in
// view to pick on, whatever frame the scanner gave it.
void VerifyPanel::showCutScanForPicking() {
    const TriangleMesh& after = last_->after->mesh;
    pickOffset_ =
        (viewport_->mesh() ? centroidOf(*viewport_->mesh()) : Vec3::Zero()) - centroidOf(after);
    TriangleMesh moved = after;
    for (Vec3& p : moved.positions) p += pickOffset_;
    legend_->hide();
    takeViewport();
    shown_ = std::make_shared<const TriangleMesh>(std::move(moved));
    viewport_->setPreparation(shown_, {});
}

void VerifyPanel::setMapShown(bool shown) {
    map_->setChecked(shown);
}

bool VerifyPanel::mapShown() const {
    return map_->isChecked();
}

void VerifyPanel::setOverlayShown(bool shown) {
    overlay_->setChecked(shown);
}

bool VerifyPanel::overlayShown() const {
    return overlay_->isChecked();
}

void VerifyPanel::updateView() {
    const AfterCutComparison* c = comparison();
    if (!c || (!map_->isChecked() && !overlay_->isChecked())) {
        releaseView();
        return;
    }
    takeViewport();
    if (overlay_->isChecked()) {
        std::vector<FaceRegion> regions;
        shown_ = overlayMesh(c->design().mesh, *c->registered, &regions);
        legend_->hide();
        viewport_->setPreparation(shown_, std::move(regions));
        return;
    }
    shown_ = c->registered;
    viewport_->setPreparation(shown_, {});
    DeviationScale scale;
    scale.toleranceMm = c->request.toleranceMm;
    std::vector<float> values(c->deviation.deviationMm.size());
    for (size_t v = 0; v < values.size(); ++v)
        values[v] = scale.mapped(c->deviation.deviationMm[v]);
    viewport_->setVertexScalars(std::move(values), scale.low(), scale.high(),
                                ColourRampKind::Diverging);
    legend_->setScale(scale);
    legend_->move(10, 10);
    legend_->show();
    legend_->raise();
}

// Before this panel draws on the viewport: the bur path's lines would hide the map.
void VerifyPanel::takeViewport() {
    if (shown_) return;
    burPath_ = viewport_->burPath();
    viewport_->setBurPath({});
}

void VerifyPanel::releaseView() {
    legend_->hide();
    if (!shown_) return;
    const bool ours = viewport_->preparation() == shown_.get();
    shown_.reset();
    if (ours && viewport_->burPath().empty()) viewport_->setBurPath(std::move(burPath_));
    burPath_.clear();
    if (ours) emit viewReleased();
}

std::optional<ClosestPoint> VerifyPanel::closestOnMap(const Vec3& point) const {
    const AfterCutComparison* c = comparison();
    if (!c || !map_->isChecked() || shown_ != c->registered) return std::nullopt;
    if (!scanTree_) {
        auto* self = const_cast<VerifyPanel*>(this);
        self->scanTree_ = std::make_unique<ClosestPointTree>(*c->registered);
    }
    return scanTree_->closest(point);
}

std::optional<double> VerifyPanel::deviationAt(const Vec3& point) const {
    const std::optional<ClosestPoint> at = closestOnMap(point);
    if (!at) return std::nullopt;
    return valueAtClosest(*comparison()->registered, *at, comparison()->deviation.deviationMm);
}

std::optional<double> VerifyPanel::predictedAt(const Vec3& point) const {
    const std::optional<ClosestPoint> at = prediction_ ? closestOnMap(point) : std::nullopt;
    if (!at) return std::nullopt;
    return valueAtClosest(*comparison()->registered, *at, prediction_->deviationMm);
}

void VerifyPanel::readPointer(const QPoint& at) {
    const std::optional<Vec3> p = viewport_->surfacePointAt(at);
    const std::optional<double> d = p ? deviationAt(*p) : std::nullopt;
    if (!d) return;
    const double tol = comparison()->request.toleranceMm;
    QString text = tr("Cut tooth: %1").arg(deviationWords(*d, tol));
    if (const std::optional<double> predicted = predictedAt(*p))
        text += tr("; predicted: %1").arg(deviationWords(*predicted, tol));
    emit statusMessage(text);
}

std::optional<ReportImage> VerifyPanel::reportMap() {
    const AfterCutComparison* c = comparison();
    if (!c) return std::nullopt;
    const ViewportWidget::ViewState view = viewport_->viewState();
    const bool map = map_->isChecked(), overlay = overlay_->isChecked();
    map_->setChecked(true);
    viewport_->setView(ToothView::Labial);
    QImage image = viewport_->grabFramebuffer();
    std::optional<ReportImage> out;
    if (!image.isNull()) {
        QPainter painter(&image);
        legend_->render(&painter, QPoint(10, 10));
        painter.end();
        QByteArray png;
        QBuffer buffer(&png);
        if (buffer.open(QIODevice::WriteOnly) && image.save(&buffer, "PNG"))
            out = ReportImage{tr("Scan of the cut tooth against the layer at %1 mm: blue material "
                                 "left, white on the design (±%2 mm), red cut too deep")
                                  .arg(c->depthMm(), 0, 'f', 2)
                                  .arg(c->request.toleranceMm, 0, 'f', 2)
                                  .toStdString(),
                              std::string(png.constData(), size_t(png.size()))};
    }
    overlay_->setChecked(overlay);
    map_->setChecked(map);
    viewport_->setViewState(view);
    return out;
}

}  // namespace vp
