#include "case_fields_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace vp {

namespace {

QLineEdit* lineEdit(QWidget* parent, const std::string& text, const char* name) {
    auto* edit = new QLineEdit(QString::fromStdString(text), parent);
    edit->setObjectName(name);
    edit->setMaxLength(200);
    return edit;
}

std::string trimmed(const QString& text) {
    return text.trimmed().toStdString();
}

}  // namespace

CaseFieldsDialog::CaseFieldsDialog(const CaseFields& fields, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Case details"));
    auto* column = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    patient_ = lineEdit(this, fields.patient, "casePatient");
    patientId_ = lineEdit(this, fields.patientId, "casePatientId");
    dentist_ = lineEdit(this, fields.dentist, "caseDentist");
    reference_ = lineEdit(this, fields.reference, "caseReference");
    notes_ = new QPlainTextEdit(QString::fromStdString(fields.notes), this);
    notes_->setObjectName("caseNotes");
    notes_->setTabChangesFocus(true);
    form->addRow(tr("Patient"), patient_);
    form->addRow(tr("Patient ID"), patientId_);
    form->addRow(tr("Dentist"), dentist_);
    form->addRow(tr("Case reference"), reference_);
    form->addRow(tr("Notes"), notes_);
    column->addLayout(form);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    column->addWidget(buttons);
    setMinimumWidth(420);
}

CaseFields CaseFieldsDialog::fields() const {
    return {trimmed(patient_->text()), trimmed(patientId_->text()), trimmed(dentist_->text()),
            trimmed(reference_->text()), trimmed(notes_->toPlainText())};
}

std::optional<CaseFields> askCaseFields(QWidget* parent, const CaseFields& fields) {
    CaseFieldsDialog dialog(fields, parent);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    return dialog.fields();
}

}  // namespace vp
