// The Robot step's calibration against the open tooth, under an X server (xvfb-run): the
// example calibration of the fdi11 scan refused on the fdi21 scan at Calibrate and at Check
// path in robot frame, naming its pairs; pairs bunched on one side refused by their expected
// error; the scan the pairs were made on shown, warned about, written to CAL.json and kept in
// the project; a project whose calibration does not fit reported at open. Without a display
// every test is skipped.

#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <filesystem>
#include <memory>

#include "app/tooth_design.h"
#include "mesh/checksum.h"
#include "mesh/mesh_io.h"
#include "trajectory/calibration.h"
#include "ui/depth_panel.h"
#include "ui/main_window.h"
#include "ui/plan_panel.h"
#include "ui/robot_panel.h"
#include "window_fixture.h"

namespace vp::test {

namespace {

namespace fs = std::filesystem;

const char* const kFdi11Calibration =
    VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.calibration.json";
const char* const kFdi21Scan = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi21.stl";
const char* const kFdi11Name = "incisor_cbct_openfulljaw_p26_fdi11.stl";
const char* const kFdi21Name = "incisor_cbct_openfulljaw_p26_fdi21.stl";

void closeMessageBoxes() {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w)) box->close();
}

void expectNamesEveryPairOffTheScan(const std::string& text) {
    EXPECT_NE(text.find("model points off the scan: "), std::string::npos) << text;
    for (int k = 1; k <= 5; ++k)
        EXPECT_NE(text.find("pair " + std::to_string(k) + " by "), std::string::npos) << text;
    EXPECT_NE(text.find("(at most 0.20 mm allowed)"), std::string::npos) << text;
}

}  // namespace

class CalibrationWindowTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { windowApplication(); }

    void SetUp() override {
        if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
        dir_ = freshTestDirectory("vp_calibration_");
        window_ = std::make_unique<MainWindow>();
        window_->setSettingsFile(path("settings.ini"));
        ASSERT_TRUE(showAndWaitForFrame(*window_, QSize(1100, 750)));
    }

    void TearDown() override {
        closeMessageBoxes();
        window_.reset();
        fs::remove_all(dir_);
    }

    QString path(const std::string& name) const {
        return QString::fromStdString((dir_ / name).string());
    }
    RobotPanel* robot() const { return window_->robotPanel(); }
    std::string label(const char* name) const {
        const auto* l = robot()->findChild<QLabel*>(name);
        return l ? l->text().toStdString() : "(no label " + std::string(name) + ")";
    }
    void open(const char* scan) {
        ASSERT_TRUE(window_->openFile(scan));  // with its example margin
        ASSERT_TRUE(window_->design()->hasMargin());
        ASSERT_TRUE(window_->marginError().isEmpty());
    }
    void planOneLayer() {
        window_->depthPanel()->setLayersMm({0.3});
        QSignalSpy planned(window_->planPanel(), &PlanPanel::planned);
        QTest::mouseClick(window_->planPanel()->planButton(), Qt::LeftButton);
        ASSERT_TRUE(planned.wait(120000));
        ASSERT_TRUE(window_->planPanel()->currentPlan())
            << window_->planPanel()->message().toStdString();
    }
    bool waitWhileBusy() {
        for (int waited = 0; waited < 120000 && robot()->busy(); waited += 10) QTest::qWait(10);
        return !robot()->busy();
    }

    fs::path dir_;
    std::unique_ptr<MainWindow> window_;
};

// The example calibration loaded on the other central incisor: its pairs agree with each other
// (a tiny residual) but lie beside this tooth, so Calibrate refuses them naming every pair.
TEST_F(CalibrationWindowTest, AnotherToothsCalibrationIsRefusedAtCalibrate) {
    open(kFdi21Scan);
    ASSERT_TRUE(robot()->loadCalibration(kFdi11Calibration));
    EXPECT_EQ(label("calibrationScan"), "Calibration made on: scan unknown (the CAL.json " +
                                            fs::path(kFdi11Calibration).filename().string() +
                                            " does not say).");
    auto* calibrate = robot()->findChild<QPushButton*>("calibrate");
    ASSERT_NE(calibrate, nullptr);
    QTest::mouseClick(calibrate, Qt::LeftButton);
    EXPECT_FALSE(robot()->registration());
    const std::string result = label("calibrationResult");
    EXPECT_EQ(result.find("Calibration refused."), 0u) << result;
    expectNamesEveryPairOffTheScan(result);
    EXPECT_EQ(robot()->pairs().size(), 5u) << "the pairs stay in the table";
    EXPECT_FALSE(robot()->calibrationScan()) << "a refused calibration is not this scan's";
}

