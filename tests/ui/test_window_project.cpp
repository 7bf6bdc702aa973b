// Around the design in the window, under an X server (xvfb-run): project files (round trip,
// corrupt files), one undo history for every design edit, autosave and restore, recent files,
// the screenshot and the HTML report. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTest>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/base64.h"
#include "app/preparation_plan.h"
#include "app/tooth_design.h"
#include "mesh/mesh_io.h"
#include "trajectory/calibration.h"
#include "ui/depth_panel.h"
#include "ui/import_panel.h"
#include "ui/main_window.h"
#include "ui/margin_points_model.h"
#include "ui/robot_panel.h"
#include "ui/viewport_widget.h"
#include "window_fixture.h"

namespace vp::test {

namespace {

namespace fs = std::filesystem;

void closeMessageBoxes() {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w)) box->close();
}

// Everything the window shows of a design.
struct DesignState {
    std::vector<Vec3> points;
    std::vector<Vec3> marginLine;
    std::vector<FaceRegion> regions;
    std::vector<double> layers;
    double depth = 0.0;
    std::optional<std::array<double, 3>> zoneWeights;
    bool flipped = false;
    int tooth = 0;
    PlanSettings plan;
    size_t calibrationPairs = 0;
};

DesignState stateOf(const MainWindow& window) {
    DesignState s;
    s.points = window.marginPoints()->points();
    s.marginLine = window.viewport()->marginLine();
    s.regions = window.viewport()->marginRegions();
    s.layers = window.depthPanel()->layersMm();
    s.depth = window.depthPanel()->depthMm();
    s.zoneWeights = window.zoneWeights();
    s.flipped = window.design()->flipped();
    s.tooth = window.currentProject()->fdiTooth;
    s.plan = window.planSettings();
    s.calibrationPairs = window.calibrationPairs().size();
    return s;
}

void expectSameState(const DesignState& a, const DesignState& b) {
    EXPECT_EQ(a.points, b.points);  // bit for bit
    EXPECT_EQ(a.marginLine, b.marginLine);
    EXPECT_EQ(a.regions, b.regions);
    EXPECT_EQ(a.layers, b.layers);
    EXPECT_EQ(a.depth, b.depth);
    EXPECT_EQ(a.zoneWeights, b.zoneWeights);
    EXPECT_EQ(a.flipped, b.flipped);
    EXPECT_EQ(a.tooth, b.tooth);
    EXPECT_TRUE(a.plan == b.plan) << "bur, scallop, speed and margin profile";
    EXPECT_EQ(a.calibrationPairs, b.calibrationPairs);
}

}  // namespace

class ProjectWindowTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { windowApplication(); }

    void SetUp() override {
        if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
        dir_ = freshTestDirectory("vp_project_");
        window_ = newWindow();
        ASSERT_TRUE(window_->openFile(kBundledScan));  // with its example margin
        ASSERT_TRUE(window_->design()->hasMargin());
    }

    void TearDown() override {
        closeMessageBoxes();
        window_.reset();
        fs::remove_all(dir_);
    }

    std::unique_ptr<MainWindow> newWindow() {
        auto window = std::make_unique<MainWindow>();
        window->setSettingsFile(path("settings.ini"));
        window->resize(900, 650);
        return window;
    }

    void show(MainWindow& window) { ASSERT_TRUE(showAndWaitForFrame(window, window.size())); }

    QString path(const std::string& name) const {
        return QString::fromStdString((dir_ / name).string());
    }

    // A design different from the example in every field.
    void editEveryField() {
        window_->flipPreparationSide();
        ASSERT_TRUE(window_->setTooth(21));
        window_->depthPanel()->setDepthMm(0.42);
        window_->setZoneWeights(std::array<double, 3>{0.6, 1.0, 0.8});
        window_->depthPanel()->setLayersMm({0.2, 0.35, 0.5, 0.7});
        PlanSettings plan;
        plan.plan.bur.diameterMm = 1.0;
        plan.plan.scallopMm = 0.02;
        plan.plan.speedMmS = 8.0;
        plan.marginProfile = MarginProfile::Chamfer;
        window_->setPlanSettings(plan);
        window_->setCalibrationPairs(
            {{{0, 0, 0}, {200, 0, 10}}, {{10, 0, 0}, {210, 0, 10}}, {{0, 10, 0}, {200, 10, 10}}});
        const Vec3 p = window_->marginPoints()->points()[2];
        window_->marginPoints()->move(2, p, p + Vec3(0.0, 0.0, 1.0 / 3.0 * 1e-2));
    }

    fs::path dir_;
    std::unique_ptr<MainWindow> window_;
};

// A calibration read from a project that records no scan for it: the Robot step says so and
// names the project, instead of blaming a CAL.json; pairs set in the window say they were
// entered here.
TEST_F(ProjectWindowTest, ACalibrationWithoutScanRecordSaysItCameFromTheProject) {
    window_->setCalibrationPairs(
        {{{0, 0, 0}, {200, 0, 10}}, {{10, 0, 0}, {210, 0, 10}}, {{0, 10, 0}, {200, 10, 10}}});
    const auto madeOn = [](const MainWindow& window) {
        const auto* label = window.robotPanel()->findChild<QLabel*>("calibrationScan");
        return label ? label->text().toStdString() : std::string("no calibrationScan label");
    };
    EXPECT_EQ(madeOn(*window_),
              "Calibration made on: scan unknown (entered here, no model point taken on an open "
              "scan).");
    ASSERT_TRUE(window_->saveProject(path("no-scan-record.vprep")));
    const nlohmann::json json =
        nlohmann::json::parse(readFileBytes((dir_ / "no-scan-record.vprep").string()));
    ASSERT_EQ(json["calibration"]["pairs"].size(), 3u);
    ASSERT_FALSE(json["calibration"].contains("scan")) << "the case under test: no scan record";

    auto reopened = newWindow();
    ASSERT_TRUE(reopened->openProject(path("no-scan-record.vprep")))
        << reopened->lastError().toStdString();
    EXPECT_FALSE(reopened->robotPanel()->calibrationScan());
    const std::string text = madeOn(*reopened);
    EXPECT_EQ(text,
              "Calibration made on: scan unknown (read from the project no-scan-record.vprep, "
              "which records no scan for its calibration).");
    EXPECT_EQ(text.find("CAL.json"), std::string::npos);
}

