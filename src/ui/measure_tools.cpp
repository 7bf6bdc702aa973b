#include "measure_tools.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "cross_section_view.h"
#include "design/margin_wall_angle.h"
#include "design/preparation.h"
#include "mesh/adjacency.h"
#include "mesh/closest_point.h"
#include "mesh/geodesic_distance.h"
#include "user_messages.h"
#include "viewport_widget.h"

namespace vp {

namespace {

const QString kOwner = QStringLiteral("measure");
constexpr double kWallRadiusMm = 0.5;     // the wall's faces this near the click make its plane
constexpr double kOffsetStepMm = 0.01;    // the section's offset, finer than a pixel's width
constexpr double kOutlineMarginMm = 1.0;  // the dragged plane's outline beyond the tooth
const Rgb kPointColour{1.0f, 0.95f, 0.35f};
constexpr double kPointRadiusMm = 0.12;

QString mmText(double mm) {
    return QString::number(mm, 'f', 2) + " mm";
}

}  // namespace

MeasureTools::MeasureTools(ViewportWidget* viewport, DepthAt depthAt, LayerShown layerShown,
                           QWidget* parent)
    : QWidget(parent),
      viewport_(viewport),
      depthAt_(std::move(depthAt)),
      layerShown_(std::move(layerShown)) {
    setObjectName("measureTools");
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);

    auto* onModel = new QGroupBox(tr("Measure on the model"), this);
    auto* measureColumn = new QVBoxLayout(onModel);
    auto* buttons = new QGridLayout;
    const struct {
        const char* name;
        const char* text;
        const char* tip;
        Tool tool;
    } tools[] = {
        {"measureDistance", QT_TR_NOOP("Distance"),
         QT_TR_NOOP("Click two points: the distance straight and along the surface"),
         Tool::Distance},
        {"measureDepth", QT_TR_NOOP("Depth"),
         QT_TR_NOOP("Click a point of the preparation: the depth removed there"), Tool::Depth},
        {"measureWallAngle", QT_TR_NOOP("Wall angle"),
         QT_TR_NOOP("Click a point of the margin: the wall's angle to the insertion direction"),
         Tool::WallAngle},
    };
    int k = 0;
    for (const auto& t : tools) {
        auto* button = new QPushButton(tr(t.text), onModel);
        button->setObjectName(t.name);
        button->setToolTip(tr(t.tip));
        const Tool tool = t.tool;
        connect(button, &QPushButton::clicked, this, [this, tool] { startTool(tool); });
        buttons->addWidget(button, k / 2, k % 2);  // two columns: the step's panel is narrow
        ++k;
    }
    // Named by what it clears: the Measure step's other clear is the robot's poses.
    auto* clear = new QPushButton(tr("Clear measurements"), onModel);
    clear->setObjectName("clearMeasurements");
    clear->setToolTip(tr("Removes the distances, depths and wall angles drawn on the model"));
    connect(clear, &QPushButton::clicked, this, &MeasureTools::clearMeasurements);
    buttons->addWidget(clear, k / 2, k % 2);
    measureColumn->addLayout(buttons);
    message_ = new QLabel(onModel);
    message_->setObjectName("measureMessage");
    message_->setWordWrap(true);
    measureColumn->addWidget(message_);
    results_ = new QListWidget(onModel);
    results_->setObjectName("measureResults");
    results_->setMaximumHeight(90);
    measureColumn->addWidget(results_);
    column->addWidget(onModel);

