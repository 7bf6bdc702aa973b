// The Verify step in the window, driven with QTest under an X server (xvfb-run): the bundled
// fdi11 scan with its example margin, one layer of 0.30 mm planned; the scan of the cut tooth
// made from that planned layer itself (cropped to the crown, every face split in four, a bump
// of 0.08 mm left and a dip of 0.05 mm cut too deep, moved by a known rigid motion), written
// to a file and imported through the panel. The fit and its figures, the deviation map and its
// regions, a click flying the camera to a region, the other incisor refused with nothing
// changed, picked pairs as the fit's start (given, and clicked on the viewport on both scans),
// the touch-up sent by the Robot step on the simulated robot, the project keeping the comparison
// and reopening it equal (or, its file gone, as saved), and the simulated cut's prediction beside
// the measurement. Without a display every test is skipped.

#include <gtest/gtest.h>
#include <unistd.h>

#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>

#include "after_cut_scans.h"
#include "app/after_cut_comparison.h"
#include "app/project_file.h"
#include "mesh/mesh_io.h"
#include "mesh_queries.h"
#include "trajectory/calibration.h"
#include "ui/colour_legend.h"
#include "ui/depth_panel.h"
#include "ui/main_window.h"
#include "ui/plan_panel.h"
#include "ui/robot_panel.h"
#include "ui/simulated_cut_panel.h"
#include "ui/step_list.h"
#include "ui/verify_panel.h"
#include "ui/viewport_widget.h"
#include "window_fixture.h"

namespace vp::test {
namespace {

// The window, planned once for every test of the file (planning takes a while).
struct Planned {
    std::unique_ptr<MainWindow> window;
    std::filesystem::path dir;
    QString afterScan;      ///< the cut tooth's scan, moved by `motion`
    RigidTransform motion;  ///< design → after-scan
    BumpAndDip marks;
};

Planned& planned() {
    static Planned p;
    return p;
}

}  // namespace

class VerifyWindowTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        windowApplication();
        if (!haveDisplay()) return;
        Planned& p = planned();
        p.window = std::make_unique<MainWindow>();
        ASSERT_TRUE(p.window->openFile(kBundledScan));
        ASSERT_TRUE(showAndWaitForFrame(*p.window, QSize(1280, 800)));
        p.window->depthPanel()->setLayersMm({0.3});
        QSignalSpy done(p.window->planPanel(), &PlanPanel::planned);
        p.window->planPanel()->planButton()->click();
        ASSERT_TRUE(done.wait(120000));
        const std::shared_ptr<const PreparationPlan> plan = p.window->planPanel()->currentPlan();
        ASSERT_TRUE(plan) << p.window->planPanel()->message().toStdString();
        // The scan of the cut tooth from the planned layer, the truth known.
        const PreparationLayer& layer = plan->layers.front();
        p.marks = bumpAndDip(layer);
        TriangleMesh scan = crownWithBumpAndDip(layer, p.marks);
        addNoise(scan, 0.003, 11);
        p.motion = randomMotion(35.0, 11);
        // A folder of this process's own: ctest runs the suite's tests side by side.
        p.dir = std::filesystem::path(testing::TempDir()) /
                ("vp_verify_window_" + std::to_string(getpid()));
        std::filesystem::remove_all(p.dir);
        std::filesystem::create_directories(p.dir);
        p.afterScan = QString::fromStdString((p.dir / "cut_tooth.stl").string());
        writeMesh(p.afterScan.toStdString(), moved(scan, p.motion));
    }
    static void TearDownTestSuite() { planned().window.reset(); }
    void SetUp() override {
        if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
        ASSERT_TRUE(window()) << "the plan failed";
        window()->showStep("verify");
    }
    static MainWindow* window() { return planned().window.get(); }
    static VerifyPanel* verify() { return window()->verifyPanel(); }
    static RobotPanel* robot() { return window()->robotPanel(); }
    // The pointer moved over the viewport with no button held, delivered to the viewport itself
    // (not through the X server's cursor, which another window on the screen may be under).
    static void hover(const QPoint& at) {
        QMouseEvent move(QEvent::MouseMove, at, viewport()->mapToGlobal(at), Qt::NoButton,
                         Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(viewport(), &move);
    }
    static QPushButton* button(const char* name) { return verify()->findChild<QPushButton*>(name); }
    // The plan made again (after a project opened) and its comparison measured again.
    static bool settled() {
        return !window()->planPanel()->planning() && window()->planPanel()->currentPlan() &&
               !verify()->comparing();
    }
    static ViewportWidget* viewport() { return window()->viewport(); }
    // Imports `path` through the panel and waits for the run to end.
    static void importAndWait(const QString& path, bool usePairs = false) {
        QSignalSpy done(verify(), &VerifyPanel::compared);
        ASSERT_TRUE(verify()->importScan(path, usePairs)) << verify()->message().toStdString();
        EXPECT_TRUE(verify()->comparing());
        ASSERT_TRUE(waitUntil([] { return !verify()->comparing(); }, 60000));
        ASSERT_FALSE(done.isEmpty());
    }
    // The good scan compared (once; later tests reuse it).
    static void compared() {
        const AfterCutComparison* c = verify()->comparison();
        if (c && c->request.afterScanPath == planned().afterScan.toStdString() &&
            c->request.pairs.empty())
            return;
        importAndWait(planned().afterScan);
        ASSERT_TRUE(verify()->comparison()) << verify()->message().toStdString();
    }
};

