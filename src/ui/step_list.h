#pragma once
// The window's steps as a vertical list, in the order of the workflow (Import, Margin, Depth,
// Check, Plan, Robot, Measure, then the view's Rendering settings apart), each a button with its
// state as an icon and a word: done (green tick), needs attention (amber "!") or not yet (grey
// ring), the reason in its tooltip. The chosen step's panel is shown beside the model; the list
// is short enough for every step to stay in reach on a 1024 × 768 screen.

#include <QString>
#include <QWidget>
#include <vector>

class QButtonGroup;
class QPushButton;
class QVBoxLayout;

namespace vp {

enum class StepState { NotYet, Done, NeedsAttention };

/// The word the list shows under a step's name for `state`.
QString stepStateText(StepState state);

class StepList : public QWidget {
    Q_OBJECT

  public:
    explicit StepList(QWidget* parent = nullptr);

    /// Appends a step named `name` (its object name and showStep's) titled `title`. A step
    /// without state (the view's settings) is listed apart, below a gap, with no state shown.
    void addStep(const QString& name, const QString& title, bool hasState = true);
    /// Shows `state` for the step, with `why` as its tooltip. \pre the step was added.
    void setState(const QString& name, StepState state, const QString& why = QString());
    StepState state(const QString& name) const;
    /// The steps with a state, in order.
    QStringList steps() const;

    /// Marks `name` as the current step (emits nothing). \pre the step was added.
    void setCurrent(const QString& name);
    QString current() const;
    QPushButton* button(const QString& name) const;

  signals:
    /// The dentist chose a step (clicked it).
    void stepChosen(const QString& name);

  private:
    struct Step {
        QString name, title;
        bool hasState;
        StepState state;
        QPushButton* button;
    };
    const Step* find(const QString& name) const;
    void show(const Step& step);

    std::vector<Step> steps_;
    QButtonGroup* group_;
    QVBoxLayout* layout_;
    bool gapAdded_ = false;
};

}  // namespace vp
