#include "edit_history.h"

#include <cassert>

namespace vp {

namespace {

// Clears `flag` on leaving, also when an edit's apply throws.
struct Applying {
    explicit Applying(bool& flag) : flag_(flag) { flag_ = true; }
    ~Applying() { flag_ = false; }
    bool& flag_;
};

}  // namespace

void EditHistory::push(std::unique_ptr<Edit> edit) {
    if (applying_ || !edit) return;
    // The edits undone before this one are a branch the dentist left.
    if (index_ < edits_.size()) {
        edits_.erase(edits_.begin() + static_cast<std::ptrdiff_t>(index_), edits_.end());
        if (cleanIndex_ && *cleanIndex_ > index_) cleanIndex_.reset();
    }
    const bool lastIsSaved = cleanIndex_ && *cleanIndex_ == index_;
    if (index_ > 0 && !lastIsSaved && edits_.back()->absorb(*edit)) {
        if (edits_.back()->changesNothing()) {
            edits_.pop_back();
            --index_;
        }
    } else if (!edit->changesNothing()) {
        edits_.push_back(std::move(edit));
        ++index_;
    }
    notify();
}

void EditHistory::undo() {
    assert(canUndo());
    {
        const Applying applying(applying_);
        edits_[index_ - 1]->undo();
    }
    --index_;
    notify();
}

void EditHistory::redo() {
    assert(canRedo());
    {
        const Applying applying(applying_);
        edits_[index_]->redo();
    }
    ++index_;
    notify();
}

std::string EditHistory::undoLabel() const {
    return canUndo() ? edits_[index_ - 1]->label() : std::string();
}

std::string EditHistory::redoLabel() const {
    return canRedo() ? edits_[index_]->label() : std::string();
}

void EditHistory::setClean() {
    cleanIndex_ = index_;
    notify();
}

void EditHistory::clear() {
    edits_.clear();
    index_ = 0;
    cleanIndex_ = 0;
    notify();
}

void EditHistory::notify() const {
    if (changed_) changed_();
}

}  // namespace vp
