// The Robot step's calibration (docs/method.md §14): the table of point pairs as the dentist
// edits it, each change one design edit (tableEdited), Calibrate's check against the open tooth
// and its registration, the scan the pairs were made on, CAL.json, and the moves to touched
// points. The table's model is app/calibration_table.h.

#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "mesh/errors.h"
#include "robot_panel.h"
#include "trajectory/calibration.h"
#include "user_messages.h"

namespace vp {

namespace {

constexpr double kTouchApproachMm = 5.0;  // the bur comes down onto a touched point from here
constexpr int kResidualColumn = 6;

QTableWidgetItem* numberCell(double value) {
    return new QTableWidgetItem(QString::number(value, 'f', 4));
}

QString scanText(const ScanIdentity& scan) {
    return QObject::tr("%1 (%2 vertices, checksum %3…)")
        .arg(QString::fromStdString(scan.name))
        .arg(scan.vertices)
        .arg(QString::fromStdString(scan.checksum.substr(0, 12)));
}

}  // namespace

// The calibration table with its buttons (the constructor's second group).
QGroupBox* RobotPanel::createCalibrationGroup() {
    auto* cal = new QGroupBox(tr("Calibration"), this);
    auto* calColumn = new QVBoxLayout(cal);
    auto* calHint = new QLabel(tr("Touch 3 or more points of the tooth with the bur."), cal);
    calHint->setWordWrap(true);
    calColumn->addWidget(calHint);
    scan_ = new QLabel(cal);
    scan_->setObjectName("calibrationScan");
    scan_->setWordWrap(true);
    scan_->setTextFormat(Qt::PlainText);  // a file name is no markup
    calColumn->addWidget(scan_);
    pairs_ = new QTableWidget(0, 7, cal);
    pairs_->setObjectName("calibrationPairs");
    // Headers on two lines, so that every column is as narrow as its numbers and the table
    // fits the step's column.
    pairs_->setHorizontalHeaderLabels({tr("model\nx"), tr("model\ny"), tr("model\nz"),
                                       tr("robot\nx"), tr("robot\ny"), tr("robot\nz"),
                                       tr("residual\nmm")});
    pairs_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    pairs_->setSelectionBehavior(QAbstractItemView::SelectRows);
    pairs_->setMinimumHeight(110);
    calColumn->addWidget(pairs_);
    auto* pairGrid = new QGridLayout;
    auto* add = new QPushButton(tr("Add point"), cal);
    add->setObjectName("addCalibrationPoint");
    auto* remove = new QPushButton(tr("Remove"), cal);
    remove->setObjectName("removeCalibrationPoint");
    auto* fromSelection = new QPushButton(tr("Use margin point"), cal);
    fromSelection->setObjectName("useMarginPoint");
    fromSelection->setToolTip(tr("The selected margin point as the model point of the row"));
    pairGrid->addWidget(add, 0, 0);
    pairGrid->addWidget(remove, 0, 1);
    auto* pick = new QPushButton(tr("Pick on tooth"), cal);
    pick->setObjectName("pickModelPoint");
    pick->setToolTip(
        tr("Click the point on the tooth in the view as the row's model point "
           "(a right click cancels)"));
    pairGrid->addWidget(fromSelection, 1, 0);
    pairGrid->addWidget(pick, 1, 1);
    auto* moveTo = new QPushButton(tr("Move robot there"), cal);
    moveTo->setToolTip(tr("Moves the bur to the row's robot point, from 5 mm above"));
    auto* record = new QPushButton(tr("Record pose"), cal);
    record->setToolTip(tr("The robot's pose (bur touching the model point) as the robot point"));
    auto* load = new QPushButton(tr("Load CAL.json..."), cal);
    auto* save = new QPushButton(tr("Save CAL.json..."), cal);
    save->setObjectName("saveCalibration");
    save->setToolTip(tr("The pairs and the scan they were made on, as CAL.json"));
    auto* calibrate = new QPushButton(tr("Calibrate"), cal);
    calibrate->setObjectName("calibrate");
    calibrate->setToolTip(
        tr("Checks the pairs against this tooth (on the scan, spread around the preparation, "
           "within the robot's reach), then registers them"));
    pairGrid->addWidget(moveTo, 2, 0);
    pairGrid->addWidget(record, 2, 1);
    pairGrid->addWidget(load, 3, 0);
    pairGrid->addWidget(save, 3, 1);
    pairGrid->addWidget(calibrate, 4, 0, 1, 2);
    calColumn->addLayout(pairGrid);
    calibration_ = new QLabel(tr("not calibrated"), cal);
    calibration_->setObjectName("calibrationResult");
    calibration_->setWordWrap(true);
    calColumn->addWidget(calibration_);
    connect(add, &QPushButton::clicked, this, [this] {
        const int row = pairs_->rowCount();
        editTable(tr("add calibration point %1").arg(row + 1), [this, row] {
            pairs_->insertRow(row);
            for (int c = 0; c < 6; ++c) pairs_->setItem(row, c, numberCell(0.0));
        });
        pairs_->selectRow(row);
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        const int row = pairs_->currentRow();
        if (row < 0) return;
        editTable(tr("remove calibration point %1").arg(row + 1),
                  [this, row] { pairs_->removeRow(row); });
    });
    connect(fromSelection, &QPushButton::clicked, this, [this] {
        const int row = pairs_->currentRow();
        const std::optional<Vec3> p = modelPoint_ ? modelPoint_() : std::nullopt;
        if (row < 0 || !p) {
            setMessage(tr("Select a row and a margin point on the tooth first."));
            return;
        }
        editTable(tr("calibration point %1 from the margin point").arg(row + 1), [&] {
            for (int c = 0; c < 3; ++c) pairs_->setItem(row, c, numberCell((*p)[c]));
        });
    });
    connect(pick, &QPushButton::clicked, this, [this] {
        const int row = pairs_->currentRow();
        if (row < 0 || !picker_) {
            setMessage(tr("Select a row first."));
            return;
        }
        setMessage(
            tr("Click the point of row %1 on the tooth (a right click cancels).").arg(row + 1));
        QPointer<QTableWidget> pairs = pairs_;
        picker_([this, pairs, row](const Vec3& p) {
            if (!pairs || row >= pairs->rowCount()) return;
            editTable(tr("calibration point %1 picked on the tooth").arg(row + 1), [&] {
                for (int c = 0; c < 3; ++c) pairs_->setItem(row, c, numberCell(p[c]));
            });
            setMessage(tr("Model point of row %1 picked on the tooth.").arg(row + 1));
        });
    });
    connect(moveTo, &QPushButton::clicked, this, [this] { moveToPair(pairs_->currentRow()); });
    connect(record, &QPushButton::clicked, this, [this] { recordPose(pairs_->currentRow()); });
    connect(load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Calibration"), QString(),
                                                          tr("Calibration (*.json)"));
        if (!path.isEmpty()) loadCalibration(path);
    });
    connect(save, &QPushButton::clicked, this, [this] {
        const QString name =
            recorded_.scan
                ? QFileInfo(QString::fromStdString(recorded_.scan->name)).completeBaseName() +
                      ".calibration.json"
                : QString("calibration.json");
        QString path = QFileDialog::getSaveFileName(this, tr("Save the calibration"), name,
                                                    tr("Calibration (*.json)"));
        if (path.isEmpty()) return;
        if (QFileInfo(path).suffix().isEmpty()) path += ".json";
        saveCalibration(path);
    });
    connect(calibrate, &QPushButton::clicked, this, &RobotPanel::calibrate);
    // The dentist's typing in a cell: the table's own changes block these signals.
    connect(pairs_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() >= kResidualColumn) return;
        const QTableWidgetItem* header = pairs_->horizontalHeaderItem(item->column());
        recordEdit(tr("calibration point %1 %2")
                       .arg(item->row() + 1)
                       .arg(header ? header->text().replace('\n', ' ') : QString()));
    });
    robotButtons_.insert(robotButtons_.end(), {moveTo, record});
    return cal;
}

