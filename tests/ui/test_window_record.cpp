// The record a project keeps, in the window (QTest under xvfb-run): a design planned, sent to
// the simulated robot with an emergency stop and a resume, and measured, saved and reopened in
// a second window equal — the case, the plan (made again on opening and shown identical), the
// calibration pairs (the registration to be redone), the measurements and the run record; the
// run record autosaved as it happened; the report of the reopened design checked as A4 pages.
// Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <filesystem>
#include <functional>
#include <memory>

#include "app/preparation_plan.h"
#include "mesh/mesh_io.h"
#include "pdf_layout.h"
#include "trajectory/calibration.h"
#include "ui/depth_panel.h"
#include "ui/main_window.h"
#include "ui/measure_panel.h"
#include "ui/plan_panel.h"
#include "ui/robot_panel.h"
#include "window_fixture.h"

namespace vp::test {

namespace {

namespace fs = std::filesystem;

void expectSameMeasurements(const MeasurementRecord& a, const MeasurementRecord& b) {
    EXPECT_EQ(a.layer, b.layer);
    EXPECT_EQ(a.repetitions, b.repetitions);
    ASSERT_EQ(a.featurePoints.size(), b.featurePoints.size());
    for (size_t k = 0; k < a.featurePoints.size(); ++k) {
        EXPECT_EQ(a.featurePoints[k].name, b.featurePoints[k].name);
        EXPECT_EQ(a.featurePoints[k].position, b.featurePoints[k].position);
    }
    ASSERT_EQ(a.poses.size(), b.poses.size());
    for (size_t k = 0; k < a.poses.size(); ++k) {
        EXPECT_EQ(a.poses[k].name, b.poses[k].name);
        EXPECT_EQ(a.poses[k].position, b.poses[k].position) << "pose " << k + 1;
    }
    EXPECT_EQ(a.sources, b.sources);
}

}  // namespace

class WindowRecordTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { windowApplication(); }
    void SetUp() override {
        if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
        dir_ = freshTestDirectory("vp_record_");
    }
    std::unique_ptr<MainWindow> window(const fs::path& autosave) {
        auto w = std::make_unique<MainWindow>();
        w->setCloseQuestion([] { return MainWindow::CloseChoice::Discard; });
        w->setAutosaveDirectory(QString::fromStdString(autosave.string()), 60000);
        return w;
    }
    fs::path dir_;
};

