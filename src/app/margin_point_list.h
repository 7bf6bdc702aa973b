#pragma once
// The margin points the dentist places on the scan (docs/method.md §5), each insertion, move
// and removal one edit in the design's history (edit_history.h). Moves of the same point one
// after the other merge into one edit, and a move back to where the point was is no edit.
// Qt-free: the window's MarginPointsModel shows the list and forwards the clicks.

#include <functional>
#include <vector>

#include "edit_history.h"
#include "mesh/triangle_mesh.h"

namespace vp {

class MarginPointList {
  public:
    explicit MarginPointList(EditHistory& history) : history_(history) {}
    MarginPointList(const MarginPointList&) = delete;
    MarginPointList& operator=(const MarginPointList&) = delete;

    const std::vector<Vec3>& points() const { return points_; }
    /// The point last added, moved or clicked (drawn highlighted), or −1.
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
    /// \pre 0 ≤ index < size.
    void preview(int index, const Vec3& p);
    /// Replaces every point by `points` as one edit (a margin file was loaded).
    void replaceAll(const std::vector<Vec3>& points);
    /// Drops every point and the design's edit history (another design was opened).
    void reset();

    /// Called after every change of the points or the selection.
    void setChanged(std::function<void()> changed) { changed_ = std::move(changed); }

  private:
    friend class MarginPointEdit;
    void assign(const std::vector<Vec3>& points);
    void set(int index, const Vec3& p);
    void insertAt(int index, const Vec3& p);
    void eraseAt(int index);
    void notify() const;

    EditHistory& history_;
    std::vector<Vec3> points_;
    int selected_ = -1;
    std::function<void()> changed_;
};

}  // namespace vp
