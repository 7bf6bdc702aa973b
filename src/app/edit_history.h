#pragma once
// The design's edit history: every change the dentist makes to the design is one Edit, which
// can be undone and redone, and the history knows whether the design is as last saved (its
// clean state), which is what the window's title marks and closing asks about. Successive
// steps of one gesture (a drag of the depth slider, moves of the same margin point one after
// the other) merge into one edit; an edit that leaves the design as it found it is dropped.
// Qt-free: the window shows the labels in its Edit menu and forwards Undo and Redo.

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vp {

/// One undoable change of the design. The change is already made when the edit is recorded
/// (EditHistory::push); undo() takes it back and redo() makes it again.
class Edit {
  public:
    virtual ~Edit() = default;
    /// What the edit does, in the dentist's words ("move margin point 3"), as Edit → Undo
    /// and Redo name it.
    virtual std::string label() const = 0;
    virtual void undo() = 0;
    virtual void redo() = 0;
    /// Takes `next`, recorded right after this edit, into this one when both are steps of the
    /// same gesture: this edit then goes from its own start to `next`'s end. True when merged.
    virtual bool absorb(const Edit& /*next*/) { return false; }
    /// Whether undoing the edit would change nothing (a drag that ended where it began).
    virtual bool changesNothing() const { return false; }
};

/// An edit that sets one value of the design: undo applies `before`, redo `after`. Edits of
/// the same type with the same positive gesture number merge. \pre T has operator==.
template <typename T>
class ValueEdit : public Edit {
  public:
    using Apply = std::function<void(const T&)>;

    /// gesture: edits with the same positive number (one drag) merge; 0 never merges.
    ValueEdit(std::string label, T before, T after, Apply apply, int gesture = 0)
        : label_(std::move(label)),
          before_(std::move(before)),
          after_(std::move(after)),
          apply_(std::move(apply)),
          gesture_(gesture) {}

    std::string label() const override { return label_; }
    void undo() override { apply_(before_); }
    void redo() override { apply_(after_); }
    bool absorb(const Edit& next) override {
        const auto* step = dynamic_cast<const ValueEdit<T>*>(&next);
        if (!step || gesture_ <= 0 || step->gesture_ != gesture_) return false;
        after_ = step->after_;
        label_ = step->label_;
        return true;
    }
    bool changesNothing() const override { return before_ == after_; }

  private:
    std::string label_;
    T before_, after_;
    Apply apply_;
    int gesture_;
};

class EditHistory {
  public:
    /// Records an edit already made. Edits undone before it can no longer be redone. It
    /// merges into the last edit when that one absorbs it, unless the last edit is the saved
    /// state (the saved design stays reachable by undo). An edit, or a merged edit, that
    /// changes nothing is dropped. An edit recorded while an undo or redo applies its
    /// values is part of that undo or redo, and dropped.
    void push(std::unique_ptr<Edit> edit);

    bool canUndo() const { return index_ > 0; }
    bool canRedo() const { return index_ < edits_.size(); }
    /// Takes back the last edit done. \pre canUndo().
    void undo();
    /// Makes the last edit undone again. \pre canRedo().
    void redo();
    /// The labels of the edit undo and redo would apply; empty when there is none.
    std::string undoLabel() const;
    std::string redoLabel() const;

    /// The edits recorded (done and undone).
    int count() const { return static_cast<int>(edits_.size()); }
    /// The edits done: 0 before the first, count() when none is undone.
    int index() const { return static_cast<int>(index_); }

    /// Whether the design is where setClean() left it (as saved or opened).
    bool isClean() const { return cleanIndex_ && *cleanIndex_ == index_; }
    /// The design as it is now is the saved one.
    void setClean();
    /// Drops every edit (another design was opened); the design as it is now is clean.
    void clear();

    /// Called after every change of the history (an edit recorded, undone or redone, the
    /// clean state set, the history cleared), once the edit's values are applied.
    void setChanged(std::function<void()> changed) { changed_ = std::move(changed); }

  private:
    void notify() const;

    std::vector<std::unique_ptr<Edit>> edits_;
    size_t index_ = 0;
    /// Where the saved design is; none once the edits that led there are dropped.
    std::optional<size_t> cleanIndex_ = 0;
    bool applying_ = false;
    std::function<void()> changed_;
};

}  // namespace vp
