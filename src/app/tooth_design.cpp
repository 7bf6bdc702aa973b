#include "tooth_design.h"

#include <cassert>

#include "design/removed_depth.h"

namespace vp {

ToothDesign::ToothDesign(const TriangleMesh& scan)
    : surface_(scan), editor_(surface_), reporter_(scan) {}

ToothDesign::~ToothDesign() = default;

void ToothDesign::updateMargin(const std::vector<Vec3>& points) {
    editor_.update(points);
    if (flipped_) editor_.flip();
    hasMargin_ = true;
    cutScan_ = std::make_shared<const TriangleMesh>(editor_.current().mesh);
    designer_.reset();
}

void ToothDesign::clearMargin() {
    hasMargin_ = false;
    cutScan_.reset();
    designer_.reset();
}

void ToothDesign::flipSide() {
    assert(hasMargin());
    editor_.flip();
    flipped_ = !flipped_;
    designer_.reset();
}

void ToothDesign::setFlipped(bool flipped) {
    if (flipped == flipped_) return;
    if (hasMargin_) {
        flipSide();
    } else {
        flipped_ = flipped;
    }
}

void ToothDesign::setZoneWeights(const std::optional<std::array<double, 3>>& weights) {
    options_.zoneWeights = weights;
    designer_.reset();
}

void ToothDesign::setDepthByEnamel(const std::optional<double>& reserveMm) {
    options_.depthLimitMm =
        reserveMm ? depthByEnamel(findCrown(surface_), enamel_, *reserveMm) : nullptr;
    enamelReserveMm_ = reserveMm;
    designer_.reset();
}

void ToothDesign::setEnamelModel(const EnamelModel& model) {
    validateEnamelModel(model);
    if (enamelReserveMm_)
        options_.depthLimitMm = depthByEnamel(findCrown(surface_), model, *enamelReserveMm_);
    enamel_ = model;
    designer_.reset();
}

bool ToothDesign::hasMargin() const {
    return hasMargin_;
}

const SegmentedTooth& ToothDesign::segmented() const {
    return editor_.current();
}

std::vector<Vec3> ToothDesign::marginPolyline() const {
    if (!hasMargin_) return {};
    const SegmentedTooth& tooth = editor_.current();
    std::vector<Vec3> line;
    line.reserve(tooth.marginLoop.size());
    for (int v : tooth.marginLoop) line.push_back(tooth.mesh.positions[v]);
    return line;
}

const PreparationLayer& ToothDesign::preparation(double depthMm) {
    assert(hasMargin());
    if (!designer_) designer_ = std::make_unique<PreparationDesigner>(editor_.current(), options_);
    designer_->update(depthMm, layer_);
    if (layer_.mesh.triangles != topologyTriangles_) {
        topology_ = layerTopology(layer_.mesh);
        topologyTriangles_ = layer_.mesh.triangles;
    }
    return layer_;
}

LayerReport ToothDesign::report() const {
    return reporter_.report(layer_, topology_);
}

std::vector<double> ToothDesign::removedDepthMm() const {
    return removedDepthPerVertex(reporter_.originalTree(), layer_);
}

double ToothDesign::removedDepthAt(const Vec3& point) const {
    return vp::removedDepthAt(reporter_.originalTree(), point);
}

LayerReport ToothDesign::report(const PreparationLayer& layer) const {
    return reporter_.report(layer);
}

}  // namespace vp