TEST_F(VerifyWindowTest, TheScanIsFittedAndItsMapNamesTheBumpAndTheDip) {
    const auto start = std::chrono::steady_clock::now();
    compared();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const AfterCutComparison& c = *verify()->comparison();
    std::printf("imported, fitted and mapped in %.2f s (run %.2f s)\n", seconds, c.seconds);
    // The motion recovered: the fit maps the after-scan back into the design's frame.
    const RigidTransform truth = planned().motion.inverse();
    EXPECT_LE(angleBetween(c.fit.scanToDesign.rotation, truth.rotation), 0.1);
    EXPECT_LE((c.fit.scanToDesign.translation - truth.translation).norm(), 0.02);
    EXPECT_LE(c.fit.rmsMm, 0.02);
    // The figures shown are the fit's.
    const QString figures = verify()->figuresText();
    EXPECT_TRUE(figures.contains("<td>RMS over the inliers</td><td>" +
                                 QString::number(c.fit.rmsMm, 'f', 3) + " mm"))
        << figures.toStdString();
    EXPECT_TRUE(figures.contains(QString::number(100.0 * c.fit.inlierFraction, 'f', 1) + " %"));
    EXPECT_TRUE(figures.contains(QString::number(c.fit.overlapMm2, 'f', 1) + " mm²"));
    const Eigen::AngleAxisd turn(c.fit.scanToDesign.rotation);
    EXPECT_TRUE(figures.contains(QString::number(turn.angle() * 180.0 / M_PI, 'f', 2) + "°"))
        << figures.toStdString();
    EXPECT_EQ(window()->stepList()->state("verify"), StepState::Done);

    // The map on the registered scan, with its legend.
    ASSERT_TRUE(verify()->mapShown());
    ASSERT_EQ(viewport()->preparation(), c.registered.get());
    ASSERT_EQ(viewport()->vertexScalars().size(), c.registered->positions.size());
    // Beyond the 0.02 mm tolerance, material left low on the ramp (blue), cut too deep high.
    for (size_t v = 0; v < c.deviation.deviationMm.size(); v += 1009) {
        const double d = c.deviation.deviationMm[v];
        const double beyond = std::max(0.0, std::abs(d) - 0.02);
        EXPECT_FLOAT_EQ(viewport()->vertexScalars()[v], float(d > 0.0 ? -beyond : beyond));
    }
    EXPECT_TRUE(verify()->legend()->isVisible());
    EXPECT_EQ(verify()->legend()->title(), "Cut tooth");

    // The regions: the bump as material left, the dip as cut too deep, where and how high.
    const BumpAndDip& marks = planned().marks;
    const std::vector<VerifyPanel::Region>& regions = verify()->regions();
    ASSERT_FALSE(regions.empty());
    ASSERT_TRUE(regions.front().residual);
    EXPECT_LE((regions.front().island.centroid - marks.bump).norm(), 0.6);
    EXPECT_NEAR(regions.front().island.maxMm, marks.bumpMm, 0.012);
    const auto dip = std::find_if(regions.begin(), regions.end(),
                                  [](const VerifyPanel::Region& r) { return !r.residual; });
    ASSERT_NE(dip, regions.end());
    EXPECT_LE((dip->island.centroid - marks.dip).norm(), 0.6);
    EXPECT_NEAR(dip->island.maxMm, marks.dipMm, 0.012);
    QTableWidget* table = verify()->regionTable();
    ASSERT_EQ(table->rowCount(), int(regions.size()));
    EXPECT_EQ(table->item(0, 0)->text(), "Material left 1");
    EXPECT_EQ(table->item(0, 1)->text(), QString::number(regions.front().island.maxMm, 'f', 3));
    EXPECT_EQ(table->item(int(dip - regions.begin()), 0)->text(), "Cut too deep 1");

    // The pointer over the bump: its height in the status bar.
    viewport()->setView(ToothView::Labial);
    QTest::qWait(50);
    const QPointF at = viewport()->widgetPosition(marks.bump);
    hover(at.toPoint());
    ASSERT_TRUE(waitUntil(
        [] { return window()->statusBar()->currentMessage().startsWith("Cut tooth:"); }, 3000));
    EXPECT_TRUE(window()->statusBar()->currentMessage().contains("material left"))
        << window()->statusBar()->currentMessage().toStdString();

    // The overlay instead: the design and the scan in one mesh, no map.
    verify()->setOverlayShown(true);
    EXPECT_FALSE(verify()->mapShown());
    EXPECT_EQ(viewport()->preparation()->faceCount(),
              c.design().mesh.faceCount() + c.registered->faceCount());
    EXPECT_TRUE(viewport()->vertexScalars().empty());
    EXPECT_FALSE(verify()->legend()->isVisible());
    verify()->setMapShown(true);

    // The report gets the figures and the map.
    const QString report = QString::fromStdString((planned().dir / "report.html").string());
    ASSERT_TRUE(window()->exportReport(report));
    std::ifstream in(report.toStdString());
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(html.find("<h2 id=\"cut-tooth\">Scan of the cut tooth</h2>"), std::string::npos);
    EXPECT_NE(html.find("alt=\"Scan of the cut tooth against the layer at 0.30 mm"),
              std::string::npos);
    EXPECT_NE(html.find(QString::number(c.fit.rmsMm, 'f', 3).toStdString()), std::string::npos);
    EXPECT_TRUE(verify()->mapShown()) << "the view as it was";
}