    auto* clip = new QGroupBox(tr("Clip and section"), this);
    auto* clipColumn = new QVBoxLayout(clip);
    crownOnly_ = new QCheckBox(tr("Crown only (hide the root)"), clip);
    crownOnly_->setObjectName("crownOnly");
    connect(crownOnly_, &QCheckBox::toggled, this, &MeasureTools::updateClipPlanes);
    clipColumn->addWidget(crownOnly_);
    auto* sectionRow = new QHBoxLayout;
    sectionRow->addWidget(new QLabel(tr("Section:"), clip));
    sectionChoice_ = new QComboBox(clip);
    sectionChoice_->setObjectName("sectionPlane");
    sectionChoice_->addItems(
        {tr("none"), tr("labial – palatal"), tr("mesial – distal"), tr("across the crown")});
    sectionRow->addWidget(sectionChoice_, 1);
    clipColumn->addLayout(sectionRow);
    auto* offsetRow = new QHBoxLayout;
    offset_ = new QSlider(Qt::Horizontal, clip);
    offset_->setObjectName("sectionOffset");
    offset_->setToolTip(
        tr("Drag to move the section plane through the tooth (or drag its grip in the view)"));
    offset_->setSingleStep(10);  // the arrow keys: 0.1 mm
    offset_->setPageStep(100);   // 1 mm
    offsetText_ = new QLabel(mmText(0.0), clip);
    offsetText_->setObjectName("sectionOffsetText");
    offsetText_->setMinimumWidth(offsetText_->fontMetrics().horizontalAdvance("−10.00 mm"));
    offsetRow->addWidget(offset_, 1);
    offsetRow->addWidget(offsetText_);
    clipColumn->addLayout(offsetRow);
    clipAtSection_ = new QCheckBox(tr("Hide the tooth in front of the section"), clip);
    clipAtSection_->setObjectName("clipAtSection");
    connect(clipAtSection_, &QCheckBox::toggled, this, &MeasureTools::updateClipPlanes);
    clipColumn->addWidget(clipAtSection_);
    sectionView_ = new CrossSectionView(viewport_, clip, "measureSection");
    sectionView_->hide();
    clipColumn->addWidget(sectionView_);
    column->addWidget(clip);
    connect(sectionChoice_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int index) { setSection(static_cast<Section>(index), 0.0); });
    connect(offset_, &QSlider::valueChanged, this, &MeasureTools::sectionFromControls);
    offset_->setEnabled(false);
    clipAtSection_->setEnabled(false);
    setMessage(tr("Choose a tool, then click on the model."));
}

MeasureTools::~MeasureTools() = default;

void MeasureTools::setMessage(const QString& text) {
    messageText_ = text;
    message_->setText(text);
}

void MeasureTools::startTool(Tool tool) {
    firstPoint_.reset();
    const auto picked = [this, tool](const Vec3& p) {
        switch (tool) {
            case Tool::Distance:
                if (!firstPoint_) {
                    firstPoint_ = p;
                    setMessage(tr("Click the second point."));
                    viewport_->pickSurfacePoint([this](const Vec3& q) {
                        const Vec3 a = *firstPoint_;
                        firstPoint_.reset();
                        measureDistance(a, q);
                    });
                    return;
                }
                break;
            case Tool::Depth:
                measureDepth(p);
                break;
            case Tool::WallAngle:
                measureWallAngle(p);
                break;
        }
    };
    viewport_->pickSurfacePoint(picked);
    setMessage(tool == Tool::Distance ? tr("Click the first point on the model.")
               : tool == Tool::Depth  ? tr("Click a point of the preparation.")
                                      : tr("Click a point of the margin."));
}

// The tree and the connectivity cost a pass over the mesh: kept while the mesh shown is the
// same (the same object, size and a sample of its vertices: a moved depth moves them).
bool MeasureTools::prepareSurface() {
    const TriangleMesh* mesh = viewport_->shownMesh();
    if (!mesh) return false;
    std::vector<Vec3> sample;
    for (int v = 0; v < mesh->vertexCount(); v += 97) sample.push_back(mesh->positions[v]);
    if (mesh == surfaceMesh_ && sample == surfaceSample_ && closest_ &&
        closest_->faceCount() == mesh->faceCount())
        return true;
    adjacency_ = std::make_unique<MeshAdjacency>(*mesh);
    closest_ = std::make_unique<ClosestPointTree>(*mesh);
    surfaceMesh_ = mesh;
    surfaceSample_ = std::move(sample);
    return true;
}

bool MeasureTools::measureDistance(const Vec3& a, const Vec3& b) {
    if (!prepareSurface()) {
        setMessage(tr("Open a scan to measure on it."));
        return false;
    }
    Measurement m;
    m.tool = Tool::Distance;
    try {
        const ClosestPoint ca = closest_->closest(a), cb = closest_->closest(b);
        const GeodesicPath path =
            geodesicPath(*surfaceMesh_, *adjacency_, {ca.face, ca.point}, {cb.face, cb.point});
        m.points = {ca.point, cb.point};
        m.straightMm = (cb.point - ca.point).norm();
        m.surfaceMm = path.lengthMm;
        m.surfacePath = path.points;
    } catch (const std::exception& e) {
        setMessage(tr("The distance could not be measured.\n%1").arg(userMessage(e)));
        return false;
    }
    m.text = tr("%1 straight, %2 on the surface").arg(mmText(m.straightMm), mmText(m.surfaceMm));
    measurements_.push_back(std::move(m));
    setMessage(tr("Distance %1.").arg(measurements_.back().text));
    showMeasurements();
    return true;
}

