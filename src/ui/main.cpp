// veneerprep: the VeneerPrep window.
//   veneerprep [FILE] [--tooth FDI] [--view VIEW] [--depth MM] [--step STEP] [--plan]
//              [--after-scan MESH] [--simulate] [--screenshot OUT.png [--size WxH]]
//              [--measure-distance X1,Y1,Z1,X2,Y2,Z2] [--crown-only] [--section PLANE[,MM]]
// Opens FILE, a scan (or the bundled incisor scan) with the example margin beside it
// (FILE.margin.csv) or a project (.vprep); --depth shows the preparation at MM instead of the
// scan; --after-scan plans the design and compares MESH, a scan of the cut tooth, with it in the
// Verify step. The tooth comes from the project or the scan's file name (design/tooth_number.h);
// where the name does not give it, --tooth answers the question the window would ask, and without a
// window (--screenshot) it must. A --tooth the file contradicts is refused. Interactively it keeps
// the recent files and autosaves in the user's settings and application data, and first offers to
// restore an autosave the last run left. --plan plans the bur path of the layers on opening, as
// the Plan step's button does; --simulate plans them and simulates their cut (the Check step's
// Simulate the cut), whose prediction the Verify step shows beside --after-scan's measurement.
// With --screenshot it waits until the window has drawn the scan
// (and the plan asked for has been made), saves the window as a PNG and exits (1 on any error,
// a failed plan included, which goes to stderr); it then touches no settings or autosave. The
// Measure step's tools can be set up from the command line (a distance, the crown alone, a
// section), for its pictures.

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QImage>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTimer>
#include <functional>
#include <iostream>
#include <optional>

#include "depth_panel.h"
#include "design/tooth_number.h"
#include "guidance_panel.h"
#include "main_window.h"
#include "measure_tools.h"
#include "mesh/errors.h"
#include "plan_panel.h"
#include "render/tooth_views.h"
#include "simulated_cut_panel.h"
#include "user_messages.h"
#include "verify_panel.h"
#include "viewport_widget.h"

