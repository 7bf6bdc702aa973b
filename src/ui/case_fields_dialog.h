#pragma once
// The case form: the patient, the practice's patient number, the dentist, the case's reference
// and notes, which head the design report and are kept in the project (app/project_file.h).

#include <QDialog>
#include <optional>

#include "app/project_file.h"

class QLineEdit;
class QPlainTextEdit;

namespace vp {

class CaseFieldsDialog : public QDialog {
    Q_OBJECT

  public:
    explicit CaseFieldsDialog(const CaseFields& fields, QWidget* parent = nullptr);
    /// The fields as typed, without leading or trailing blanks.
    CaseFields fields() const;

  private:
    QLineEdit* patient_;
    QLineEdit* patientId_;
    QLineEdit* dentist_;
    QLineEdit* reference_;
    QPlainTextEdit* notes_;
};

/// Shows the form on `fields`; the fields as accepted, or nothing when cancelled.
std::optional<CaseFields> askCaseFields(QWidget* parent, const CaseFields& fields);

}  // namespace vp
