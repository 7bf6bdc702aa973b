#include "margin_points_model.h"

namespace vp {

MarginPointsModel::MarginPointsModel(MarginPointList& list, QObject* parent)
    : QObject(parent), list_(list) {
    list_.setChanged([this] { emit changed(); });
}

MarginPointsModel::~MarginPointsModel() {
    list_.setChanged({});
}

}  // namespace vp