namespace {

// The bundled incisor scan: in the source tree's data/ when run from a build, else in the
// installed package's data folder beside the executable's prefix (bin/../share/veneerprep/data).
QString bundledScan() {
    const QString built = QString::fromUtf8(VP_DATA_DIR "/" VP_BUNDLED_SCAN_NAME);
    if (QFileInfo::exists(built)) return built;
    return QCoreApplication::applicationDirPath() +
           QString::fromUtf8("/../share/veneerprep/data/" VP_BUNDLED_SCAN_NAME);
}

int fail(const QString& message) {
    std::cerr << "veneerprep: " << message.toStdString() << "\n";
    return 1;
}

// Set while --after-scan's plan and comparison are on their way: the screenshot waits for them.
bool awaitingComparison = false;

// Whether the window still works out something it will show: the check step's guidance, a plan,
// its simulated cut or the comparison of --after-scan.
bool stillWorking(vp::MainWindow& window) {
    return window.guidancePanel()->busy() || window.planPanel()->planning() ||
           window.simulatedCutPanel()->simulating() || awaitingComparison;
}

// Runs `grab` once the check step's guidance has been worked out and the plan asked for made (at
// once when idle), after the viewport has drawn what they left.
void grabWhenGuided(vp::MainWindow& window, std::function<void()> grab) {
    if (!stillWorking(window)) {
        QTimer::singleShot(0, &window, std::move(grab));
        return;
    }
    QTimer::singleShot(100, &window, [&window, grab = std::move(grab)]() mutable {
        if (!stillWorking(window)) window.viewport()->repaint();
        grabWhenGuided(window, std::move(grab));
    });
}

// The window above its status bar (whose timings change from run to run).
QImage windowAboveStatusBar(vp::MainWindow& window) {
    const QImage image = window.grab().toImage();
    return image.copy(0, 0, image.width(), window.statusBar()->geometry().top());
}

// Runs `save` with the window's picture once two pictures 100 ms apart agree: a label whose text
// just changed re-wraps and the panels re-lay themselves out over a few turns of the event loop,
// the later ones on a busy machine, and a picture taken in between shows a layout no user sees
// for long. Gives up waiting after 5 s and saves what there is.
void saveWhenSettled(vp::MainWindow& window, std::function<void(const QImage&)> save,
                     QImage previous = QImage(), int triesLeft = 50) {
    QTimer::singleShot(100, &window,
                       [&window, save = std::move(save), previous, triesLeft]() mutable {
                           const QImage now = windowAboveStatusBar(window);
                           if (now == previous || triesLeft == 0) {
                               save(window.grab().toImage());
                               return;
                           }
                           saveWhenSettled(window, std::move(save), now, triesLeft - 1);
                       });
}

// Saves the window once the viewport has drawn, then quits with 0 (or 1 if saving failed).
void screenshotWhenDrawn(vp::MainWindow& window, const QString& out) {
    auto* done = new bool(false);
    QObject::connect(
        window.viewport(), &vp::ViewportWidget::frameDrawn, &window, [&window, out, done] {
            if (*done) return;
            *done = true;
            grabWhenGuided(window, [&window, out] {
                saveWhenSettled(window, [out](const QImage& image) {
                    QSaveFile file(out);
                    const bool ok = file.open(QIODevice::WriteOnly) && image.save(&file, "PNG") &&
                                    file.commit();
                    if (!ok) fail(QObject::tr("cannot write %1: %2").arg(out, file.errorString()));
                    QApplication::exit(ok ? 0 : 1);
                });
            });
        });
    QObject::connect(&window, &vp::MainWindow::errorReported, &window,
                     [] { QApplication::exit(1); });
    QTimer::singleShot(60000, &window, [] {
        // The plan and comparison of --after-scan end on their own, with a result or a message.
        if (awaitingComparison) return;
        fail(QObject::tr("the viewport did not draw within 60 s"));
        QApplication::exit(1);
    });
}

// The Measure step's tools asked for on the command line (shown in the Measure step); an error
// message on a malformed value, empty when all were applied.
QString applyMeasureOptions(vp::MainWindow& window, const QString& distance, bool crownOnly,
                            const QString& section) {
    vp::MeasureTools* tools = window.measureTools();
    if (!section.isEmpty()) {
        const QStringList parts = section.split(',');
        const QStringList kinds{"labial-palatal", "mesial-distal", "across"};
        bool offsetOk = true;
        const double offsetMm = parts.size() == 2 ? parts[1].toDouble(&offsetOk) : 0.0;
        const int kind = kinds.indexOf(parts[0]);
        if (kind < 0 || parts.size() > 2 || !offsetOk)
            return QObject::tr(
                "--section expects labial-palatal, mesial-distal or across, optionally followed "
                "by ,MM");
        tools->setSection(static_cast<vp::MeasureTools::Section>(kind + 1), offsetMm);
    }
    if (crownOnly) tools->setCrownOnly(true);
    if (!distance.isEmpty()) {
        const QStringList values = distance.split(',');
        double v[6] = {};
        bool ok = values.size() == 6;
        for (int k = 0; ok && k < 6; ++k) v[k] = values[k].toDouble(&ok);
        if (!ok)
            return QObject::tr("--measure-distance expects six numbers x1,y1,z1,x2,y2,z2 (mm)");
        if (!tools->measureDistance({v[0], v[1], v[2]}, {v[3], v[4], v[5]}))
            return QObject::tr("--measure-distance: %1").arg(tools->message());
    }
    return QString();
}

// --after-scan: plans the design (the Plan step's Plan), then compares the scan of the cut tooth
// with it in the Verify step; a plan that fails ends a screenshot run with its message.
void compareAfterScan(vp::MainWindow& window, const QString& path, bool headless) {
    awaitingComparison = true;
    auto* connection = new QMetaObject::Connection;
    *connection = QObject::connect(
        window.planPanel(), &vp::PlanPanel::planned, &window,
        [&window, path, headless, connection] {
            QObject::disconnect(*connection);
            delete connection;
            if (!window.planPanel()->currentPlan() || !window.verifyPanel()->importScan(path)) {
                awaitingComparison = false;
                fail(QObject::tr("--after-scan: %1")
                         .arg(window.planPanel()->currentPlan() ? window.verifyPanel()->message()
                                                                : window.planPanel()->message()));
                if (headless) QApplication::exit(1);
                return;
            }
            QObject::connect(window.verifyPanel(), &vp::VerifyPanel::compared, &window,
                             [] { awaitingComparison = false; });
        });
    window.planPanel()->planButton()->click();
}

// --simulate: once the plan is made (by --plan, --after-scan or here), its cut is simulated.
void simulateOncePlanned(vp::MainWindow& window) {
    auto* connection = new QMetaObject::Connection;
    *connection = QObject::connect(window.planPanel(), &vp::PlanPanel::planned, &window,
                                   [&window, connection] {
                                       QObject::disconnect(*connection);
                                       delete connection;
                                       if (window.planPanel()->currentPlan())
                                           window.simulatedCutPanel()->simulate();
                                   });
    if (!window.planPanel()->planning()) window.planPanel()->planButton()->click();
}

}  // namespace

