#pragma once
// The question on import when a scan's file name does not say which tooth it shows
// (design/tooth_number.h): a modal dialog that lists the permanent teeth by FDI number and
// name, with none chosen at first, so that OK is only possible once the dentist has picked one.
// The tooth decides which side the mesial view looks from and goes into the report and the
// project; it is never assumed.

#include <QDialog>
#include <QString>
#include <optional>

class QComboBox;
class QPushButton;

namespace vp {

class ToothQuestion : public QDialog {
    Q_OBJECT

  public:
    /// `fileName` is the scan's; `why` says why its name gave no tooth (empty: no clue at all).
    ToothQuestion(const QString& fileName, const QString& why, QWidget* parent = nullptr);

    /// The tooth picked, nothing while none is.
    std::optional<int> fdiTooth() const;
    /// Picks a tooth by its FDI number; false (nothing changed) for a number not in the list.
    bool choose(int fdiTooth);
    QComboBox* choices() const { return choices_; }
    QPushButton* okButton() const { return ok_; }

  private:
    QComboBox* choices_;
    QPushButton* ok_;
};

/// Shows the question and waits for the answer: the tooth, or nothing when cancelled.
std::optional<int> askToothNumber(QWidget* parent, const QString& fileName, const QString& why);

}  // namespace vp