// A click on a region's row flies the camera to it: the region ends at the view's centre, in
// a field a few millimetres wide.
TEST_F(VerifyWindowTest, ClickingARegionFliesTheCameraToIt) {
    compared();
    const std::vector<VerifyPanel::Region>& regions = verify()->regions();
    ASSERT_GE(regions.size(), 2u);
    viewport()->setView(ToothView::Labial);
    const double before = viewport()->camera().distance();
    QTableWidget* table = verify()->regionTable();
    for (int row : {0, int(regions.size()) - 1}) {
        SCOPED_TRACE(row);
        table->scrollToItem(table->item(row, 0));
        const QRect cell = table->visualItemRect(table->item(row, 0));
        QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
        EXPECT_TRUE(verify()->flying());
        ASSERT_TRUE(waitUntil([] { return !verify()->flying(); }, 3000));
        const Vec3& centroid = regions[size_t(row)].island.centroid;
        EXPECT_LT((viewport()->camera().target() - centroid).norm(), 1e-6);
        const QPointF shown = viewport()->widgetPosition(centroid);
        EXPECT_LT(std::hypot(shown.x() - viewport()->width() / 2.0,
                             shown.y() - viewport()->height() / 2.0),
                  2.0);
        EXPECT_LT(viewport()->camera().distance(), 0.6 * before) << "closer than the whole tooth";
    }
}