void RobotPanel::fillPairs(const std::vector<PointPair>& pairs) {
    const QSignalBlocker block(pairs_);
    pairs_->setRowCount(int(pairs.size()));
    for (int row = 0; row < int(pairs.size()); ++row) {
        for (int c = 0; c < 3; ++c) {
            pairs_->setItem(row, c, numberCell(pairs[row].model[c]));
            pairs_->setItem(row, 3 + c, numberCell(pairs[row].robot[c]));
        }
        delete pairs_->takeItem(row, kResidualColumn);
    }
}

void RobotPanel::setPairs(const std::vector<PointPair>& pairs,
                          const std::optional<ScanIdentity>& madeOn,
                          const CalibrationOrigin& origin) {
    fillPairs(pairs);
    setTable({this->pairs(), std::nullopt, madeOn, std::nullopt, origin});
}

void RobotPanel::setTable(const CalibrationTable& table) {
    fillPairs(table.pairs);
    recorded_ = {pairs(), table.registration, table.scan, table.check, table.origin};
    registration_ = table.registration;
    showRegistration();
    showScan();
    forgetJob(QString());
    emit registrationChanged();
}

void RobotPanel::editTable(const QString& what, const std::function<void()>& change) {
    {
        const QSignalBlocker block(pairs_);
        change();
    }
    recordEdit(what);
}