TEST_F(ProjectWindowTest, ProjectRoundTripRestoresAnIdenticalDesign) {
    editEveryField();
    const DesignState saved = stateOf(*window_);
    ASSERT_TRUE(saved.flipped);
    EXPECT_TRUE(window_->isWindowModified());
    ASSERT_TRUE(window_->saveProject(path("design.vprep")));
    EXPECT_FALSE(window_->isWindowModified());
    EXPECT_EQ(window_->projectPath(), path("design.vprep"));
    EXPECT_TRUE(window_->editHistory()->isClean());

    // The scan is stored relative to the project.
    const nlohmann::json json =
        nlohmann::json::parse(readFileBytes((dir_ / "design.vprep").string()));
    EXPECT_TRUE(fs::path(json["scan"]["path"].get<std::string>()).is_relative());

    auto reopened = newWindow();
    ASSERT_TRUE(reopened->openProject(path("design.vprep"))) << reopened->lastError().toStdString();
    expectSameState(saved, stateOf(*reopened));
    EXPECT_EQ(reopened->editHistory()->count(), 0) << "a fresh edit history";
    EXPECT_FALSE(reopened->isWindowModified());
    EXPECT_EQ(reopened->viewport()->mesh()->positions, window_->viewport()->mesh()->positions);

    // Embedded: the copy opens without the original scan's folder.
    ASSERT_TRUE(window_->saveProject(path("embedded.vprep"), true));
    fs::copy_file(dir_ / "embedded.vprep", dir_ / "moved.vprep");
    auto embedded = newWindow();
    ASSERT_TRUE(embedded->openProject(path("moved.vprep"))) << embedded->lastError().toStdString();
    expectSameState(saved, stateOf(*embedded));
    EXPECT_EQ(embedded->viewport()->mesh()->triangles, window_->viewport()->mesh()->triangles);
    // And saved again it stays embedded (there is no scan file to refer to).
    ASSERT_TRUE(embedded->saveProject(path("again.vprep")));
    const nlohmann::json again =
        nlohmann::json::parse(readFileBytes((dir_ / "again.vprep").string()));
    EXPECT_TRUE(again["scan"].contains("embedded"));
}

TEST_F(ProjectWindowTest, ASimplifiedScanGoesIntoTheProject) {
    window_->flipPreparationSide();
    auto* import = window_->findChild<ImportPanel*>();
    ASSERT_NE(import, nullptr);
    const int faces = window_->viewport()->mesh()->faceCount();
    import->setTargetFaces(faces / 2);
    QSignalSpy ended(import, &ImportPanel::simplificationEnded);
    ASSERT_TRUE(import->startSimplification());
    ASSERT_TRUE(ended.wait(60000));
    const TriangleMesh simplified = *window_->viewport()->mesh();
    ASSERT_LT(simplified.faceCount(), faces);
    EXPECT_TRUE(window_->design()->flipped()) << "the side stays through the simplification";
    const DesignState saved = stateOf(*window_);

    ASSERT_TRUE(window_->saveProject(path("simplified.vprep")));
    const DesignProject project = readProject(path("simplified.vprep").toStdString());
    EXPECT_TRUE(project.scanPath.empty());
    EXPECT_FALSE(project.embeddedScan.empty());
    auto reopened = newWindow();
    ASSERT_TRUE(reopened->openProject(path("simplified.vprep")))
        << reopened->lastError().toStdString();
    EXPECT_EQ(reopened->viewport()->mesh()->positions, simplified.positions);
    EXPECT_EQ(reopened->viewport()->mesh()->triangles, simplified.triangles);
    expectSameState(saved, stateOf(*reopened));
    // Undoing the simplification makes the project refer to the scan file again.
    window_->editHistory()->undo();
    ASSERT_EQ(window_->viewport()->mesh()->faceCount(), faces);
    EXPECT_FALSE(window_->currentProject()->scanPath.empty());
}