// Calibrated on its own tooth, the calibration stays in the table when the other incisor is
// opened: the step warns that it was made on another scan, and the path planned there is
// refused before anything is checked in the robot frame.
TEST_F(CalibrationWindowTest, AnotherToothsCalibrationIsRefusedAtCheckPath) {
    open(kBundledScan);
    ASSERT_TRUE(robot()->loadCalibration(kFdi11Calibration));
    ASSERT_TRUE(robot()->calibrate()) << label("calibrationResult");
    const std::string calibrated = label("calibrationResult");
    EXPECT_NE(calibrated.find("Expected error over the preparation area 0.1"), std::string::npos)
        << calibrated;
    EXPECT_NE(calibrated.find("(at most 0.30 mm)"), std::string::npos) << calibrated;
    const TriangleMesh fdi11 = readMesh(kBundledScan);
    ASSERT_TRUE(robot()->calibrationScan());
    EXPECT_EQ(*robot()->calibrationScan(), identifyScan(fdi11, kFdi11Name))
        << "checked on the open scan, the calibration is now that scan's";
    const std::string made = "Calibration made on " + std::string(kFdi11Name) + " (" +
                             std::to_string(fdi11.vertexCount()) + " vertices, checksum " +
                             meshChecksum(fdi11).substr(0, 12) + "…).";
    EXPECT_EQ(label("calibrationScan"), made);

    open(kFdi21Scan);
    ASSERT_TRUE(robot()->registration()) << "opening a scan keeps the table";
    const std::string warning = label("calibrationScan");
    EXPECT_EQ(warning.find(made + "\nWarning: the open scan is " + kFdi21Name), 0u) << warning;
    planOneLayer();
    EXPECT_FALSE(robot()->checkPath());
    EXPECT_FALSE(robot()->busy()) << "nothing is planned in the robot frame";
    EXPECT_FALSE(robot()->jobReady());
    const std::string message = robot()->message().toStdString();
    EXPECT_EQ(message.find("The path is refused."), 0u) << message;
    expectNamesEveryPairOffTheScan(message);
}

// Three of the example's pairs, on the mesial and incisal side of the labial window: on the
// scan, but the distal half of the preparation would be registered with over 0.3 mm error.
TEST_F(CalibrationWindowTest, PairsOnOneSideAreRefusedByTheirExpectedError) {
    open(kBundledScan);
    const std::vector<PointPair> example = readCalibration(kFdi11Calibration).pairs;
    robot()->setPairs({example[0], example[1], example[4]});
    EXPECT_FALSE(robot()->calibrate());
    const std::string result = label("calibrationResult");
    EXPECT_NE(result.find("expected registration error over the preparation area "),
              std::string::npos)
        << result;
    EXPECT_NE(result.find("above the 0.30 mm limit"), std::string::npos) << result;
    EXPECT_EQ(result.find("off the scan"), std::string::npos) << result;
    // All five around the window are accepted.
    robot()->setPairs(example);
    EXPECT_TRUE(robot()->calibrate()) << label("calibrationResult");
}