// A model point taken here makes the table the open scan's, entered in this window; a changed
// robot point leaves it where it came from.
void RobotPanel::recordEdit(const QString& what) {
    if (modelPointsTakenOnOpenScan(recorded_.pairs, pairs()))
        recordEdit(what, openScan_, CalibrationOrigin());
    else
        recordEdit(what, recorded_.scan, recorded_.origin);
}

// Every change of a pair drops the registration made on the old pairs, and its residuals.
void RobotPanel::recordEdit(const QString& what, const std::optional<ScanIdentity>& madeOn,
                            const CalibrationOrigin& origin) {
    const std::vector<PointPair> now = pairs();
    if (samePairs(now, recorded_.pairs) && madeOn == recorded_.scan && origin == recorded_.origin)
        return;
    const CalibrationTable before = recorded_;
    recorded_ = {now, std::nullopt, madeOn, std::nullopt, origin};
    const bool wasCalibrated = registration_.has_value();
    registration_.reset();
    showRegistration();
    if (wasCalibrated) calibration_->setText(tr("The points changed: calibrate again."));
    showScan();
    forgetJob(QString());
    if (wasCalibrated) emit registrationChanged();
    emit tableEdited(before, what);
}

void RobotPanel::showRegistration() {
    if (!registration_) {
        const QSignalBlocker block(pairs_);
        for (int row = 0; row < pairs_->rowCount(); ++row)
            delete pairs_->takeItem(row, kResidualColumn);
        // A project keeps the pairs, not their registration: on purpose (docs/method.md §42).
        calibration_->setText(
            recorded_.origin.kind == CalibrationOrigin::Kind::Project && pairs_->rowCount() > 0
                ? tr("%1 points from the project; the registration is not kept: since they were "
                     "touched the tooth and the robot have moved, and the old registration "
                     "would guide the bur to the wrong place. Touch the points again (Record "
                     "pose) and press Calibrate.")
                      .arg(pairs_->rowCount())
                : tr("%1 points: calibrate.").arg(pairs_->rowCount()));
        return;
    }
    fillResiduals();
    QString text = tr("Calibrated on %1 points: RMS %2 mm, max %3 mm.")
                       .arg(registration_->residualsMm.size())
                       .arg(registration_->rmsMm, 0, 'f', 4)
                       .arg(registration_->maxResidualMm, 0, 'f', 4);
    if (const std::optional<CalibrationAssessment>& check = recorded_.check)
        text +=
            tr("\nExpected error over the preparation area %1 mm (at most %2 mm); model "
               "points within %3 mm of the scan.")
                .arg(check->expectedTreMm, 0, 'f', 2)
                .arg(CalibrationCheckOptions().maxTargetErrorMm, 0, 'f', 2)
                .arg(*std::max_element(check->onScanMm.begin(), check->onScanMm.end()), 0, 'f', 2);
    calibration_->setText(text);
}

