#pragma once
// The design document's margin points (app/margin_point_list.h) for the widgets: the same
// list, whose every change is announced as changed(). Each insertion, move and removal is one
// edit in the document's history.

#include <QObject>
#include <vector>

#include "app/margin_point_list.h"

namespace vp {

class MarginPointsModel : public QObject {
    Q_OBJECT

  public:
    /// Shows and edits `list`, which must outlive the model.
    explicit MarginPointsModel(MarginPointList& list, QObject* parent = nullptr);
    ~MarginPointsModel() override;

    const std::vector<Vec3>& points() const { return list_.points(); }
    /// The point last added, grabbed or clicked (drawn highlighted), or −1.
    int selected() const { return list_.selected(); }
    void setSelected(int index) { list_.setSelected(index); }

    /// MarginPointList's edits: insert before `index`, move, remove, remove the selected
    /// point (the Delete key), show a dragged point, replace all (a margin file), drop all
    /// and the history (another design opened).
    void insert(int index, const Vec3& p) { list_.insert(index, p); }
    void move(int index, const Vec3& from, const Vec3& to) { list_.move(index, from, to); }
    void remove(int index) { list_.remove(index); }
    void removeSelected() { list_.removeSelected(); }
    void preview(int index, const Vec3& p) { list_.preview(index, p); }
    void replaceAll(const std::vector<Vec3>& points) { list_.replaceAll(points); }
    void reset() { list_.reset(); }

  signals:
    void changed();

  private:
    MarginPointList& list_;
};

}  // namespace vp
