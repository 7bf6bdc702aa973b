#include "margin_point_list.h"

#include <cassert>
#include <memory>
#include <string>

namespace vp {

// One edit of the margin points: an insertion, a removal, a move, or all points at once (a
// margin file loaded).
class MarginPointEdit : public Edit {
  public:
    enum class Kind { Insert, Remove, Move, Replace };

    MarginPointEdit(MarginPointList& list, Kind kind, int index, const Vec3& from, const Vec3& to)
        : list_(list), kind_(kind), index_(index), from_(from), to_(to) {}
    MarginPointEdit(MarginPointList& list, std::vector<Vec3> to)
        : list_(list), kind_(Kind::Replace), index_(-1), allFrom_(list.points()), allTo_(to) {}

    std::string label() const override {
        const std::string n = std::to_string(index_ + 1);
        switch (kind_) {
            case Kind::Insert:
                return "add margin point " + n;
            case Kind::Remove:
                return "remove margin point " + n;
            case Kind::Move:
                return "move margin point " + n;
            case Kind::Replace:
                break;
        }
        return "load " + std::to_string(allTo_.size()) + " margin points";
    }

    void redo() override {
        switch (kind_) {
            case Kind::Insert:
                return list_.insertAt(index_, to_);
            case Kind::Remove:
                return list_.eraseAt(index_);
            case Kind::Move:
                return list_.set(index_, to_);
            case Kind::Replace:
                return list_.assign(allTo_);
        }
    }

    void undo() override {
        switch (kind_) {
            case Kind::Insert:
                return list_.eraseAt(index_);
            case Kind::Remove:
                return list_.insertAt(index_, from_);
            case Kind::Move:
                return list_.set(index_, from_);
            case Kind::Replace:
                return list_.assign(allFrom_);
        }
    }

    // Moves of one point one after the other are one adjustment of it.
    bool absorb(const Edit& next) override {
        const auto* move = dynamic_cast<const MarginPointEdit*>(&next);
        if (kind_ != Kind::Move || !move || move->kind_ != Kind::Move || move->index_ != index_)
            return false;
        to_ = move->to_;
        return true;
    }

    bool changesNothing() const override {
        return kind_ == Kind::Move ? from_ == to_ : kind_ == Kind::Replace && allFrom_ == allTo_;
    }

  private:
    MarginPointList& list_;
    Kind kind_;
    int index_;
    Vec3 from_ = Vec3::Zero(), to_ = Vec3::Zero();
    std::vector<Vec3> allFrom_, allTo_;
};

void MarginPointList::setSelected(int index) {
    if (index == selected_) return;
    selected_ = index;
    notify();
}

void MarginPointList::insert(int index, const Vec3& p) {
    assert(index >= 0 && index <= static_cast<int>(points_.size()));
    insertAt(index, p);
    history_.push(
        std::make_unique<MarginPointEdit>(*this, MarginPointEdit::Kind::Insert, index, p, p));
}

void MarginPointList::move(int index, const Vec3& from, const Vec3& to) {
    assert(index >= 0 && index < static_cast<int>(points_.size()));
    set(index, to);
    history_.push(
        std::make_unique<MarginPointEdit>(*this, MarginPointEdit::Kind::Move, index, from, to));
}

void MarginPointList::remove(int index) {
    assert(index >= 0 && index < static_cast<int>(points_.size()));
    const Vec3 p = points_[size_t(index)];
    eraseAt(index);
    history_.push(
        std::make_unique<MarginPointEdit>(*this, MarginPointEdit::Kind::Remove, index, p, p));
}

void MarginPointList::removeSelected() {
    if (selected_ >= 0) remove(selected_);
}

void MarginPointList::preview(int index, const Vec3& p) {
    assert(index >= 0 && index < static_cast<int>(points_.size()));
    points_[size_t(index)] = p;
    notify();
}

void MarginPointList::replaceAll(const std::vector<Vec3>& points) {
    auto edit = std::make_unique<MarginPointEdit>(*this, points);
    assign(points);
    history_.push(std::move(edit));
}

void MarginPointList::reset() {
    history_.clear();
    points_.clear();
    selected_ = -1;
    notify();
}

void MarginPointList::assign(const std::vector<Vec3>& points) {
    points_ = points;
    selected_ = -1;
    notify();
}

void MarginPointList::set(int index, const Vec3& p) {
    points_[size_t(index)] = p;
    selected_ = index;
    notify();
}

void MarginPointList::insertAt(int index, const Vec3& p) {
    points_.insert(points_.begin() + index, p);
    selected_ = index;
    notify();
}

void MarginPointList::eraseAt(int index) {
    points_.erase(points_.begin() + index);
    selected_ = -1;
    notify();
}

void MarginPointList::notify() const {
    if (changed_) changed_();
}

}  // namespace vp
