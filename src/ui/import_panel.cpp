#include "import_panel.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <algorithm>
#include <cmath>

#include "design/tooth_number.h"
#include "mesh/adjacency.h"
#include "user_messages.h"

namespace vp {

namespace {

constexpr int kProgressSteps = 1000;

QString describeScan(const TriangleMesh& scan) {
    const MeshAdjacency adjacency(scan);
    const BoundingBox box = boundingBox(scan);
    const Vec3 size = box.max - box.min;
    QString topology =
        adjacency.isClosed()
            ? QObject::tr("closed")
            : QObject::tr("open (%1 border edges)").arg(adjacency.boundaryEdgeCount());
    if (adjacency.nonManifoldEdgeCount() > 0)
        topology += QObject::tr(", %1 non-manifold edges").arg(adjacency.nonManifoldEdgeCount());
    return QObject::tr("<b>Scan</b><br>%1 triangles, %2 vertices<br>%3<br>Size %4 × %5 × %6 mm")
        .arg(scan.faceCount())
        .arg(scan.vertexCount())
        .arg(topology)
        .arg(size.x(), 0, 'f', 2)
        .arg(size.y(), 0, 'f', 2)
        .arg(size.z(), 0, 'f', 2);
}

}  // namespace

ImportPanel::ImportPanel(QWidget* parent) : QWidget(parent) {
    auto* column = new QVBoxLayout(this);
    scanInfo_ = new QLabel(tr("Open a scan (File → Open, or drop an STL, PLY or OBJ file)."), this);
    scanInfo_->setObjectName("scanInfo");
    scanInfo_->setWordWrap(true);
    scanInfo_->setTextFormat(Qt::RichText);
    column->addWidget(scanInfo_);
    toothInfo_ = new QLabel(this);
    toothInfo_->setObjectName("toothInfo");
    toothInfo_->setWordWrap(true);
    toothInfo_->setTextFormat(Qt::PlainText);
    column->addWidget(toothInfo_);

    column->addWidget(new QLabel(tr("<b>Simplify</b> (quadric edge collapse)"), this));
    auto* form = new QFormLayout;
    byFaces_ = new QRadioButton(tr("Faces"), this);
    byError_ = new QRadioButton(tr("Max error"), this);
    auto* group = new QButtonGroup(this);
    group->addButton(byFaces_);
    group->addButton(byError_);
    byFaces_->setChecked(true);
    faces_ = new QSpinBox(this);
    faces_->setRange(100, 10000000);
    faces_->setSingleStep(500);
    faces_->setValue(5000);
    faces_->setToolTip(tr("Stop once the scan has at most this many triangles"));
    error_ = new QDoubleSpinBox(this);
    error_->setRange(0.001, 1.0);
    error_->setDecimals(3);
    error_->setSingleStep(0.005);
    error_->setValue(0.02);
    error_->setSuffix(tr(" mm"));
    error_->setToolTip(tr("Keep the Hausdorff distance to the scan within this"));
    form->addRow(byFaces_, faces_);
    form->addRow(byError_, error_);
    column->addLayout(form);
    connect(faces_, qOverload<int>(&QSpinBox::valueChanged), byFaces_,
            [this] { byFaces_->setChecked(true); });
    connect(error_, qOverload<double>(&QDoubleSpinBox::valueChanged), byError_,
            [this] { byError_->setChecked(true); });

    auto* buttons = new QHBoxLayout;
    simplify_ = new QPushButton(tr("Simplify"), this);
    simplify_->setObjectName("simplify");
    simplify_->setToolTip(tr("Simplify the scan in the background; Edit → Undo brings it back"));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName("cancelSimplify");
    cancel_->setEnabled(false);
    buttons->addWidget(simplify_);
    buttons->addWidget(cancel_);
    column->addLayout(buttons);
    connect(simplify_, &QPushButton::clicked, this, &ImportPanel::startSimplification);
    connect(cancel_, &QPushButton::clicked, this, &ImportPanel::cancelSimplification);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, kProgressSteps);
    progress_->setTextVisible(false);
    progress_->setMaximumHeight(10);
    progress_->hide();
    column->addWidget(progress_);
    result_ = new QLabel(this);
    result_->setObjectName("simplifyResult");
    result_->setWordWrap(true);
    column->addWidget(result_);

    frameAxes_ = new QCheckBox(tr("Tooth frame axes (PCA)"), this);
    frameAxes_->setToolTip(
        tr("Principal axes from the centroid: red the long axis, green the mesio-distal, blue "
           "the labio-lingual (feed) axis; the orange arrow is the feed direction"));
    connect(frameAxes_, &QCheckBox::toggled, this, &ImportPanel::frameAxesToggled);
    column->addWidget(frameAxes_);
    column->addStretch(1);

