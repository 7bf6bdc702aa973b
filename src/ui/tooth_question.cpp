#include "tooth_question.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "design/tooth_number.h"

namespace vp {

ToothQuestion::ToothQuestion(const QString& fileName, const QString& why, QWidget* parent)
    : QDialog(parent) {
    setObjectName("toothQuestion");
    setWindowTitle(tr("Which tooth is it?"));
    auto* column = new QVBoxLayout(this);
    const QString said = why.isEmpty() ? tr("The file name %1 does not say which tooth the scan "
                                            "shows.")
                                             .arg(fileName)
                                       : tr("The file name %1 does not say which tooth the scan "
                                            "shows: %2.")
                                             .arg(fileName, why);
    auto* text = new QLabel(said + "\n" +
                                tr("Choose it (FDI number): it sets which side the mesial view "
                                   "looks from, and the report and the project carry it."),
                            this);
    text->setWordWrap(true);
    text->setTextFormat(Qt::PlainText);
    column->addWidget(text);
    choices_ = new QComboBox(this);
    choices_->setObjectName("toothChoice");
    choices_->addItem(tr("Choose the tooth..."), 0);
    for (int quadrant = 1; quadrant <= 4; ++quadrant)
        for (int tooth = 1; tooth <= 8; ++tooth) {
            const int fdi = 10 * quadrant + tooth;
            choices_->addItem(
                tr("%1  %2").arg(fdi).arg(QString::fromStdString(permanentToothName(fdi))), fdi);
        }
    column->addWidget(choices_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    ok_ = buttons->button(QDialogButtonBox::Ok);
    ok_->setEnabled(false);
    column->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(choices_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { ok_->setEnabled(fdiTooth().has_value()); });
}

std::optional<int> ToothQuestion::fdiTooth() const {
    const int fdi = choices_->currentData().toInt();
    return fdi > 0 ? std::optional<int>(fdi) : std::nullopt;
}

bool ToothQuestion::choose(int fdiTooth) {
    const int index = choices_->findData(fdiTooth);
    if (index <= 0) return false;
    choices_->setCurrentIndex(index);
    return true;
}

std::optional<int> askToothNumber(QWidget* parent, const QString& fileName, const QString& why) {
    ToothQuestion question(fileName, why, parent);
    if (question.exec() != QDialog::Accepted) return std::nullopt;
    return question.fdiTooth();
}

}  // namespace vp
