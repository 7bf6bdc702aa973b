#pragma once
// The undoable edits of the design besides the margin points (those are MarginPointsModel's):
// the depth shown and its three-zone profile, the layer list, the preparation side, the tooth
// number, the Plan step's settings and the Robot step's calibration table. Each records the value
// before and after and how to apply one; the window has already applied the new value when it
// pushes the edit, so the first redo() does nothing.
//
// Edits of one gesture (a drag of the depth slider) share a gesture number and merge into one
// (QUndoCommand::mergeWith); an edit whose merged result changes nothing is dropped.

#include <QUndoCommand>
#include <functional>
#include <utility>

namespace vp {

/// Merge ids, one per kind of edit (QUndoCommand::id).
enum class DesignEditKind : int {
    Depth = 1,
    Profile,
    Layers,
    Side,
    Tooth,
    PlanSettings,
    Calibration
};

template <typename T>
class DesignEdit : public QUndoCommand {
  public:
    using Apply = std::function<void(const T&)>;

    /// gesture: edits with the same positive number merge; 0 never merges.
    DesignEdit(DesignEditKind kind, const QString& text, T from, T to, Apply apply, int gesture = 0)
        : kind_(kind),
          from_(std::move(from)),
          to_(std::move(to)),
          apply_(std::move(apply)),
          gesture_(gesture) {
        setText(text);
    }

    int id() const override { return gesture_ > 0 ? int(kind_) : -1; }

    bool mergeWith(const QUndoCommand* other) override {
        const auto* next = dynamic_cast<const DesignEdit<T>*>(other);
        if (!next || next->kind_ != kind_ || next->gesture_ != gesture_) return false;
        to_ = next->to_;
        setText(next->text());
        setObsolete(to_ == from_);
        return true;
    }

    void redo() override {
        if (pushed_) apply_(to_);
        pushed_ = true;
    }
    void undo() override { apply_(from_); }

  private:
    DesignEditKind kind_;
    T from_, to_;
    Apply apply_;
    int gesture_;
    bool pushed_ = false;
};

}  // namespace vp