// The other incisor does not fit: refused with the figure that failed, and the comparison, its
// map and the step's state stay as they were.
TEST_F(VerifyWindowTest, AScanOfTheOtherIncisorIsRefusedAndNothingChanges) {
    compared();
    const AfterCutComparison* before = verify()->comparison();
    const TriangleMesh* shown = viewport()->preparation();
    importAndWait(QString::fromStdString(kFdi21 + ".stl"));
    EXPECT_EQ(verify()->comparison(), before);
    EXPECT_EQ(viewport()->preparation(), shown);
    ASSERT_TRUE(verify()->lastRun());
    EXPECT_TRUE(verify()->lastRun()->error);
    const std::string message = verify()->message().toStdString();
    EXPECT_NE(message.find("is refused, so nothing was changed.\n"), std::string::npos) << message;
    EXPECT_NE(message.find("of the cut tooth does not fit the tooth's scan: RMS"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("incisor_cbct_openfulljaw_p26_fdi21.stl"), std::string::npos);
    EXPECT_NE(message.find("(fit: RMS "), std::string::npos) << "the figures: " << message;
    EXPECT_EQ(message.find("[json"), std::string::npos);
    EXPECT_EQ(message.find("The input cannot be used"), std::string::npos) << "refused once";
    EXPECT_FALSE(verify()->findChild<QWidget*>("verifyPairs")->isHidden())
        << "the pairs are offered";
    EXPECT_EQ(window()->stepList()->state("verify"), StepState::Done);
    // The message and the pairs fit the step's column: no scrolling sideways.
    QTest::qWait(100);
    auto* scroll = qobject_cast<QScrollArea*>(verify()->parentWidget()->parentWidget());
    ASSERT_NE(scroll, nullptr);
    EXPECT_FALSE(scroll->horizontalScrollBar()->isVisible());
}

// Three pairs picked on the untouched surface (each 0.1 mm off) start the fit: the same motion
// is recovered from them.
TEST_F(VerifyWindowTest, PickedPairsStartTheFit) {
    compared();
    const AfterCutComparison& c = *verify()->comparison();
    const SegmentedTooth& tooth = *c.request.tooth;
    const std::vector<int> untouched = untouchedFaces(tooth, c.bandMm);
    // Spread out as a dentist picks them: the second farthest from the first, the third
    // farthest from the line through both.
    std::vector<Vec3> points{tooth.mesh.corner(untouched.front(), 0)};
    const auto farthest = [&](const std::function<double(const Vec3&)>& distance) {
        Vec3 best = points.front();
        for (const int f : untouched)
            if (distance(tooth.mesh.corner(f, 0)) > distance(best)) best = tooth.mesh.corner(f, 0);
        return best;
    };
    points.push_back(farthest([&](const Vec3& p) { return (p - points[0]).norm(); }));
    const Vec3 along = (points[1] - points[0]).normalized();
    points.push_back(farthest([&](const Vec3& p) {
        const Vec3 d = p - points[0];
        return (d - d.dot(along) * along).norm();
    }));
    std::vector<PointPair> pairs;
    for (const Vec3& p : points)
        pairs.push_back({p, planned().motion.apply(p + Vec3(0.1, -0.05, 0.05))});
    // The pairs go with the scan imported last.
    if (verify()->lastRun() != verify()->comparison()) importAndWait(planned().afterScan);
    verify()->setPairs(pairs);
    EXPECT_EQ(verify()->findChild<QTableWidget*>("verifyPairTable")->rowCount(), 3);
    auto* fit = verify()->findChild<QPushButton*>("fitFromPairs");
    ASSERT_TRUE(fit->isEnabled());
    QSignalSpy done(verify(), &VerifyPanel::compared);
    fit->click();
    ASSERT_TRUE(waitUntil([] { return !verify()->comparing(); }, 60000));
    ASSERT_TRUE(verify()->lastRun() && !verify()->lastRun()->error)
        << verify()->message().toStdString();
    ASSERT_EQ(verify()->comparison(), verify()->lastRun());
    const AfterCutComparison& fromPairs = *verify()->comparison();
    EXPECT_EQ(fromPairs.request.pairs.size(), 3u);
    EXPECT_EQ(fromPairs.fit.candidatesTried, 1) << "only the pairs' start";
    const RigidTransform truth = planned().motion.inverse();
    EXPECT_LE(angleBetween(fromPairs.fit.scanToDesign.rotation, truth.rotation), 0.1);
    EXPECT_LE((fromPairs.fit.scanToDesign.translation - truth.translation).norm(), 0.02);
    verify()->setPairs({});
}

// The widget pixel where the viewport, showing `shown` through `camera`, sees `p` unoccluded (the
// ray through the pixel meets the mesh within 0.03 mm of p), or none.
std::optional<QPoint> pixelSeeing(const TriangleMesh& shown, const Camera& camera,
                                  ViewportWidget* viewport, const Vec3& p) {
    const double ratio = viewport->devicePixelRatioF();
    const Vec3 projected = camera.project(p);
    const QPoint at = QPointF(projected.x() / ratio, projected.y() / ratio).toPoint();
    if (at.x() < 10 || at.y() < 10 || at.x() > viewport->width() - 10 ||
        at.y() > viewport->height() - 10)
        return std::nullopt;
    const RayHit hit = rayThroughPixel(shown, camera, at.x() * ratio, at.y() * ratio);
    if (!hit.hit || (hit.point - p).norm() > 0.03) return std::nullopt;
    return at;
}

// The dentist chooses to fit from pairs: four pairs clicked on the viewport, each point on the
// tooth's scan (labial view) and the same point on the cut tooth's scan (shown beside the
// tooth, the view turned as the scanner turned it). The clicks give the points under them, and
// the fit from them recovers the known motion.
TEST_F(VerifyWindowTest, PairsClickedOnBothScansStartTheFit) {
    compared();
    const AfterCutComparison c = *verify()->comparison();
    ASSERT_TRUE(button("showPointPairs")->isEnabled());
    QTest::mouseClick(button("showPointPairs"), Qt::LeftButton);
    ASSERT_FALSE(verify()->findChild<QWidget*>("verifyPairs")->isHidden());
    verify()->setPairs({});

    // The tooth's view: what the window shows once the panel gives the viewport back.
    QTest::mouseClick(button("pickPairOnTooth"), Qt::LeftButton);
    viewport()->setView(ToothView::Labial);
    QTest::qWait(50);
    const ViewportWidget::ViewState toothView = viewport()->viewState();
    const TriangleMesh toothShown =
        viewport()->preparation() ? *viewport()->preparation() : *viewport()->mesh();
    // The cut tooth's view, computed before it is shown: its scan moved beside the tooth
    // (centroid on centroid, as the panel draws it), the camera turned by the scanner's turn.
    const TriangleMesh& after = c.after->mesh;
    const auto centroid = [](const TriangleMesh& m) {
        Vec3 sum = Vec3::Zero();
        for (const Vec3& p : m.positions) sum += p;
        return Vec3(sum / double(m.positions.size()));
    };
    const Vec3 offset = centroid(*viewport()->mesh()) - centroid(after);
    TriangleMesh cutShown = after;
    for (Vec3& p : cutShown.positions) p += offset;
    const RigidTransform& motion = planned().motion;  // design → after-scan
    ViewportWidget::ViewState cutView = toothView;
    cutView.camera.setOrientation(motion.rotation * toothView.camera.backward(),
                                  motion.rotation * toothView.camera.up());
    cutView.camera.fit(cutShown.positions);
    cutView.navigated = true;

    // Four points of the untouched surface seen in both views, spread out.
    const std::vector<int> untouched = untouchedFaces(*c.request.tooth, c.bandMm);
    const TriangleMesh& tooth = c.request.tooth->mesh;
    std::vector<Vec3> seen;
    for (size_t k = 0; k < untouched.size(); k += 31) {
        const int f = untouched[k];
        const Vec3 p = (tooth.corner(f, 0) + tooth.corner(f, 1) + tooth.corner(f, 2)) / 3.0;
        if (pixelSeeing(toothShown, toothView.camera, viewport(), p) &&
            pixelSeeing(cutShown, cutView.camera, viewport(), motion.apply(p) + offset))
            seen.push_back(p);
    }
    ASSERT_GE(seen.size(), 4u);
    std::vector<Vec3> chosen{seen.front()};
    while (chosen.size() < 4) {
        const auto spread = [&](const Vec3& p) {
            double d = INFINITY;
            for (const Vec3& q : chosen) d = std::min(d, (p - q).norm());
            return d;
        };
        chosen.push_back(
            *std::max_element(seen.begin(), seen.end(),
                              [&](const Vec3& a, const Vec3& b) { return spread(a) < spread(b); }));
    }

    for (size_t k = 0; k < chosen.size(); ++k) {
        SCOPED_TRACE(k + 1);
        const Vec3& p = chosen[k];
        if (k > 0) QTest::mouseClick(button("pickPairOnTooth"), Qt::LeftButton);
        viewport()->setViewState(toothView);
        QTest::qWait(30);
        const std::optional<QPoint> onTooth =
            pixelSeeing(toothShown, toothView.camera, viewport(), p);
        ASSERT_TRUE(onTooth);
        QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, *onTooth);
        ASSERT_EQ(verify()->pairs().size(), k + 1) << verify()->message().toStdString();
        EXPECT_LT((verify()->pairs()[k].model - p).norm(), 0.1);

        QTest::mouseClick(button("pickPairOnCutScan"), Qt::LeftButton);
        ASSERT_TRUE(viewport()->preparation());
        ASSERT_EQ(viewport()->preparation()->positions.size(), after.positions.size());
        EXPECT_LT((viewport()->preparation()->positions[0] - after.positions[0] - offset).norm(),
                  1e-9)
            << "the cut tooth's scan beside the tooth";
        viewport()->setViewState(cutView);
        QTest::qWait(30);
        const Vec3 q = motion.apply(p) + offset;
        const std::optional<QPoint> onCut = pixelSeeing(cutShown, cutView.camera, viewport(), q);
        ASSERT_TRUE(onCut);
        QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, *onCut);
        ASSERT_EQ(verify()->pairs().size(), k + 1);
        // The cut tooth's point in its own frame, where the scanner put p.
        EXPECT_LT((verify()->pairs()[k].robot - motion.apply(p)).norm(), 0.1);
        std::printf("pair %zu clicked %.3f mm and %.3f mm from its points\n", k + 1,
                    (verify()->pairs()[k].model - p).norm(),
                    (verify()->pairs()[k].robot - motion.apply(p)).norm());
    }
    EXPECT_EQ(verify()->findChild<QTableWidget*>("verifyPairTable")->rowCount(), 4);
    ASSERT_TRUE(button("fitFromPairs")->isEnabled());
    QTest::mouseClick(button("fitFromPairs"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([] { return !verify()->comparing(); }, 60000));
    ASSERT_TRUE(verify()->comparison() && verify()->comparison() == verify()->lastRun())
        << verify()->message().toStdString();
    const AfterCutComparison& fromPairs = *verify()->comparison();
    EXPECT_EQ(fromPairs.request.pairs.size(), 4u);
    EXPECT_EQ(fromPairs.fit.candidatesTried, 1) << "only the pairs' start";
    const RigidTransform truth = motion.inverse();
    EXPECT_LE(angleBetween(fromPairs.fit.scanToDesign.rotation, truth.rotation), 0.1);
    EXPECT_LE((fromPairs.fit.scanToDesign.translation - truth.translation).norm(), 0.02);
    // The pairs' own fit (their Kabsch start) is already close: the clicks were where meant.
    const RigidTransform start = startFromPairs(fromPairs.request.pairs).inverse();
    EXPECT_LE(angleBetween(start.rotation, motion.rotation), 1.0);
    verify()->setPairs({});
}