void RobotPanel::setOpenScan(const ScanIdentity& scan) {
    openScan_ = scan;
    showScan();
}

// Which scan the pairs were made on, and a warning when it is not the one open: the pairs may
// still lie on it (the same tooth scanned again), which Calibrate checks.
void RobotPanel::showScan() {
    QString text;
    bool warn = false;
    if (pairs_->rowCount() > 0 && !recorded_.scan) {
        text = tr("Calibration made on: scan unknown (%1).").arg(unknownScanReason());
    } else if (recorded_.scan) {
        text = tr("Calibration made on %1.").arg(scanText(*recorded_.scan));
        if (openScan_ && !recorded_.scan->sameGeometry(*openScan_)) {
            warn = true;
            text += tr("\nWarning: the open scan is %1, another scan. Check that the pairs "
                       "belong to this tooth.")
                        .arg(scanText(*openScan_));
        }
    }
    scan_->setText(text);
    scan_->setVisible(!text.isEmpty());
    scan_->setStyleSheet(warn ? "QLabel { color: rgb(190, 20, 10); }" : QString());
}

// Why the scan of the table's pairs is unknown, by where they came from.
QString RobotPanel::unknownScanReason() const {
    const QString file = QString::fromStdString(recorded_.origin.file);
    switch (recorded_.origin.kind) {
        case CalibrationOrigin::Kind::CalibrationFile:
            return tr("the CAL.json %1 does not say").arg(file);
        case CalibrationOrigin::Kind::Project:
            return tr("read from the project %1, which records no scan for its calibration")
                .arg(file);
        case CalibrationOrigin::Kind::Entered:
            break;
    }
    return tr("entered here, no model point taken on an open scan");
}

CalibrationAssessment RobotPanel::fitsTooth(const std::vector<PointPair>& pairs) const {
    const std::optional<CalibrationAssessment> assessment =
        checker_ ? checker_(pairs) : std::nullopt;
    if (!assessment)
        throw InvalidInputError(
            "calibration: draw the margin first: the pairs are checked over the preparation "
            "area");
    const std::string problems = calibrationProblems(*assessment);
    if (!problems.empty()) throw InvalidInputError(problems);
    return *assessment;
}

QString RobotPanel::checkTableFits() {
    const std::vector<PointPair> table = pairs();
    if (table.empty() || !checker_) return {};
    QString problems;
    try {
        const std::optional<CalibrationAssessment> assessment = checker_(table);
        if (!assessment) return {};
        problems = QString::fromStdString(calibrationProblems(*assessment));
    } catch (const std::exception& e) {
        problems = QString::fromStdString(e.what());
    }
    if (!problems.isEmpty())
        calibration_->setText(
            tr("This calibration cannot be used: correct the pairs, then calibrate.\n%1")
                .arg(problems));
    return problems;
}

std::vector<PointPair> RobotPanel::pairs() const {
    std::vector<PointPair> out;
    for (int row = 0; row < pairs_->rowCount(); ++row) {
        PointPair p;
        for (int c = 0; c < 3; ++c) {
            const QTableWidgetItem* m = pairs_->item(row, c);
            const QTableWidgetItem* r = pairs_->item(row, 3 + c);
            p.model[c] = m ? m->text().toDouble() : 0.0;
            p.robot[c] = r ? r->text().toDouble() : 0.0;
        }
        out.push_back(p);
    }
    return out;
}