bool MeasureTools::measureDepth(const Vec3& p) {
    const std::optional<double> depth =
        viewport_->showsPreparation() ? depthAt_(p) : std::optional<double>();
    if (!depth) {
        setMessage(tr("The depth is measured on a preparation: show one in the Depth step."));
        return false;
    }
    Measurement m;
    m.tool = Tool::Depth;
    m.points = {p};
    m.depthMm = *depth;
    m.text = tr("depth %1").arg(mmText(*depth));
    measurements_.push_back(std::move(m));
    setMessage(tr("Removed depth %1 at the point.").arg(mmText(*depth)));
    showMeasurements();
    return true;
}

bool MeasureTools::measureWallAngle(const Vec3& p) {
    const PreparationLayer* layer = viewport_->showsPreparation() ? layerShown_() : nullptr;
    if (!layer) {
        setMessage(tr("The wall is measured on a preparation: show one in the Depth step."));
        return false;
    }
    const Arrow arrow = viewport_->insertionArrow();
    const Vec3 insertion = (arrow.head - arrow.tail).normalized();
    const auto wall = marginWallAngleAt(layer->mesh, layer->regions, p, insertion, kWallRadiusMm);
    if (!wall) {
        setMessage(tr("No margin wall within %1 of the point: click on the margin.")
                       .arg(mmText(kWallRadiusMm)));
        return false;
    }
    Measurement m;
    m.tool = Tool::WallAngle;
    m.points = {p};
    m.wallAngleDeg = wall->angleDeg;
    m.text = tr("wall %1° to the insertion").arg(wall->angleDeg, 0, 'f', 1);
    measurements_.push_back(std::move(m));
    setMessage(tr("The margin wall is at %1° to the insertion direction (the orange arrow).")
                   .arg(wall->angleDeg, 0, 'f', 1));
    showMeasurements();
    return true;
}

void MeasureTools::clearMeasurements() {
    measurements_.clear();
    firstPoint_.reset();
    viewport_->pickSurfacePoint(nullptr);
    setMessage(tr("Choose a tool, then click on the model."));
    showMeasurements();
}

// Points as marks, a distance's path on the surface, and each figure beside what it measures
// (a distance's at its path's middle).
void MeasureTools::showMeasurements() {
    results_->clear();
    ViewportWidget::Annotations a;
    for (const Measurement& m : measurements_) {
        results_->addItem(m.text);
        for (const Vec3& p : m.points) a.marks.push_back({p, kPointColour, kPointRadiusMm});
        Vec3 at = m.points.front();
        if (m.tool == Tool::Distance) {
            a.lines.push_back(m.surfacePath);
            at = m.surfacePath[m.surfacePath.size() / 2];
        }
        a.labels.push_back({at, m.text, false});
    }
    if (active_) viewport_->setAnnotations(kOwner, std::move(a));
}

bool MeasureTools::crownOnly() const {
    return crownOnly_->isChecked();
}

void MeasureTools::setCrownOnly(bool crownOnly) {
    crownOnly_->setChecked(crownOnly);  // toggled: updateClipPlanes
}

void MeasureTools::setSection(Section section, double offsetMm) {
    section_ = section;
    const ToothDirections& d = viewport_->directions();
    sectionNormal_ = section == Section::LabioPalatal  ? d.mesial
                     : section == Section::MesioDistal ? d.labial
                                                       : d.incisal;
    sectionOrigin_ = d.crownCentre;
    // The slider spans the tooth along the normal.
    double low = 0.0, high = 0.0;
    if (const TriangleMesh* mesh = viewport_->mesh())
        for (const Vec3& p : mesh->positions) {
            low = std::min(low, (p - sectionOrigin_).dot(sectionNormal_));
            high = std::max(high, (p - sectionOrigin_).dot(sectionNormal_));
        }
    const QSignalBlocker blockSlider(offset_), blockChoice(sectionChoice_);
    sectionChoice_->setCurrentIndex(static_cast<int>(section));
    offset_->setRange(int(std::floor(low / kOffsetStepMm)), int(std::ceil(high / kOffsetStepMm)));
    const bool on = section != Section::None;
    offset_->setEnabled(on);
    clipAtSection_->setEnabled(on);
    sectionView_->setVisible(on);
    moveSection(offsetMm);
}