// Plan touch-up: a path over the bump only; the Robot step checks it with the plan's layer and
// sends it on the simulated robot as one more layer.
TEST_F(VerifyWindowTest, ThePlannedTouchUpIsSentByTheRobotStep) {
    compared();
    QSignalSpy changed(verify(), &VerifyPanel::touchUpChanged);
    QTest::mouseClick(verify()->touchUpButton(), Qt::LeftButton);
    ASSERT_TRUE(changed.wait(30000));
    ASSERT_TRUE(verify()->touchUp()) << verify()->touchUpText().toStdString();
    const LayerPath& touchUp = *verify()->touchUp();
    const BumpAndDip& marks = planned().marks;
    // Every cutting ball centre stands over the bump (within its radius along the floor, the
    // centre a ball radius above it) and far from the dip.
    const double R = window()->planPanel()->currentPlan()->settings.plan.bur.radius();
    for (const PathPass& pass : touchUp.passes)
        for (const Vec3& p : pass.points) {
            if (pass.kind != PassKind::Axial && pass.kind != PassKind::Margin) continue;
            EXPECT_LE((p - marks.bump).norm(), std::hypot(marks.bumpRadiusMm, R) + 0.05);
            EXPECT_GE((p - marks.dip).norm(), 2.5);
        }
    EXPECT_TRUE(verify()->touchUpText().startsWith("Touch-up planned:"));
    EXPECT_EQ(robot()->touchUp(), verify()->touchUp());

    robot()->choosePort(QObject::tr("Simulated robot"));
    robot()->setSimulationSpeed(500);
    ASSERT_TRUE(robot()->connectRobot()) << robot()->message().toStdString();
    robot()->setPairs(readCalibration(kFdi11 + ".calibration.json").pairs);
    ASSERT_TRUE(robot()->calibrate()) << robot()->message().toStdString();
    ASSERT_TRUE(robot()->checkPath());
    ASSERT_TRUE(waitUntil([] { return !robot()->busy(); }, 60000));
    ASSERT_TRUE(robot()->jobReady()) << robot()->message().toStdString();
    const robot::CheckedJob& job = robot()->session().job();
    ASSERT_EQ(job.layers.size(), 2u) << "the plan's layer and the touch-up";
    EXPECT_EQ(int(job.layers[1].moves.size()), pointCount(touchUp));
    auto* list = robot()->findChild<QListWidget*>("sendLayers");
    ASSERT_EQ(list->count(), 2);
    EXPECT_TRUE(list->item(1)->text().startsWith("Touch-up at 0.30 mm"))
        << list->item(1)->text().toStdString();
    robot()->setLayersToSend({1});
    QSignalSpy ended(robot(), &RobotPanel::layerRunEnded);
    ASSERT_TRUE(robot()->sendLayers()) << robot()->message().toStdString();
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_TRUE(robot()->lastReport());
    EXPECT_EQ(robot()->lastReport()->reason, robot::StopReason::Completed)
        << robot()->lastReport()->message;
    EXPECT_EQ(robot()->pointsExecuted(), size_t(pointCount(touchUp)));
    robot()->emergencyStop();
}