TEST_F(ProjectWindowTest, CorruptProjectIsReportedAndTheCurrentDesignStays) {
    ASSERT_TRUE(window_->saveProject(path("good.vprep")));
    const std::string good = readFileBytes((dir_ / "good.vprep").string());
    editEveryField();
    const DesignState before = stateOf(*window_);
    const int edits = window_->editHistory()->count();
    const auto withText = [&](const std::string& from, const std::string& to) {
        std::string text = good;
        const size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    };
    // NaN before the first coordinate of the first margin point.
    std::string nan = good;
    nan.insert(nan.find('[', nan.find('[', nan.find("\"points\"")) + 1) + 1, "NaN, ");
    const struct {
        std::string name, text, expected;
    } cases[] = {
        {"truncated.vprep", good.substr(0, good.size() - 40), "malformed JSON at byte"},
        {"version.vprep", withText("\"version\": 2", "\"version\": 99"), "/version"},
        {"scan.vprep", withText("\"path\": \"", "\"path\": \"gone/"), "/scan/path"},
        {"nan.vprep", nan, "malformed JSON at byte"},
        {"huge.vprep", withText("\"fdi\": 11", "\"fdi\": 1e300"), "/tooth/fdi"},
        {"overflow.vprep", withText("\"fdi\": 11", "\"fdi\": 1e400"), "too large for a double"},
        {"depth.vprep", withText("\"shownMm\": 0.15", "\"shownMm\": 15"), "/depth/shownMm"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        std::ofstream(dir_ / c.name, std::ios::binary) << c.text;
        EXPECT_FALSE(window_->openProject(path(c.name)));
        const QString error = window_->lastError();
        EXPECT_TRUE(error.contains(QString::fromStdString(c.name))) << error.toStdString();
        EXPECT_TRUE(error.contains(QString::fromStdString(c.expected))) << error.toStdString();
        closeMessageBoxes();
        expectSameState(before, stateOf(*window_));
        EXPECT_EQ(window_->editHistory()->count(), edits) << "the edit history stays too";
        EXPECT_EQ(window_->projectPath(), path("good.vprep"));
    }
}

// The Plan step's settings, edited in its boxes, are design edits too: one per settled value,
// undone and redone in the same history; setting them from a project records nothing.
TEST_F(ProjectWindowTest, PlanSettingsEditedInThePanelUndoAndRedo) {
    show(*window_);
    EditHistory* undo = window_->editHistory();
    const int base = undo->count();
    auto* diameter = window_->findChild<QDoubleSpinBox*>("burDiameter");
    auto* speed = window_->findChild<QDoubleSpinBox*>("burSpeed");
    ASSERT_NE(diameter, nullptr);
    ASSERT_NE(speed, nullptr);
    const PlanSettings start = window_->planSettings();
    diameter->setValue(1.6);
    speed->setValue(8.0);
    EXPECT_EQ(undo->count(), base + 2);
    EXPECT_EQ(window_->planSettings().plan.bur.diameterMm, 1.6);
    undo->undo();
    EXPECT_EQ(window_->planSettings().plan.speedMmS, start.plan.speedMmS);
    EXPECT_EQ(window_->planSettings().plan.bur.diameterMm, 1.6);
    undo->undo();
    EXPECT_TRUE(window_->planSettings() == start);
    EXPECT_EQ(diameter->value(), start.plan.bur.diameterMm) << "the panel shows the undone value";
    undo->redo();
    undo->redo();
    EXPECT_EQ(window_->planSettings().plan.speedMmS, 8.0);
    EXPECT_EQ(undo->count(), base + 2) << "undo and redo record nothing";
    window_->setPlanSettings(start);
    EXPECT_EQ(undo->count(), base + 2) << "a setting from a project is not an edit";
}

// Four calibration pairs on the bundled scan around its labial window (the example's first
// four model points), robot points 180 mm ahead and 80 mm below them, the fourth 0.3 mm off
// that rigid motion: residuals that are not zero, and a calibration that fits the tooth.
const std::vector<PointPair> kFourCalibrationPairs = {
    {{54.4444, 0.3348, 64.7965}, {234.4444, 0.3348, -15.2035}},
    {{53.6871, 0.1692, 60.7254}, {233.6871, 0.1692, -19.2746}},
    {{49.775, 0.9619, 61.2175}, {229.775, 0.9619, -18.7825}},
    {{50.1907, 1.7228, 67.4321}, {230.4907, 1.7228, -12.5679}}};

// The Robot step's calibration table is a design edit too: adding and removing a pair and
// typing in a cell are one edit each, undo and redo restore the table and the registration on
// it (its residuals shown), and each marks the project modified.
TEST_F(ProjectWindowTest, CalibrationTableEditsUndoAndRedo) {
    show(*window_);
    EditHistory* undo = window_->editHistory();
    RobotPanel* robot = window_->robotPanel();
    auto* table = robot->findChild<QTableWidget*>("calibrationPairs");
    auto* add = robot->findChild<QPushButton*>("addCalibrationPoint");
    auto* remove = robot->findChild<QPushButton*>("removeCalibrationPoint");
    auto* result = robot->findChild<QLabel*>("calibrationResult");
    ASSERT_TRUE(table && add && remove && result);
    const std::vector<PointPair> start = kFourCalibrationPairs;
    const int base = undo->count();
    window_->setCalibrationPairs(start);
    EXPECT_EQ(undo->count(), base) << "pairs from a project are not an edit";
    ASSERT_TRUE(window_->saveProject(path("calibration.vprep")));
    ASSERT_FALSE(window_->isWindowModified());
    ASSERT_TRUE(robot->calibrate());
    EXPECT_EQ(undo->count(), base + 1) << "Calibrate is one edit";
    EXPECT_EQ(undo->undoLabel(), "calibrate on 4 points");
    QStringList residuals;
    for (int row = 0; row < 4; ++row) residuals << table->item(row, 6)->text();
    EXPECT_NE(residuals[3], "0.0000");
    const QString calibrated = result->text();
    const Registration registration = *robot->registration();

    // A cell typed in: one edit; the registration on the old pairs and its residuals go.
    QSignalSpy registrationChanged(robot, &RobotPanel::registrationChanged);
    table->item(1, 3)->setText("234.6871");
    EXPECT_EQ(undo->count(), base + 2);
    EXPECT_EQ(undo->undoLabel(), "calibration point 2 robot x");
    EXPECT_TRUE(window_->isWindowModified());
    EXPECT_FALSE(robot->registration());
    EXPECT_EQ(registrationChanged.count(), 1);
    for (int row = 0; row < 4; ++row) EXPECT_EQ(table->item(row, 6), nullptr) << row;
    EXPECT_EQ(result->text(), "The points changed: calibrate again.");
    EXPECT_EQ(window_->calibrationPairs()[1].robot, Vec3(234.6871, 0.1692, -19.2746));

    undo->undo();
    EXPECT_EQ(table->item(1, 3)->text(), "233.6871");
    ASSERT_TRUE(robot->registration()) << "the registration on these pairs is back";
    EXPECT_EQ(robot->registration()->residualsMm, registration.residualsMm);
    EXPECT_EQ(robot->registration()->modelToRobot.rotation, registration.modelToRobot.rotation);
    for (int row = 0; row < 4; ++row) EXPECT_EQ(table->item(row, 6)->text(), residuals[row]);
    EXPECT_EQ(result->text(), calibrated);
    EXPECT_EQ(registrationChanged.count(), 2);
    undo->redo();
    EXPECT_EQ(table->item(1, 3)->text(), "234.6871");
    EXPECT_FALSE(robot->registration());
    EXPECT_EQ(table->item(0, 6), nullptr);
    undo->undo();

    // Add a pair, then remove the first: one edit each, undone back to the four pairs.
    QTest::mouseClick(add, Qt::LeftButton);
    EXPECT_EQ(table->rowCount(), 5);
    EXPECT_EQ(undo->count(), base + 2) << "the undone cell edit is replaced";
    EXPECT_EQ(undo->undoLabel(), "add calibration point 5");
    for (int c = 0; c < 6; ++c) EXPECT_EQ(table->item(4, c)->text(), "0.0000");
    EXPECT_FALSE(robot->registration());
    table->selectRow(0);
    QTest::mouseClick(remove, Qt::LeftButton);
    EXPECT_EQ(undo->count(), base + 3);
    EXPECT_EQ(undo->undoLabel(), "remove calibration point 1");
    ASSERT_EQ(window_->calibrationPairs().size(), 4u);
    EXPECT_EQ(window_->calibrationPairs()[0].robot, start[1].robot);
    undo->undo();
    ASSERT_EQ(window_->calibrationPairs().size(), 5u);
    EXPECT_EQ(window_->calibrationPairs()[0].robot, start[0].robot);
    undo->undo();
    const std::vector<PointPair> back = window_->calibrationPairs();
    ASSERT_EQ(back.size(), start.size());
    for (size_t k = 0; k < start.size(); ++k) {
        EXPECT_EQ(back[k].model, start[k].model) << k;
        EXPECT_EQ(back[k].robot, start[k].robot) << k;
    }
    ASSERT_TRUE(robot->registration());
    EXPECT_EQ(table->item(3, 6)->text(), residuals[3]);
    undo->redo();
    undo->redo();
    EXPECT_EQ(table->rowCount(), 4);
    EXPECT_EQ(window_->calibrationPairs()[0].robot, start[1].robot);
    EXPECT_EQ(undo->count(), base + 3) << "undo and redo record nothing";
    EXPECT_TRUE(window_->isWindowModified());
    // What is saved is the table shown.
    ASSERT_TRUE(window_->saveProject(path("calibration.vprep")));
    auto reopened = newWindow();
    ASSERT_TRUE(reopened->openProject(path("calibration.vprep")));
    ASSERT_EQ(reopened->calibrationPairs().size(), 4u);
    EXPECT_EQ(reopened->calibrationPairs()[0].robot, start[1].robot);
    EXPECT_EQ(reopened->calibrationPairs()[3].robot, Vec3(0, 0, 0));

    // The selected margin point as a row's model point, and a CAL.json loaded: one edit each.
    auto* useMargin = robot->findChild<QPushButton*>("useMarginPoint");
    ASSERT_NE(useMargin, nullptr);
    window_->marginPoints()->setSelected(2);
    const Vec3 margin = window_->marginPoints()->points()[2];
    table->selectRow(1);
    QTest::mouseClick(useMargin, Qt::LeftButton);
    EXPECT_EQ(undo->count(), base + 4);
    EXPECT_EQ(undo->undoLabel(), "calibration point 2 from the margin point");
    for (int c = 0; c < 3; ++c)
        EXPECT_EQ(table->item(1, c)->text(), QString::number(margin[c], 'f', 4)) << c;
    const std::vector<PointPair> file =
        readCalibration(VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.calibration.json").pairs;
    ASSERT_TRUE(
        robot->loadCalibration(VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.calibration.json"));
    EXPECT_EQ(undo->count(), base + 5);
    EXPECT_EQ(undo->undoLabel(),
              "load the calibration incisor_cbct_openfulljaw_p26_fdi11.calibration.json");
    EXPECT_EQ(table->rowCount(), int(file.size()));
    undo->undo();
    EXPECT_EQ(table->rowCount(), 4);
    EXPECT_EQ(table->item(1, 0)->text(), QString::number(margin.x(), 'f', 4));
    undo->undo();
    EXPECT_EQ(window_->calibrationPairs()[1].model, start[2].model);
}

// Calibrate after an edit of the table: undo returns to the uncalibrated edited table, then to
// the table before the edit; redo brings the edit back uncalibrated, then the registration and
// residuals Calibrate computed, exactly.
TEST_F(ProjectWindowTest, CalibrateIsOneUndoStep) {
    show(*window_);
    EditHistory* undo = window_->editHistory();
    RobotPanel* robot = window_->robotPanel();
    auto* table = robot->findChild<QTableWidget*>("calibrationPairs");
    auto* calibrate = robot->findChild<QPushButton*>("calibrate");
    auto* result = robot->findChild<QLabel*>("calibrationResult");
    ASSERT_TRUE(table && calibrate && result);
    const std::vector<PointPair> start = kFourCalibrationPairs;
    const int base = undo->count();
    window_->setCalibrationPairs(start);
    QSignalSpy registrationChanged(robot, &RobotPanel::registrationChanged);

    table->item(3, 3)->setText("230.6907");
    ASSERT_EQ(undo->count(), base + 1);
    EXPECT_EQ(undo->undoLabel(), "calibration point 4 robot x");
    std::vector<PointPair> edited = start;
    edited[3].robot = Vec3(230.6907, 1.7228, -12.5679);
    const Registration expected = registerRigid(edited);
    ASSERT_GT(expected.residualsMm[3], 0.1) << "residuals that show";

    QTest::mouseClick(calibrate, Qt::LeftButton);
    EXPECT_EQ(undo->count(), base + 2);
    EXPECT_EQ(undo->undoLabel(), "calibrate on 4 points");
    ASSERT_TRUE(robot->registration());
    EXPECT_EQ(robot->registration()->residualsMm, expected.residualsMm);
    EXPECT_EQ(registrationChanged.count(), 1);
    QStringList residuals;
    for (int row = 0; row < 4; ++row) {
        ASSERT_NE(table->item(row, 6), nullptr) << row;
        residuals << table->item(row, 6)->text();
        EXPECT_EQ(residuals[row], QString::number(expected.residualsMm[size_t(row)], 'f', 4));
    }
    const QString calibrated = result->text();
    EXPECT_EQ(calibrated.section('\n', 0, 0),
              QString("Calibrated on 4 points: RMS %1 mm, max %2 mm.")
                  .arg(expected.rmsMm, 0, 'f', 4)
                  .arg(expected.maxResidualMm, 0, 'f', 4));
    EXPECT_TRUE(calibrated.section('\n', 1).startsWith("Expected error over the preparation area "))
        << calibrated.toStdString();
    QTest::mouseClick(calibrate, Qt::LeftButton);
    EXPECT_EQ(undo->count(), base + 2) << "the same registration again records nothing";
    const int changes = registrationChanged.count();

    undo->undo();
    EXPECT_FALSE(robot->registration()) << "back to the uncalibrated table";
    EXPECT_EQ(registrationChanged.count(), changes + 1);
    for (int row = 0; row < 4; ++row) EXPECT_EQ(table->item(row, 6), nullptr) << row;
    EXPECT_EQ(result->text(), "4 points: calibrate.");
    EXPECT_EQ(table->item(3, 3)->text(), "230.6907") << "the edit stays";
    EXPECT_EQ(undo->redoLabel(), "calibrate on 4 points");
    undo->undo();
    EXPECT_EQ(table->item(3, 3)->text(), "230.4907");
    EXPECT_FALSE(robot->registration());

    undo->redo();
    EXPECT_EQ(table->item(3, 3)->text(), "230.6907");
    EXPECT_FALSE(robot->registration()) << "the edit as it was made: not calibrated";
    EXPECT_EQ(table->item(3, 6), nullptr);
    undo->redo();
    ASSERT_TRUE(robot->registration()) << "redo restores the registration";
    EXPECT_EQ(robot->registration()->residualsMm, expected.residualsMm);
    EXPECT_EQ(robot->registration()->modelToRobot.rotation, expected.modelToRobot.rotation);
    EXPECT_EQ(robot->registration()->modelToRobot.translation, expected.modelToRobot.translation);
    for (int row = 0; row < 4; ++row) {
        ASSERT_NE(table->item(row, 6), nullptr) << row;
        EXPECT_EQ(table->item(row, 6)->text(), residuals[row]) << row;
    }
    EXPECT_EQ(result->text(), calibrated);
    EXPECT_EQ(window_->calibrationPairs()[3].robot, Vec3(230.6907, 1.7228, -12.5679));
    EXPECT_EQ(undo->count(), base + 2) << "undo and redo record nothing";
    EXPECT_FALSE(undo->canRedo());
}

TEST_F(ProjectWindowTest, DepthFlipToothAndLayersUndoAndRedoInOneHistory) {
    show(*window_);
    EditHistory* undo = window_->editHistory();
    DepthPanel* depth = window_->depthPanel();
    const DesignState start = stateOf(*window_);
    const int base = undo->count();

    // A drag of the slider is one edit, however many steps it takes.
    QSlider* slider = depth->slider();
    slider->setSliderDown(true);
    for (int value = 16; value <= 40; value += 3) slider->setValue(value);
    slider->setSliderDown(false);
    EXPECT_DOUBLE_EQ(depth->depthMm(), 0.40);
    EXPECT_EQ(undo->count(), base + 1);
    // Two settled changes (keyboard, spin box) are two.
    depth->setDepthMm(0.5);
    depth->setDepthMm(0.6);
    EXPECT_EQ(undo->count(), base + 3);
    undo->undo();
    EXPECT_DOUBLE_EQ(depth->depthMm(), 0.5);
    undo->undo();
    undo->undo();
    EXPECT_DOUBLE_EQ(depth->depthMm(), 0.15);
    undo->redo();
    EXPECT_DOUBLE_EQ(depth->depthMm(), 0.40);
    EXPECT_EQ(undo->count(), base + 3) << "undo and redo record nothing";

    // Flip.
    window_->flipPreparationSide();
    ASSERT_TRUE(window_->design()->flipped());
    const std::vector<FaceRegion> flipped = window_->viewport()->marginRegions();
    EXPECT_NE(flipped, start.regions);
    undo->undo();
    EXPECT_FALSE(window_->design()->flipped());
    EXPECT_EQ(window_->viewport()->marginRegions(), start.regions);
    undo->redo();
    EXPECT_TRUE(window_->design()->flipped());
    EXPECT_EQ(window_->viewport()->marginRegions(), flipped);

    // The three-zone depth profile.
    window_->setZoneWeights(std::array<double, 3>{0.5, 1.0, 0.75});
    ASSERT_TRUE(window_->zoneWeights());
    EXPECT_EQ((*window_->zoneWeights())[2], 0.75);
    undo->undo();
    EXPECT_FALSE(window_->zoneWeights());
    undo->redo();
    ASSERT_TRUE(window_->zoneWeights());
    EXPECT_EQ((*window_->zoneWeights())[0], 0.5);

    // Tooth: the combo box and the viewport follow.
    ASSERT_TRUE(window_->setTooth(22));
    QComboBox* combo = nullptr;
    for (QComboBox* c : window_->findChildren<QComboBox*>())
        if (c->findText("21") >= 0) combo = c;
    ASSERT_NE(combo, nullptr);
    EXPECT_EQ(combo->currentText(), "22");
    undo->undo();
    EXPECT_EQ(window_->currentProject()->fdiTooth, 11);
    EXPECT_EQ(combo->currentText(), "11");
    undo->redo();
    EXPECT_EQ(window_->currentProject()->fdiTooth, 22);
    // Choosing in the combo box is an edit as well.
    combo->setCurrentText("12");
    EXPECT_EQ(window_->currentProject()->fdiTooth, 12);
    undo->undo();
    EXPECT_EQ(combo->currentText(), "22");

    // Layers: Add layer is an edit (and selects the new layer: a depth edit).
    const int beforeAdd = undo->index();
    QPushButton* add = nullptr;
    for (QPushButton* b : depth->findChildren<QPushButton*>())
        if (b->text() == "Add layer") add = b;
    ASSERT_NE(add, nullptr);
    QTest::mouseClick(add, Qt::LeftButton);
    EXPECT_EQ(depth->layersMm(), (std::vector<double>{0.15, 0.30, 0.45, 0.60}));
    EXPECT_DOUBLE_EQ(depth->depthMm(), 0.60);
    EXPECT_EQ(undo->index(), beforeAdd + 2);
    undo->undo();
    undo->undo();
    EXPECT_EQ(depth->layersMm(), start.layers);
    undo->redo();
    EXPECT_EQ(depth->layersMm(), (std::vector<double>{0.15, 0.30, 0.45, 0.60}));
    // Editing a layer's depth in the list is an edit.
    undo->redo();
    depth->layerList()->item(1)->setText("0.33");
    EXPECT_EQ(depth->layersMm(), (std::vector<double>{0.15, 0.33, 0.45, 0.60}));
    undo->undo();
    EXPECT_EQ(depth->layersMm(), (std::vector<double>{0.15, 0.30, 0.45, 0.60}));

    // The margin points share the history: undoing everything gives the opened design.
    while (undo->index() > 1) undo->undo();
    expectSameState(start, stateOf(*window_));
}

TEST_F(ProjectWindowTest, AutosaveIsWrittenOnEditsAndRestoredAfterACrash) {
    window_->setAutosaveDirectory(path("autosave"), 60000);
    const QString autosave = window_->autosavePath();
    ASSERT_FALSE(autosave.isEmpty());
    ASSERT_TRUE(window_->saveProject(path("design.vprep")));
    EXPECT_FALSE(QFileInfo::exists(autosave)) << "a saved design needs no autosave";

    // Each committed edit is written at once.
    editEveryField();
    ASSERT_TRUE(QFileInfo::exists(autosave));
    const DesignProject written = readProject(autosave.toStdString());
    EXPECT_EQ(written.marginPoints, window_->marginPoints()->points());
    EXPECT_TRUE(written.flipped);
    EXPECT_EQ(written.layersMm, window_->depthPanel()->layersMm());
    EXPECT_EQ(written.calibration.size(), 3u);
    EXPECT_EQ(written.savedAs, path("design.vprep").toStdString());

    // Other changes (a point being dragged) within the interval.
    window_->setAutosaveDirectory(path("autosave"), 50);
    const Vec3 original = window_->marginPoints()->points()[0];
    const Vec3 dragged = original + Vec3(0.01, 0.0, 0.0);
    window_->marginPoints()->preview(0, dragged);
    QTest::qWait(300);
    EXPECT_EQ(readProject(autosave.toStdString()).marginPoints[0], dragged);
    window_->marginPoints()->move(0, original, dragged);
    const DesignState crashed = stateOf(*window_);

    // A crash: the window goes without a close. The next start offers the autosave.
    window_.reset();
    ASSERT_TRUE(QFileInfo::exists(autosave));
    window_ = newWindow();
    window_->setAutosaveDirectory(path("autosave"));
    QString offered;
    QDateTime when;
    ASSERT_TRUE(window_->offerAutosaveRestore([&](const QString& file, const QDateTime& time) {
        offered = file;
        when = time;
        return true;
    })) << window_->lastError().toStdString();
    EXPECT_EQ(offered, autosave);
    EXPECT_LT(std::abs(when.secsTo(QDateTime::currentDateTime())), 60);
    expectSameState(crashed, stateOf(*window_));
    EXPECT_EQ(window_->projectPath(), path("design.vprep")) << "it belongs to the saved project";
    EXPECT_TRUE(window_->isWindowModified()) << "restored work is not saved yet";

    // Saved and closed cleanly: nothing to offer at the next start.
    ASSERT_TRUE(window_->saveProject(window_->projectPath()));
    EXPECT_FALSE(QFileInfo::exists(autosave));
    window_->close();
    auto next = newWindow();
    next->setAutosaveDirectory(path("autosave"));
    bool asked = false;
    EXPECT_FALSE(next->offerAutosaveRestore([&](const QString&, const QDateTime&) {
        asked = true;
        return true;
    }));
    EXPECT_FALSE(asked);
}

TEST_F(ProjectWindowTest, ClosingAsksAboutUnsavedChangesAndDoesWhatWasChosen) {
    fs::create_directories(dir_ / "cases");
    window_->setAutosaveDirectory(path("autosave"), 60000);
    ASSERT_TRUE(window_->saveProject(path("cases/design.vprep")));
    int asked = 0;
    auto answer = MainWindow::CloseChoice::Cancel;
    window_->setCloseQuestion([&] {
        ++asked;
        return answer;
    });
    window_->show();
    EXPECT_TRUE(window_->close()) << "saved: closes without a question";
    EXPECT_EQ(asked, 0);

    window_->show();
    window_->flipPreparationSide();
    ASSERT_TRUE(window_->isWindowModified());
    EXPECT_FALSE(window_->close()) << "cancelled";
    EXPECT_EQ(asked, 1);
    EXPECT_TRUE(window_->isVisible());
    EXPECT_TRUE(window_->design()->flipped());
    EXPECT_TRUE(QFileInfo::exists(window_->autosavePath())) << "the change keeps its autosave";

    answer = MainWindow::CloseChoice::Save;
    EXPECT_TRUE(window_->close());
    EXPECT_EQ(asked, 2);
    EXPECT_TRUE(readProject(path("cases/design.vprep").toStdString()).flipped);
    EXPECT_FALSE(QFileInfo::exists(window_->autosavePath()));

    window_->show();
    window_->flipPreparationSide();
    answer = MainWindow::CloseChoice::Discard;
    EXPECT_TRUE(window_->close());
    EXPECT_EQ(asked, 3);
    EXPECT_TRUE(readProject(path("cases/design.vprep").toStdString()).flipped)
        << "the saved project stays as it was";
    EXPECT_FALSE(QFileInfo::exists(window_->autosavePath())) << "discarded with the change";

    // A save that fails (the project's folder became a file) keeps the window open.
    window_->show();
    window_->flipPreparationSide();
    fs::remove_all(dir_ / "cases");
    std::ofstream(dir_ / "cases") << "not a folder";
    answer = MainWindow::CloseChoice::Save;
    EXPECT_FALSE(window_->close());
    EXPECT_TRUE(window_->isVisible());
    EXPECT_TRUE(window_->isWindowModified());
    EXPECT_TRUE(QFileInfo::exists(window_->autosavePath()));
}

TEST_F(ProjectWindowTest, AnAutosaveOfAnEmbeddedScanRestoresAndADeclinedOneIsRemoved) {
    ASSERT_TRUE(window_->saveProject(path("embedded.vprep"), true));
    auto window = newWindow();
    ASSERT_TRUE(window->openProject(path("embedded.vprep")));
    window->setAutosaveDirectory(path("autosave"));
    window->flipPreparationSide();
    const DesignState flipped = stateOf(*window);
    window.reset();  // crash
    fs::remove(dir_ / "embedded.vprep");

    auto restored = newWindow();
    restored->setAutosaveDirectory(path("autosave"));
    ASSERT_TRUE(restored->offerAutosaveRestore([](const QString&, const QDateTime&) {
        return true;
    })) << restored->lastError().toStdString();
    expectSameState(flipped, stateOf(*restored));
    ASSERT_TRUE(restored->saveProject(path("rescued.vprep")));
    EXPECT_TRUE(readProject(path("rescued.vprep").toStdString()).scanPath.empty())
        << "the scan is embedded again, not a reference to the autosave's copy";
    EXPECT_FALSE(QFileInfo::exists(restored->autosavePath()));
    // A declined autosave is removed.
    restored->flipPreparationSide();
    ASSERT_TRUE(QFileInfo::exists(restored->autosavePath()));
    restored.reset();
    auto declined = newWindow();
    declined->setAutosaveDirectory(path("autosave"));
    EXPECT_FALSE(
        declined->offerAutosaveRestore([](const QString&, const QDateTime&) { return false; }));
    EXPECT_FALSE(QFileInfo::exists(declined->autosavePath()));
    EXPECT_TRUE(fs::is_empty(dir_ / "autosave"));
}

TEST_F(ProjectWindowTest, RecentFilesAreKeptInTheSettingsFile) {
    const QString scan = QFileInfo(kBundledScan).absoluteFilePath();
    EXPECT_EQ(window_->recentFiles(), QStringList{scan});
    ASSERT_TRUE(window_->saveProject(path("a.vprep")));
    ASSERT_TRUE(window_->saveProject(path("b.vprep")));
    EXPECT_EQ(window_->recentFiles(), (QStringList{path("b.vprep"), path("a.vprep"), scan}));
    ASSERT_TRUE(window_->openProject(path("a.vprep")));
    EXPECT_EQ(window_->recentFiles(), (QStringList{path("a.vprep"), path("b.vprep"), scan}));
    EXPECT_TRUE(QFileInfo::exists(path("settings.ini")));

    // Another window (the next start) reads the same list; the menu shows it.
    auto next = newWindow();
    EXPECT_EQ(next->recentFiles(), (QStringList{path("a.vprep"), path("b.vprep"), scan}));
    QMenu* recent = nullptr;
    for (QMenu* menu : next->findChildren<QMenu*>())
        if (menu->title() == "Open &recent") recent = menu;
    ASSERT_NE(recent, nullptr);
    emit recent->aboutToShow();
    ASSERT_EQ(recent->actions().size(), 3);
    EXPECT_TRUE(recent->actions()[1]->text().startsWith("b.vprep"));
    recent->actions()[1]->trigger();
    EXPECT_EQ(next->projectPath(), path("b.vprep"));

    // A file that is gone is reported and dropped.
    fs::remove(dir_ / "a.vprep");
    EXPECT_FALSE(next->openRecent(path("a.vprep")));
    EXPECT_TRUE(next->lastError().contains("a.vprep"));
    EXPECT_EQ(next->recentFiles(), (QStringList{path("b.vprep"), scan}));
    // At most ten, most recent first.
    for (int k = 0; k < 12; ++k) next->saveProject(path("p" + std::to_string(k) + ".vprep"));
    EXPECT_EQ(next->recentFiles().size(), RecentFiles::kMaxFiles);
    EXPECT_EQ(next->recentFiles().front(), path("p11.vprep"));
}

TEST_F(ProjectWindowTest, ScreenshotAndReportShowTheDesign) {
    show(*window_);
    ASSERT_TRUE(window_->saveScreenshot(path("shot.png")));
    const QImage shot(path("shot.png"));
    ASSERT_FALSE(shot.isNull());
    EXPECT_EQ(shot.size(), window_->viewport()->grabFramebuffer().size());

    QSignalSpy prepared(window_.get(), &MainWindow::layersPrepared);
    ASSERT_TRUE(window_->prepareAllLayers());
    ASSERT_TRUE(prepared.wait(60000));
    ASSERT_EQ(window_->preparedLayers().size(), 3u);
    // The dentist looks from the mesial side, turned a little: the report's views must not
    // take that away.
    window_->viewport()->setView(ToothView::Mesial);
    const QPoint centre = window_->viewport()->rect().center();
    const Vec3 mesialEye = window_->viewport()->camera().eye();
    test::leftDrag(window_->viewport(), centre, centre + QPoint(40, 25));
    const Camera before = window_->viewport()->camera();
    ASSERT_GT((before.eye() - mesialEye).norm(), 1.0) << "the drag turned the view";
    ASSERT_TRUE(window_->exportReport(path("report.html"))) << window_->lastError().toStdString();
    EXPECT_LT((window_->viewport()->camera().eye() - before.eye()).norm(), 1e-9);
    EXPECT_LT((window_->viewport()->camera().up() - before.up()).norm(), 1e-12);
    EXPECT_LT((window_->viewport()->camera().target() - before.target()).norm(), 1e-9);
    EXPECT_FALSE(fs::exists(dir_ / "report.html.partial"));
    const std::string html = readFileBytes((dir_ / "report.html").string());
    for (const char* expected :
         {"<th>Tooth (FDI)</th><td>11</td>", "<th>Layers</th><td>0.15 / 0.30 / 0.45 mm</td>",
          "<th>Bur diameter</th><td>1.2 mm</td>", "<th>Margin points</th><td>",
          "<th>Margin profile</th><td>shoulder</td>", "Labial view", "Incisal view",
          "id=\"layers\""})
        EXPECT_NE(html.find(expected), std::string::npos) << expected;
    EXPECT_EQ(html.find("id=\"plan\""), std::string::npos) << "no plan, no bur path table";
    EXPECT_EQ(html.find("id=\"accuracy\""), std::string::npos) << "no measurements, no table";
    // One row per layer, each closed and consistently oriented (after its depth and faces).
    const std::string figure = "<td class=\"n\" style=\"white-space:nowrap\" align=\"right\">";
    for (const char* depth : {"0.15", "0.30", "0.45"}) {
        const size_t row = html.find("<tr>" + figure + depth + "</td>", html.find("id=\"layers\""));
        ASSERT_NE(row, std::string::npos) << depth;
        const size_t faces = html.find("</td>", html.find("</td>", row) + 5) + 5;
        EXPECT_EQ(html.compare(faces, 24, "<td>yes</td><td>yes</td>"), 0) << html.substr(row, 300);
    }
    // Two PNG views of the viewport's size, showing the blue preparation area.
    size_t at = 0;
    int images = 0;
    while ((at = html.find("data:image/png;base64,", at)) != std::string::npos) {
        at += 22;
        const std::string text = html.substr(at, html.find('"', at) - at);
        std::string png;
        size_t bad = 0;
        ASSERT_TRUE(decodeBase64(text, png, bad));
        const QImage image =
            QImage::fromData(reinterpret_cast<const uchar*>(png.data()), int(png.size()), "PNG");
        ASSERT_FALSE(image.isNull());
        EXPECT_EQ(image.size(), shot.size());
        int blue = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QColor p = image.pixelColor(x, y);
                blue += p.blue() > p.red() + 60 && p.blue() > p.green() + 20;
            }
        EXPECT_GT(blue, 100) << "view " << images;
        ++images;
    }
    EXPECT_EQ(images, 2);

    // The same report as PDF: A4 pages holding the two views, written whole or not at all.
    ASSERT_TRUE(window_->exportReport(path("report.pdf"))) << window_->lastError().toStdString();
    EXPECT_FALSE(fs::exists(dir_ / "report.pdf.partial"));
    const std::string pdf = readFileBytes((dir_ / "report.pdf").string());
    EXPECT_EQ(pdf.compare(0, 5, "%PDF-"), 0);
    EXPECT_NE(pdf.find("%%EOF", pdf.size() - 16), std::string::npos);
    size_t pages = 0, views = 0;
    for (size_t at = 0; (at = pdf.find("/Type /Page\n", at)) != std::string::npos; ++at) ++pages;
    for (size_t at = 0; (at = pdf.find("/Subtype /Image", at)) != std::string::npos; ++at) ++views;
    EXPECT_GE(pages, 1u);
    EXPECT_LE(pages, 4u);
    EXPECT_EQ(views, 2u);
    EXPECT_NE(pdf.find("/MediaBox [0 0 595"), std::string::npos) << "A4";
    // A folder that cannot be written: refused with the file named, nothing left behind.
    EXPECT_FALSE(window_->exportReport(path("missing/report.pdf")));
    EXPECT_NE(window_->lastError().indexOf("report.pdf"), -1) << window_->lastError().toStdString();
}

}  // namespace vp::test