// The plane at the slider's step nearest `offsetMm` within the tooth, the slider and its figure
// following, cut and clipped again.
void MeasureTools::moveSection(double offsetMm) {
    const QSignalBlocker blockSlider(offset_);
    offset_->setValue(int(std::lround(offsetMm / kOffsetStepMm)));  // clamped to the range
    offsetMm_ = offset_->value() * kOffsetStepMm;
    offsetText_->setText(mmText(offsetMm_));
    updateClipPlanes();
    sectionView_->setShownOnModel(section_ != Section::None && active_);
}

void MeasureTools::sectionFromControls() {
    moveSection(offset_->value() * kOffsetStepMm);
}

// The plane's outline: the rectangle in the plane, along the section picture's axes, around
// what the tooth shows (the crown alone with the root hidden) seen along the normal, 1 mm
// beyond it. It keeps its size as the plane moves.
std::optional<DraggablePlane> MeasureTools::draggedPlane() const {
    const TriangleMesh* mesh = viewport_->mesh();
    if (section_ == Section::None || !sectionView_->hasCut() || !mesh) return std::nullopt;
    const Vec3 up = sectionView_->upAxis(), across = sectionView_->acrossAxis();
    const Vec3 at = sectionOrigin_ + offsetMm_ * sectionNormal_;
    const CervicalLimit& crown = viewport_->cervicalLimit();
    const double cervicalMm = crown.incisalTipMm - crown.crownLengthMm;
    Eigen::Vector2d low = Eigen::Vector2d::Constant(1e300), high = -low;
    for (const Vec3& p : mesh->positions) {
        if (crownOnly_->isChecked() && p.dot(crown.incisal) < cervicalMm) continue;
        const Eigen::Vector2d q((p - at).dot(across), (p - at).dot(up));
        low = low.cwiseMin(q);
        high = high.cwiseMax(q);
    }
    if (!(low.x() <= high.x())) return std::nullopt;
    const Eigen::Vector2d middle = 0.5 * (low + high),
                          half = 0.5 * (high - low) + Eigen::Vector2d::Constant(kOutlineMarginMm);
    DraggablePlane plane;
    plane.centre = at + middle.x() * across + middle.y() * up;
    plane.halfWidth = half.x() * across;
    plane.halfHeight = half.y() * up;
    plane.normal = sectionNormal_;
    plane.offsetMm = offsetMm_;
    return plane;
}

void MeasureTools::setClipAtSection(bool clip) {
    clipAtSection_->setChecked(clip);  // toggled: updateClipPlanes
}

// The crown: kept where p · incisal ≥ tip − crown length. The section: kept behind the plane,
// where p · normal ≤ its offset.
void MeasureTools::updateClipPlanes() {
    std::vector<ClipPlane> planes;
    if (crownOnly_->isChecked()) {
        const CervicalLimit& crown = viewport_->cervicalLimit();
        planes.push_back({crown.incisal, crown.incisalTipMm - crown.crownLengthMm});
    }
    if (section_ != Section::None && clipAtSection_->isChecked()) {
        const Vec3 at = sectionOrigin_ + offsetMm_ * sectionNormal_;
        planes.push_back({-sectionNormal_, -sectionNormal_.dot(at)});
    }
    if (active_) viewport_->setClipPlanes(planes);
    // Cut after clipping: the section of what is shown.
    if (section_ != Section::None)
        sectionView_->setPlane(sectionOrigin_ + offsetMm_ * sectionNormal_, sectionNormal_);
    if (active_)
        viewport_->setDraggablePlane(draggedPlane(),
                                     [this](double offsetMm) { moveSection(offsetMm); });
}

void MeasureTools::setActive(bool active) {
    active_ = active;
    if (!active) {
        viewport_->pickSurfacePoint(nullptr);
        viewport_->setAnnotations(kOwner, {});
        viewport_->setClipPlanes({});
        viewport_->setDraggablePlane(std::nullopt, nullptr);
        sectionView_->setShownOnModel(false);
        return;
    }
    showMeasurements();
    updateClipPlanes();
    sectionView_->setShownOnModel(section_ != Section::None);
}

}  // namespace vp