    progressTimer_.setInterval(50);
    connect(&progressTimer_, &QTimer::timeout, this, [this] {
        progress_->setValue(static_cast<int>(std::lround(fraction_.load() * kProgressSteps)));
    });
    connect(&watcher_, &QFutureWatcher<Run>::finished, this, &ImportPanel::finish);
}

ImportPanel::~ImportPanel() {
    cancelRequested_ = true;
    watcher_.waitForFinished();
}

void ImportPanel::setScan(std::shared_ptr<const TriangleMesh> scan) {
    scan_ = std::move(scan);
    scanInfo_->setText(scan_ ? describeScan(*scan_) : QString());
    faces_->setMaximum(std::max(100, scan_ ? scan_->faceCount() : 100));
    // An undo brings the scan before the simplification back: its result is no longer shown.
    if (!watcher_.isRunning())
        result_->setText(scan_ && scan_ == resultScan_.lock() ? resultText_ : QString());
}

void ImportPanel::setTooth(int fdiTooth, const QString& source) {
    const QString name = QString::fromStdString(permanentToothName(fdiTooth));
    QString text = tr("Tooth %1, %2, %3.").arg(fdiTooth).arg(name, source);
    if (!isIncisor(fdiTooth))
        text +=
            tr("\nThis is not an incisor: the views and the preparation are made for "
               "incisors; check the mesial view and the preparation with care.");
    toothInfo_->setText(text);
}

QString ImportPanel::toothText() const {
    return toothInfo_->text();
}

void ImportPanel::setTargetFaces(int faces) {
    faces_->setValue(faces);
    byFaces_->setChecked(true);
}

void ImportPanel::setMaxErrorMm(double mm) {
    error_->setValue(mm);
    byError_->setChecked(true);
}

QString ImportPanel::resultText() const {
    return result_->text();
}

QString ImportPanel::scanText() const {
    return scanInfo_->text();
}

bool ImportPanel::startSimplification() {
    if (watcher_.isRunning()) return false;
    if (!scan_) {
        result_->setText(tr("Open a scan first."));
        return false;
    }
    SimplifyOptions options;
    if (byFaces_->isChecked())
        options.targetFaces = faces_->value();
    else
        options.maxErrorMm = error_->value();
    fraction_ = 0.0;
    cancelRequested_ = false;
    options.progress = [this](double f) {
        fraction_ = f;
        return !cancelRequested_.load();
    };
    showRunning(true);
    result_->setText(tr("Simplifying..."));
    watcher_.setFuture(QtConcurrent::run([scan = scan_, options] {
        Run run;
        run.original = scan;
        QElapsedTimer timer;
        timer.start();
        try {
            run.result = simplifyMesh(*scan, options);
            run.mesh = std::make_shared<TriangleMesh>(std::move(run.result.mesh));
        } catch (...) {
            run.error = std::current_exception();
        }
        run.seconds = timer.nsecsElapsed() / 1e9;
        return run;
    }));
    return true;
}

void ImportPanel::cancelSimplification() {
    if (watcher_.isRunning()) cancelRequested_ = true;
}

void ImportPanel::showRunning(bool running) {
    simplify_->setEnabled(!running);
    cancel_->setEnabled(running);
    progress_->setVisible(running);
    progress_->setValue(0);
    if (running)
        progressTimer_.start();
    else
        progressTimer_.stop();
}

void ImportPanel::finish() {
    Run run = watcher_.result();
    showRunning(false);
    if (run.error) {
        try {
            std::rethrow_exception(run.error);
        } catch (const std::exception& e) {
            result_->setText(
                tr("Simplification stopped: %1 The scan is unchanged.").arg(userMessage(e)));
        }
    } else if (run.original != scan_) {
        result_->setText(tr("The scan changed meanwhile: simplify again."));
    } else {
        resultText_ = tr("%1 → %2 triangles in %3 s; Hausdorff distance to the scan %4 mm")
                          .arg(run.original->faceCount())
                          .arg(run.mesh->faceCount())
                          .arg(run.seconds, 0, 'f', 2)
                          .arg(run.result.hausdorffMm, 0, 'f', 3);
        resultScan_ = run.mesh;
        result_->setText(resultText_);
        emit simplified(run.original, run.mesh);
    }
    emit simplificationEnded();
}

}  // namespace vp