bool RobotPanel::loadCalibration(const QString& path) {
    try {
        const Calibration file = readCalibration(path.toStdString());
        {
            const QSignalBlocker block(pairs_);
            fillPairs(file.pairs);
        }
        const QString name = QFileInfo(path).fileName();
        recordEdit(tr("load the calibration %1").arg(name), file.scan,
                   {CalibrationOrigin::Kind::CalibrationFile, name.toStdString()});
    } catch (const std::exception& e) {
        setMessage(tr("Loading the calibration failed.\n%1").arg(userMessage(e)));
        return false;
    }
    return true;
}

bool RobotPanel::saveCalibration(const QString& path) {
    if (pairs_->rowCount() == 0) {
        setMessage(tr("Add calibration points first."));
        return false;
    }
    try {
        writeCalibration(path.toStdString(), {pairs(), recorded_.scan});
    } catch (const std::exception& e) {
        setMessage(tr("Saving the calibration failed.\n%1").arg(userMessage(e)));
        return false;
    }
    setMessage(tr("Saved the calibration to %1.").arg(QFileInfo(path).fileName()));
    return true;
}

bool RobotPanel::moveToPair(int row) {
    if (busy_ || !session_->connected() || row < 0 || row >= pairs_->rowCount()) {
        setMessage(tr("Connect the robot and select a row first."));
        return false;
    }
    if (!run_.homed()) {
        setMessage(tr("Home the robot before it moves."));
        return false;
    }
    const Vec3 target = pairs()[size_t(row)].robot;
    run(
        tr("Moving to point %1").arg(row + 1),
        [this, target] { session_->moveTo(target, kTouchApproachMm); }, [this] { showPose(); });
    return true;
}

bool RobotPanel::recordPose(int row) {
    if (busy_ || !session_->connected() || row < 0 || row >= pairs_->rowCount()) {
        setMessage(tr("Connect the robot and select a row first."));
        return false;
    }
    session_->rearm();
    try {
        const robot::Pose p = session_->pose();
        editTable(tr("calibration point %1 from the robot's pose").arg(row + 1), [&] {
            pairs_->setItem(row, 3, numberCell(p.x));
            pairs_->setItem(row, 4, numberCell(p.y));
            pairs_->setItem(row, 5, numberCell(p.z));
        });
    } catch (const std::exception& e) {
        setMessage(tr("Reading the pose failed.\n%1").arg(userMessage(e)));
        return false;
    }
    return true;
}

// Calibrating changes the table (its registration and residuals): one edit, so that undo
// returns to the uncalibrated table and redo brings the registration back. Pressed again on the
// same pairs it computes the same registration and records nothing.
bool RobotPanel::calibrate() {
    const CalibrationTable before = recorded_;
    const QString what = tr("calibrate on %1 points").arg(pairs_->rowCount());
    CalibrationAssessment check;
    Registration registration;
    try {
        registration = registerRigid(pairs());
        check = fitsTooth(pairs());
    } catch (const std::exception& e) {
        const bool wasCalibrated = registration_.has_value();
        registration_.reset();
        recorded_.registration.reset();
        recorded_.check.reset();
        showRegistration();
        calibration_->setText(tr("Calibration refused.\n%1").arg(userMessage(e)));
        forgetJob(QString());
        updateButtons();
        if (wasCalibrated) emit registrationChanged();
        if (!(recorded_ == before)) emit tableEdited(before, what);
        return false;
    }
    registration_ = registration;
    recorded_.registration = registration_;
    recorded_.check = check;
    // Every model point was just found on the open scan: a calibration of unknown origin is
    // from now on the open scan's.
    if (!recorded_.scan) recorded_.scan = openScan_;
    showRegistration();
    showScan();
    emit registrationChanged();
    forgetJob(tr("Calibrated: check the path in the robot frame before sending."));
    if (!(recorded_ == before)) emit tableEdited(before, what);
    return true;
}

void RobotPanel::fillResiduals() {
    const QSignalBlocker block(pairs_);
    for (int row = 0; row < pairs_->rowCount(); ++row) {
        auto* item = numberCell(registration_->residualsMm.at(size_t(row)));
        item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
        pairs_->setItem(row, kResidualColumn, item);
    }
}

}  // namespace vp
