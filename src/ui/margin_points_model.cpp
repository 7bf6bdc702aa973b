#include "margin_points_model.h"

#include <QUndoCommand>
#include <cassert>

namespace vp {

// One undoable edit of the margin points: an insertion, a removal or a move.
class MarginEdit : public QUndoCommand {
  public:
    enum class Kind { Insert, Remove, Move };

    MarginEdit(MarginPointsModel& points, Kind kind, int index, const Vec3& from, const Vec3& to)
        : points_(points), kind_(kind), index_(index), from_(from), to_(to) {
        const int n = index + 1;
        setText(kind == Kind::Insert   ? QObject::tr("add margin point %1").arg(n)
                : kind == Kind::Remove ? QObject::tr("remove margin point %1").arg(n)
                                       : QObject::tr("move margin point %1").arg(n));
    }

    void redo() override {
        switch (kind_) {
            case Kind::Insert:
                points_.insertAt(index_, to_);
                break;
            case Kind::Remove:
                points_.eraseAt(index_);
                break;
            case Kind::Move:
                points_.set(index_, to_);
                break;
        }
    }

    void undo() override {
        switch (kind_) {
            case Kind::Insert:
                points_.eraseAt(index_);
                break;
            case Kind::Remove:
                points_.insertAt(index_, from_);
                break;
            case Kind::Move:
                points_.set(index_, from_);
                break;
        }
    }

  private:
    MarginPointsModel& points_;
    Kind kind_;
    int index_;
    Vec3 from_, to_;
};

// Loading a margin file: all points at once, undone in one step.
class MarginReplace : public QUndoCommand {
  public:
    MarginReplace(MarginPointsModel& points, std::vector<Vec3> to)
        : points_(points), from_(points.points()), to_(std::move(to)) {
        setText(QObject::tr("load %1 margin points").arg(to_.size()));
    }
    void redo() override { points_.assign(to_); }
    void undo() override { points_.assign(from_); }

  private:
    MarginPointsModel& points_;
    std::vector<Vec3> from_, to_;
};

MarginPointsModel::MarginPointsModel(QObject* parent) : QObject(parent) {}

void MarginPointsModel::setSelected(int index) {
    if (index == selected_) return;
    selected_ = index;
    emit changed();
}

void MarginPointsModel::insert(int index, const Vec3& p) {
    assert(index >= 0 && index <= static_cast<int>(points_.size()));
    undoStack_.push(new MarginEdit(*this, MarginEdit::Kind::Insert, index, p, p));
}

void MarginPointsModel::move(int index, const Vec3& from, const Vec3& to) {
    assert(index >= 0 && index < static_cast<int>(points_.size()));
    undoStack_.push(new MarginEdit(*this, MarginEdit::Kind::Move, index, from, to));
}

void MarginPointsModel::remove(int index) {
    assert(index >= 0 && index < static_cast<int>(points_.size()));
    undoStack_.push(
        new MarginEdit(*this, MarginEdit::Kind::Remove, index, points_[index], points_[index]));
}

void MarginPointsModel::removeSelected() {
    if (selected_ >= 0) remove(selected_);
}

void MarginPointsModel::preview(int index, const Vec3& p) {
    assert(index >= 0 && index < static_cast<int>(points_.size()));
    points_[index] = p;
    emit changed();
}

void MarginPointsModel::replaceAll(const std::vector<Vec3>& points) {
    undoStack_.push(new MarginReplace(*this, points));
}

void MarginPointsModel::assign(const std::vector<Vec3>& points) {
    points_ = points;
    selected_ = -1;
    emit changed();
}

void MarginPointsModel::reset() {
    undoStack_.clear();
    points_.clear();
    selected_ = -1;
    emit changed();
}

void MarginPointsModel::set(int index, const Vec3& p) {
    points_[index] = p;
    selected_ = index;
    emit changed();
}

void MarginPointsModel::insertAt(int index, const Vec3& p) {
    points_.insert(points_.begin() + index, p);
    selected_ = index;
    emit changed();
}

void MarginPointsModel::eraseAt(int index) {
    points_.erase(points_.begin() + index);
    selected_ = -1;
    emit changed();
}

}  // namespace vp
