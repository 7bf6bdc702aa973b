#pragma once
// The margin points the dentist clicks on the scan (docs/method.md §5), with undo and redo: every
// insertion, move and removal is one command on the undo stack.

#include <QObject>
#include <QUndoStack>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

class MarginPointsModel : public QObject {
    Q_OBJECT

  public:
    explicit MarginPointsModel(QObject* parent = nullptr);

    const std::vector<Vec3>& points() const { return points_; }
    QUndoStack* undoStack() { return &undoStack_; }
    /// The point last added, grabbed or clicked (drawn highlighted), or −1.
    int selected() const { return selected_; }
    void setSelected(int index);

    /// Inserts p before `index` (index == points().size() appends). \pre 0 ≤ index ≤ size.
    void insert(int index, const Vec3& p);
    /// Records a move from `from` to `to` (the point may already be at `to` after a drag
    /// preview). \pre 0 ≤ index < size.
    void move(int index, const Vec3& from, const Vec3& to);
    /// \pre 0 ≤ index < size.
    void remove(int index);
    /// Removes the selected point, if there is one (the Delete key).
    void removeSelected();
    /// Shows the point at p while it is dragged, without recording an edit.
    void preview(int index, const Vec3& p);
    /// Replaces every point by `points` as one edit (a margin file was loaded).
    void replaceAll(const std::vector<Vec3>& points);
    /// Drops every point and the edit history (a new scan was opened).
    void reset();

  signals:
    void changed();

  private:
    friend class MarginEdit;
    friend class MarginReplace;
    void assign(const std::vector<Vec3>& points);
    void set(int index, const Vec3& p);
    void insertAt(int index, const Vec3& p);
    void eraseAt(int index);

    std::vector<Vec3> points_;
    int selected_ = -1;
    QUndoStack undoStack_;
};

}  // namespace vp