TEST_F(WindowRecordTest, APlannedSentAndMeasuredProjectReopensEqual) {
    std::unique_ptr<MainWindow> first = window(dir_ / "autosave1");
    ASSERT_TRUE(first->openFile(kBundledScan));
    ASSERT_TRUE(showAndWaitForFrame(*first, QSize(1280, 800)));
    first->depthPanel()->setLayersMm({0.15});
    const CaseFields fields{"Ana Müller", "P-0042", "Dr. K. Lee", "Lab 7/2026", "thin enamel"};
    first->setCaseFields(fields);
    QSignalSpy planned(first->planPanel(), &PlanPanel::planned);
    QTest::mouseClick(first->planPanel()->planButton(), Qt::LeftButton);
    ASSERT_TRUE(planned.wait(60000));
    ASSERT_TRUE(first->planPanel()->currentPlan()) << first->planPanel()->message().toStdString();
    const std::string digest = planDigest(*first->planPanel()->currentPlan());

    // The simulated robot: calibrated on the example's pairs, the layer sent, stopped by the
    // emergency stop a third of the way, resumed to its end.
    RobotPanel* robot = first->robotPanel();
    robot->choosePort(QObject::tr("Simulated robot"));
    robot->setSimulationSpeed(100);
    ASSERT_TRUE(robot->connectRobot()) << robot->message().toStdString();
    first->setCalibrationPairs(readCalibration(kCalibration).pairs);
    ASSERT_TRUE(robot->calibrate()) << robot->message().toStdString();
    ASSERT_TRUE(robot->checkPath());
    ASSERT_TRUE(waitUntil([&] { return !robot->busy(); }, 60000));
    ASSERT_TRUE(robot->jobReady()) << robot->message().toStdString();
    QSignalSpy ended(robot, &RobotPanel::layerRunEnded);
    const size_t points = robot->session().job().layers[0].moves.size();
    bool stopped = false;
    QObject::connect(robot, &RobotPanel::progressed, robot, [&](int, qulonglong done, qulonglong) {
        if (!stopped && done >= points / 3) {
            stopped = true;
            QTest::mouseClick(robot->stopButton(), Qt::LeftButton);
        }
    });
    ASSERT_TRUE(robot->sendLayers());
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_EQ(robot->lastReport()->reason, robot::StopReason::Stopped);
    // The run so far is in the autosave already: a crash now would lose none of it.
    const DesignProject autosaved = readProject(first->autosavePath().toStdString());
    ASSERT_EQ(autosaved.runs.size(), 1u);
    EXPECT_EQ(autosaved.runs.front(), robot->layerRun().records().front());
    EXPECT_EQ(autosaved.runs.front().count(RunEventKind::Stopped), 1);
    ASSERT_TRUE(robot->resume());
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_EQ(robot->lastReport()->reason, robot::StopReason::Completed);

    // The feature points measured twice each on the simulated robot.
    MeasurePanel* measure = first->measurePanel();
    ASSERT_TRUE(measure->findFeaturePoints(0)) << measure->message().toStdString();
    measure->setRepetitions(2);
    QSignalSpy measured(measure, &MeasurePanel::measured);
    ASSERT_TRUE(measure->measureAll());
    ASSERT_TRUE(measured.wait(60000)) << measure->message().toStdString();
    ASSERT_TRUE(measure->report());
    const MeasurementRecord measurements = measure->record();
    ASSERT_EQ(measurements.poses.size(), 2 * measurements.featurePoints.size());
    const std::vector<RunRecord> runs = robot->layerRun().records();
    ASSERT_EQ(runs.size(), 1u);
    const std::vector<RunEventKind> kinds = {RunEventKind::Started, RunEventKind::EmergencyStop,
                                             RunEventKind::Stopped, RunEventKind::Resumed,
                                             RunEventKind::Completed};
    ASSERT_EQ(runs.front().events.size(), kinds.size());
    for (size_t k = 0; k < kinds.size(); ++k) EXPECT_EQ(runs.front().events[k].kind, kinds[k]);
    EXPECT_EQ(runs.front().pointsExecuted(), points) << "every point once";
    const std::string project = (dir_ / "case.vprep").string();
    ASSERT_TRUE(first->saveProject(QString::fromStdString(project)));
    const std::vector<PointPair> pairs = first->calibrationPairs();

    // Reopened in another window: everything the dentist did, the plan made again identical.
    std::unique_ptr<MainWindow> second = window(dir_ / "autosave2");
    QSignalSpy replanned(second->planPanel(), &PlanPanel::planned);
    ASSERT_TRUE(second->openProject(QString::fromStdString(project)));
    ASSERT_TRUE(showAndWaitForFrame(*second, QSize(1280, 800)));
    EXPECT_EQ(second->caseFields(), fields);
    EXPECT_EQ(second->robotPanel()->layerRun().records(), runs);
    expectSameMeasurements(second->measurePanel()->record(), measurements);
    ASSERT_TRUE(second->measurePanel()->report()) << "the accuracy table, before the re-plan";
    ASSERT_TRUE(replanned.count() > 0 || replanned.wait(60000));
    ASSERT_TRUE(second->planPanel()->currentPlan());
    EXPECT_EQ(planDigest(*second->planPanel()->currentPlan()), digest);
    const std::string planMessage = second->planPanel()->message().toStdString();
    EXPECT_NE(planMessage.find("identical to the saved plan (SHA-256 " + digest.substr(0, 12)),
              std::string::npos)
        << planMessage;
    expectSameMeasurements(second->measurePanel()->record(), measurements);
    ASSERT_TRUE(second->measurePanel()->report()) << "the accuracy table after the re-plan";
    EXPECT_EQ(second->measurePanel()->report()->points.size(), measure->report()->points.size());
    // The calibration's pairs, and on purpose not their registration: the Robot step says why.
    const std::vector<PointPair> reopened = second->calibrationPairs();
    ASSERT_EQ(reopened.size(), pairs.size());
    for (size_t k = 0; k < pairs.size(); ++k) {
        EXPECT_EQ(reopened[k].model, pairs[k].model);
        EXPECT_EQ(reopened[k].robot, pairs[k].robot);
    }
    EXPECT_FALSE(second->robotPanel()->registration());
    const std::string robotMessage =
        second->robotPanel()->findChild<QLabel*>("calibrationResult")->text().toStdString();
    EXPECT_NE(robotMessage.find("the registration is not kept"), std::string::npos) << robotMessage;
    EXPECT_NE(robotMessage.find("press Calibrate"), std::string::npos) << robotMessage;
    EXPECT_FALSE(second->isWindowModified()) << "reopened as saved";

    // The report of the reopened design: the run record, the case, A4 pages that read right.
    const std::string pdf = (dir_ / "report.pdf").string();
    ASSERT_TRUE(second->exportReport(QString::fromStdString(pdf)))
        << second->lastError().toStdString();
    const std::string html = (dir_ / "report.html").string();
    ASSERT_TRUE(second->exportReport(QString::fromStdString(html)));
    const std::string text = readFileBytes(html);
    for (const std::string& expected :
         {std::string("<th>Patient</th><td>Ana Müller</td>"), std::string("id=\"run\""),
          std::string("<th>Emergency stops</th><td>1</td>"),
          std::string("<th>Stops / resumes</th><td>1 / 1</td>"),
          "<th>Points executed</th><td>" + std::to_string(points) + "</td>",
          std::string("Run on the simulated robot — nothing was cut by the real arm."),
          std::string("Repeatability on the simulated robot (not an accuracy)"),
          std::string("id=\"calibration\""), std::string("scale bar")})
        EXPECT_NE(text.find(expected), std::string::npos) << expected;
    const std::vector<PdfPage> pages = pdfPages(pdf);
    EXPECT_TRUE(allPagesA4(pages));
    EXPECT_TRUE(headersUnbroken(pages, tableHeaders(text)));
    EXPECT_TRUE(figuresOnOneLine(pages, figureCells(text)));
    const std::vector<PdfImage> views = pdfImages(pdf);
    ASSERT_EQ(views.size(), 2u);
    for (const PdfImage& view : views) EXPECT_GE(view.widthPt, 595.28 / 3) << "pt";
    const std::vector<QImage> rendered = renderPdf(pdf, 40);
    ASSERT_EQ(rendered.size(), pages.size());
}

}  // namespace vp::test