// Save CAL.json writes the pairs with the scan they were made on; a point picked in the window
// makes the table the open scan's; the project keeps the scan with the pairs.
TEST_F(CalibrationWindowTest, TheScanOfTheCalibrationIsSavedInCalJsonAndTheProject) {
    open(kBundledScan);
    const TriangleMesh fdi11 = readMesh(kBundledScan);
    const ScanIdentity open = identifyScan(fdi11, kFdi11Name);
    EXPECT_FALSE(robot()->saveCalibration(path("empty.json"))) << "no pairs yet";
    EXPECT_FALSE(fs::exists(dir_ / "empty.json"));
    ASSERT_TRUE(robot()->loadCalibration(kFdi11Calibration));
    EXPECT_FALSE(robot()->calibrationScan());
    // A model point typed in the table is taken on the open scan.
    auto* table = robot()->findChild<QTableWidget*>("calibrationPairs");
    ASSERT_NE(table, nullptr);
    table->item(2, 0)->setText(QString::number(robot()->pairs()[2].model.x() + 0.01, 'f', 4));
    ASSERT_TRUE(robot()->calibrationScan());
    EXPECT_EQ(*robot()->calibrationScan(), open);
    ASSERT_TRUE(robot()->saveCalibration(path("cal.json")));
    const Calibration written = readCalibration(path("cal.json").toStdString());
    ASSERT_EQ(written.pairs.size(), 5u);
    EXPECT_EQ(written.pairs[2].model, robot()->pairs()[2].model);
    ASSERT_TRUE(written.scan);
    EXPECT_EQ(*written.scan, open);
    // Undo brings back the table as loaded, scan unknown.
    window_->editHistory()->undo();
    EXPECT_FALSE(robot()->calibrationScan());
    window_->editHistory()->redo();

    ASSERT_TRUE(window_->saveProject(path("design.vprep")));
    auto reopened = std::make_unique<MainWindow>();
    reopened->setSettingsFile(path("settings.ini"));
    QSignalSpy errors(reopened.get(), &MainWindow::errorReported);
    ASSERT_TRUE(reopened->openProject(path("design.vprep")));
    EXPECT_EQ(errors.count(), 0) << reopened->lastError().toStdString();
    ASSERT_TRUE(reopened->robotPanel()->calibrationScan());
    EXPECT_EQ(*reopened->robotPanel()->calibrationScan(), open);
    EXPECT_TRUE(reopened->robotPanel()->calibrate());
}

// A project on the fdi21 scan holding the fdi11 calibration: reported when it opens, kept in
// the table, and refused by Calibrate until it is corrected.
TEST_F(CalibrationWindowTest, AReopenedProjectWhoseCalibrationDoesNotFitIsReported) {
    open(kFdi21Scan);
    const ScanIdentity fdi11 = identifyScan(readMesh(kBundledScan), kFdi11Name);
    robot()->setPairs(readCalibration(kFdi11Calibration).pairs, fdi11);
    ASSERT_TRUE(window_->saveProject(path("wrong.vprep")));

    auto reopened = std::make_unique<MainWindow>();
    reopened->setSettingsFile(path("settings.ini"));
    QSignalSpy errors(reopened.get(), &MainWindow::errorReported);
    ASSERT_TRUE(reopened->openProject(path("wrong.vprep")));
    ASSERT_EQ(errors.count(), 1);
    const std::string reported = reopened->lastError().toStdString();
    EXPECT_EQ(reported.find("Checking the project's calibration on " + std::string(kFdi21Name) +
                            " failed."),
              0u)
        << reported;
    expectNamesEveryPairOffTheScan(reported);
    RobotPanel* panel = reopened->robotPanel();
    EXPECT_EQ(panel->pairs().size(), 5u) << "it stays in the table";
    ASSERT_TRUE(panel->calibrationScan());
    EXPECT_EQ(*panel->calibrationScan(), fdi11);
    const auto* scanLabel = panel->findChild<QLabel*>("calibrationScan");
    ASSERT_NE(scanLabel, nullptr);
    EXPECT_NE(scanLabel->text().indexOf("Warning: the open scan is " + QString(kFdi21Name)), -1)
        << scanLabel->text().toStdString();
    const auto* result = panel->findChild<QLabel*>("calibrationResult");
    ASSERT_NE(result, nullptr);
    EXPECT_EQ(result->text().indexOf("This calibration cannot be used"), 0)
        << result->text().toStdString();
    EXPECT_FALSE(panel->calibrate());
    EXPECT_FALSE(panel->registration());
}

}  // namespace vp::test