int main(int argc, char** argv) {
    // The renderer needs an OpenGL 3.3 core context; it does its own multisampling.
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication app(argc, argv);
    QApplication::setApplicationName("VeneerPrep");

    QCommandLineParser parser;
    parser.setApplicationDescription("Design a veneer preparation on a scan of an incisor.");
    parser.addHelpOption();
    parser.addPositionalArgument(
        "file", "Scan (STL, PLY, OBJ) or project (.vprep) to open; default: bundled incisor");
    const QCommandLineOption tooth(
        "tooth", "FDI number of the tooth (11-48), for a scan whose file name does not give it.",
        "fdi");
    const QCommandLineOption view("view", "labial, incisal, mesial or distal.", "view", "labial");
    const QCommandLineOption screenshot("screenshot", "Save the window as PNG and exit.", "png");
    const QCommandLineOption size("size", "Window size for --screenshot (WxH).", "size",
                                  "1280x800");
    const QCommandLineOption depth("depth", "Show the preparation at this depth (0.10-1.50 mm).",
                                   "mm");
    const QCommandLineOption step("step",
                                  "The step shown: import, margin, depth, check, plan, robot, "
                                  "verify, measure, rendering (default: the first that needs "
                                  "work).",
                                  "step");
    const QCommandLineOption distance(
        "measure-distance",
        "Measure the distance between two points (x1,y1,z1,x2,y2,z2 in mm, moved onto the "
        "surface shown) in the Measure step.",
        "points");
    const QCommandLineOption crownOnly("crown-only", "Hide the root (the Measure step's clip).");
    const QCommandLineOption section(
        "section",
        "The Measure step's section: labial-palatal, mesial-distal or across, optionally "
        "followed by ,MM (moved along its normal).",
        "plane");
    const QCommandLineOption afterScan(
        "after-scan",
        "Plan the design and compare this scan of the cut tooth (STL, PLY, OBJ) with it in the "
        "Verify step.",
        "mesh");
    const QCommandLineOption planFirst(
        "plan", "Plan the bur path of the layers on opening (as the Plan step's Plan button).");
    const QCommandLineOption simulateCut(
        "simulate",
        "Plan the bur path and simulate its cut (the Check step's Simulate the cut): the Verify "
        "step shows its prediction beside --after-scan's measurement.");
    parser.addOptions({tooth, view, depth, step, planFirst, afterScan, simulateCut, screenshot,
                       size, distance, crownOnly, section});
    parser.process(app);

    const QStringList files = parser.positionalArguments();
    const QString path = files.isEmpty() ? bundledScan() : files.front();
    vp::ToothView startView;
    try {
        startView = vp::parseToothView(parser.value(view).toStdString());
    } catch (const std::exception& e) {
        return fail(vp::userMessage(e));
    }
    std::optional<int> fdi;
    if (parser.isSet(tooth)) {
        bool toothOk = false;
        fdi = parser.value(tooth).toInt(&toothOk);
        if (!toothOk || !vp::isPermanentFdiTooth(*fdi))
            return fail(
                QObject::tr("--tooth expects the FDI number of a permanent tooth "
                            "(11-18, 21-28, 31-38, 41-48), such as 21"));
    }

    vp::MainWindow window;
    const bool headless = parser.isSet(screenshot);
    if (headless) {
        const QStringList wh = parser.value(size).split('x');
        if (wh.size() != 2 || wh[0].toInt() < 320 || wh[1].toInt() < 240)
            return fail(QObject::tr("--size expects WxH, at least 320x240"));
        window.resize(wh[0].toInt(), wh[1].toInt());
        screenshotWhenDrawn(window, parser.value(screenshot));
        // Nobody to ask: the file name or --tooth must say which tooth it is.
        window.setToothQuestion([](const QString& fileName, const QString& why) {
            fail(QObject::tr("the file name %1 does not say which tooth the scan shows%2; give "
                             "it with --tooth FDI")
                     .arg(fileName, why.isEmpty() ? QString() : QObject::tr(" (%1)").arg(why)));
            return std::optional<int>();
        });
    }
    // Before the window shows, errors go to stderr; a failed start exits in screenshot mode.
    bool restored = false;
    if (!headless) {
        window.setSettingsFile(
            QSettings(QSettings::IniFormat, QSettings::UserScope, "VeneerPrep", "veneerprep")
                .fileName());
        window.setAutosaveDirectory(
            QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave");
        restored = window.offerAutosaveRestore([](const QString&, const QDateTime& written) {
            return QMessageBox::question(
                       nullptr, QObject::tr("VeneerPrep"),
                       QObject::tr("The last session left unsaved work (autosaved %1).\n"
                                   "Restore it?")
                           .arg(QLocale().toString(written, QLocale::ShortFormat))) ==
                   QMessageBox::Yes;
        });
    }
    const bool project = QFileInfo(path).suffix().toLower() == "vprep";
    if (!restored && !(project ? window.openProject(path, fdi) : window.openFile(path, fdi)) &&
        headless)
        return 1;
    window.viewport()->setView(startView);
    if (parser.isSet(depth)) {
        bool depthOk = false;
        const double mm = parser.value(depth).toDouble(&depthOk);
        if (!depthOk || mm < 0.1 || mm > 1.5)
            return fail(QObject::tr("--depth expects a depth from 0.10 to 1.50 mm"));
        window.depthPanel()->setDepthMm(mm);
        window.depthPanel()->setShowPreparation(true);
        // The depth asked for on the command line is the design as opened, not an edit.
        window.editHistory()->setClean();
    }
    if (parser.isSet(step) && !window.showStep(parser.value(step)))
        return fail(
            QObject::tr("--step expects import, margin, depth, check, plan, robot, verify, measure "
                        "or rendering"));
    if (const QString error = applyMeasureOptions(
            window, parser.isSet(distance) ? parser.value(distance) : QString(),
            parser.isSet(crownOnly), parser.isSet(section) ? parser.value(section) : QString());
        !error.isEmpty())
        return fail(error);
    if (parser.isSet(planFirst)) {
        vp::PlanPanel* plan = window.planPanel();
        plan->planButton()->click();
        if (!plan->planning() && headless)
            return fail(QObject::tr("--plan: %1").arg(plan->message()));
        if (headless)
            QObject::connect(plan, &vp::PlanPanel::planned, &window, [plan] {
                if (plan->currentPlan()) return;
                fail(QObject::tr("--plan: %1").arg(plan->message()));
                QApplication::exit(1);
            });
    }
    // Before the window shows: its first frame must find the comparison on its way.
    if (parser.isSet(afterScan)) compareAfterScan(window, parser.value(afterScan), headless);
    if (parser.isSet(simulateCut)) simulateOncePlanned(window);
    window.show();
    return app.exec();
}