// The project keeps the comparison: saved and reopened, the plan is made again and the scan
// measured again from its file with the saved fit, identical to what was saved. Reopened with the
// file gone, the saved figures stay, marked as the saved record's, and are saved again as they
// were.
TEST_F(VerifyWindowTest, AProjectKeepsTheComparisonAndReopensItEqual) {
    compared();
    const std::optional<AfterCutRecord> saved = verify()->record();
    ASSERT_TRUE(saved);
    const QString figures = verify()->figuresText();
    const QString project = QString::fromStdString((planned().dir / "case.vprep").string());
    ASSERT_TRUE(window()->saveProject(project));

    ASSERT_TRUE(window()->openProject(project));
    // Until the plan made again is the one on screen and the scan was measured again from it.
    ASSERT_TRUE(waitUntil(
        [] { return settled() && verify()->message().startsWith("Reopened with the project"); },
        120000))
        << verify()->message().toStdString();
    EXPECT_NE(verify()->message().indexOf("identical to the saved comparison"), -1)
        << verify()->message().toStdString();
    const AfterCutComparison& reopened = *verify()->comparison();
    EXPECT_EQ(reopened.request.savedFit.has_value(), true);
    EXPECT_LE(reopened.savedFitMovedMm, kSavedFitKeptMm);
    EXPECT_EQ(recordDifference(*saved, *verify()->record()), "");
    EXPECT_EQ(verify()->figuresText(), figures) << "the same figures shown";
    EXPECT_TRUE(verify()->mapShown());
    EXPECT_EQ(viewport()->preparation(), reopened.registered.get());
    EXPECT_EQ(window()->stepList()->state("verify"), StepState::Done);

    // The file gone: the saved record, said so, kept as it was.
    const std::string file = planned().afterScan.toStdString();
    std::filesystem::rename(file, file + ".away");
    ASSERT_TRUE(window()->openProject(project));
    ASSERT_TRUE(waitUntil(
        [] { return settled() && verify()->message().contains("is shown as it was saved"); },
        120000))
        << verify()->message().toStdString();
    std::filesystem::rename(file + ".away", file);
    EXPECT_FALSE(verify()->comparison());
    ASSERT_TRUE(verify()->savedRecord());
    EXPECT_NE(verify()->message().indexOf("is missing"), -1) << verify()->message().toStdString();
    EXPECT_TRUE(verify()->figuresText().startsWith("<b>From the project's saved comparison</b>"))
        << verify()->figuresText().toStdString();
    EXPECT_NE(verify()->figuresText().indexOf(QString::number(saved->residual.maxMm, 'f', 3)), -1);
    EXPECT_EQ(int(verify()->regions().size()),
              int(saved->residualIslands.size() + saved->overcutIslands.size()));
    EXPECT_FALSE(verify()->mapShown() && viewport()->vertexScalars().size() > 0);
    EXPECT_EQ(window()->stepList()->state("verify"), StepState::NeedsAttention);
    ASSERT_TRUE(verify()->record());
    EXPECT_EQ(recordDifference(*saved, *verify()->record()), "");
    // Saved again, the record is the same; the report says where its figures come from.
    const QString again = QString::fromStdString((planned().dir / "case_again.vprep").string());
    ASSERT_TRUE(window()->saveProject(again));
    const DesignProject back = readProject(again.toStdString());
    ASSERT_TRUE(back.afterCut);
    EXPECT_EQ(recordDifference(*saved, *back.afterCut), "");
    const QString report = QString::fromStdString((planned().dir / "saved_record.html").string());
    ASSERT_TRUE(window()->exportReport(report));
    std::ifstream in(report.toStdString());
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(html.find("From the project's saved comparison, not measured again: its file"),
              std::string::npos);
}

// With the plan's cut simulated (the Check step), the Verify step shows the prediction at the
// same places beside the measurement: the figures in two columns, per region the prediction at
// the place of its largest deviation, both under the pointer, and so does the report. Before,
// it says there is none and how to get one.
TEST_F(VerifyWindowTest, ThePredictionStandsBesideTheMeasurement) {
    compared();
    ASSERT_FALSE(window()->simulatedCutPanel()->result());
    EXPECT_FALSE(verify()->prediction());
    EXPECT_NE(verify()->figuresText().indexOf("Press Simulate the cut in the Check step"), -1)
        << verify()->figuresText().toStdString();
    EXPECT_EQ(verify()->figuresText().indexOf("Predicted</th>"), -1);
    EXPECT_TRUE(verify()->regionTable()->isColumnHidden(2));

    SimulatedCutPanel* simulation = window()->simulatedCutPanel();
    simulation->setResolutionMm(0.05);
    ASSERT_TRUE(simulation->simulate()) << simulation->message().toStdString();
    ASSERT_TRUE(waitUntil([simulation] { return !simulation->simulating(); }, 120000));
    ASSERT_TRUE(simulation->result()) << simulation->message().toStdString();
    const ScanPrediction* p = verify()->prediction();
    ASSERT_TRUE(p);
    const AfterCutComparison& c = *verify()->comparison();
    ASSERT_EQ(p->deviationMm.size(), c.deviation.deviationMm.size());
    // The figures: measured | predicted, the predicted the simulation's map at these places.
    const QString figures = verify()->figuresText();
    const auto cell = [](double mm) {
        return "<td align=right>" + QString::number(mm, 'f', 3) + " mm</td>";
    };
    EXPECT_NE(figures.indexOf("<th align=right>Measured</th><th align=right>Predicted</th>"), -1)
        << figures.toStdString();
    EXPECT_NE(figures.indexOf("<td>&nbsp;&nbsp;max</td>" + cell(c.deviation.residual.maxMm) +
                              cell(p->residual.maxMm)),
              -1)
        << figures.toStdString();
    EXPECT_NE(figures.indexOf("<td>&nbsp;&nbsp;max</td>" + cell(c.deviation.overcut.maxMm) +
                              cell(p->overcut.maxMm)),
              -1)
        << figures.toStdString();
    // The design itself was cut, with the bump and the dip: the simulation predicts neither.
    const BumpAndDip& marks = planned().marks;
    ASSERT_FALSE(verify()->regions().empty());
    const VerifyPanel::Region& bump = verify()->regions().front();
    ASSERT_TRUE(bump.residual && bump.predictedMm);
    EXPECT_NEAR(bump.island.maxMm - *bump.predictedMm, marks.bumpMm, 0.015);
    QTableWidget* table = verify()->regionTable();
    EXPECT_FALSE(table->isColumnHidden(2));
    EXPECT_EQ(table->horizontalHeaderItem(2)->text(), "Predicted");
    EXPECT_EQ(table->item(0, 2)->text(), QString::number(*bump.predictedMm, 'f', 3));
    // Under the pointer, over the bump: both (the cut tooth's map on the viewport again, which
    // the simulated cut's map may have taken).
    verify()->setMapShown(false);
    verify()->setMapShown(true);
    ASSERT_EQ(viewport()->preparation(), c.registered.get());
    viewport()->setView(ToothView::Labial);
    QTest::qWait(50);
    window()->statusBar()->clearMessage();
    hover(viewport()->widgetPosition(marks.bump).toPoint());
    ASSERT_TRUE(waitUntil(
        [] { return window()->statusBar()->currentMessage().contains("; predicted: "); }, 3000))
        << window()->statusBar()->currentMessage().toStdString();
    EXPECT_TRUE(window()->statusBar()->currentMessage().contains(
        "mm of material left above the design; predicted: "))
        << window()->statusBar()->currentMessage().toStdString();
    // The report's section: the two columns and the regions with the prediction there.
    const QString report = QString::fromStdString((planned().dir / "predicted.html").string());
    ASSERT_TRUE(window()->exportReport(report));
    std::ifstream in(report.toStdString());
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t section = html.find("Measured against the simulated cut");
    ASSERT_NE(section, std::string::npos);
    const std::string columns = html.substr(section, html.find("</table>", section) - section);
    for (const double mm : {c.deviation.residual.maxMm, p->residual.maxMm,
                            c.deviation.overcut.maxMm, p->overcut.maxMm})
        EXPECT_NE(columns.find(">" + QString::number(mm, 'f', 3).toStdString()), std::string::npos)
            << mm;
    EXPECT_NE(html.find("Predicted there (mm)"), std::string::npos);
}

}  // namespace vp::test
