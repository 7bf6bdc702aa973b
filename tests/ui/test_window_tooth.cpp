// The tooth number in the window, under an X server (xvfb-run): read from the bundled scans'
// file names (and the Mesial view then looks from the side of the neighbouring central
// incisor, the real one of the same patient), asked on import through the dialog when the
// name says nothing, given beforehand as veneerprep --tooth does, refused when contradicted,
// and carried into the report and the project; a freshly opened scan is not modified. Without
// a display every test is skipped.

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QLabel>
#include <QPushButton>
#include <QStatusBar>
#include <QTimer>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/tooth_design.h"
#include "mesh/mesh_io.h"
#include "render/tooth_views.h"
#include "ui/import_panel.h"
#include "ui/main_window.h"
#include "ui/tooth_question.h"
#include "ui/viewport_widget.h"
#include "window_fixture.h"

namespace vp::test {

namespace fs = std::filesystem;

namespace {

const std::string kScan21 = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi21";
const std::string kScan11 = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11";

Vec3 centroid(const TriangleMesh& mesh) {
    Vec3 sum = Vec3::Zero();
    for (const Vec3& p : mesh.positions) sum += p;
    return sum / mesh.vertexCount();
}

std::string fileText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

class ToothTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { windowApplication(); }

    void SetUp() override {
        if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
        dir_ = freshTestDirectory("vp_tooth_");
        window_ = std::make_unique<MainWindow>();
        window_->resize(1000, 700);
        // Counts the questions; a test that expects one answers it.
        window_->setToothQuestion([this](const QString& fileName, const QString& why) {
            asked_.push_back({fileName, why});
            return answer_;
        });
    }

    void TearDown() override {
        window_.reset();
        fs::remove_all(dir_);
    }

    // A copy of a bundled scan (and its example margin) under another name.
    QString copyOf(const std::string& scan, const std::string& name) const {
        fs::copy_file(scan + ".stl", dir_ / (name + ".stl"));
        fs::copy_file(scan + ".margin.csv", dir_ / (name + ".margin.csv"));
        return QString::fromStdString((dir_ / (name + ".stl")).string());
    }

    int tooth() const { return window_->currentProject()->fdiTooth; }
    QComboBox* toothBox() const {
        for (QComboBox* box : window_->findChildren<QComboBox*>())
            if (box->toolTip().contains("mesial view")) return box;
        return nullptr;
    }

    // The camera's eye direction in the Mesial view.
    Vec3 mesialEye() {
        window_->viewport()->setView(ToothView::Mesial);
        return window_->viewport()->camera().backward();
    }

    fs::path dir_;
    std::unique_ptr<MainWindow> window_;
    std::vector<std::pair<QString, QString>> asked_;
    std::optional<int> answer_;
};

TEST_F(ToothTest, BundledScansNameTheirToothAndTheMesialViewFacesTheNeighbour) {
    const TriangleMesh left = readMesh(kScan21 + ".stl"), right = readMesh(kScan11 + ".stl");
    // The two central incisors of one patient, in one CBCT frame: the mesial side of each faces
    // the other (the midline lies between them).
    const Vec3 towards11 = (centroid(right) - centroid(left)).normalized();

    ASSERT_TRUE(window_->openFile(QString::fromStdString(kScan21 + ".stl")));
    EXPECT_TRUE(asked_.empty()) << "the name says fdi21: nothing to ask";
    EXPECT_EQ(tooth(), 21);
    ASSERT_NE(toothBox(), nullptr);
    EXPECT_EQ(toothBox()->currentText(), "21");
    EXPECT_EQ(window_->importPanel()->toothText(),
              "Tooth 21, upper left central incisor, from the file name (fdi21).");
    const Vec3 eye21 = mesialEye();
    std::printf("[tooth] fdi21 mesial eye . direction to fdi11 = %.3f\n", eye21.dot(towards11));
    EXPECT_GT(eye21.dot(towards11), 0.8) << "the Mesial view must look from the fdi11 side";
    window_->viewport()->setView(ToothView::Distal);
    EXPECT_LT(window_->viewport()->camera().backward().dot(towards11), -0.8);

    ASSERT_TRUE(window_->openFile(QString::fromStdString(kScan11 + ".stl")));
    EXPECT_EQ(tooth(), 11);
    EXPECT_EQ(toothBox()->currentText(), "11");
    const Vec3 eye11 = mesialEye();
    std::printf("[tooth] fdi11 mesial eye . direction to fdi21 = %.3f\n", -eye11.dot(towards11));
    EXPECT_GT(-eye11.dot(towards11), 0.8) << "the Mesial view must look from the fdi21 side";
    EXPECT_TRUE(asked_.empty());
}

TEST_F(ToothTest, AFreshlyOpenedScanWithItsExampleMarginIsNotModified) {
    ASSERT_TRUE(showAndWaitForFrame(*window_, window_->size()));
    ASSERT_TRUE(window_->openFile(QString::fromStdString(kScan21 + ".stl")));
    ASSERT_TRUE(window_->design()->hasMargin());
    EXPECT_FALSE(window_->isWindowModified());
    EXPECT_TRUE(window_->editHistory()->isClean());
    EXPECT_TRUE(window_->windowTitle().startsWith("incisor_cbct_openfulljaw_p26_fdi21.stl"))
        << window_->windowTitle().toStdString();
    // The example margin can still be undone, which is a change.
    ASSERT_TRUE(window_->editHistory()->canUndo());
    window_->editHistory()->undo();
    EXPECT_TRUE(window_->isWindowModified());
    window_->editHistory()->redo();
    EXPECT_FALSE(window_->isWindowModified());
    // A tooth chosen in the toolbar is an edit.
    toothBox()->setCurrentText("22");
    EXPECT_TRUE(window_->isWindowModified());
    EXPECT_EQ(window_->importPanel()->toothText(),
              "Tooth 22, upper left lateral incisor, chosen in the toolbar; opened as 21, from "
              "the file name (fdi21).");
    window_->editHistory()->undo();
    EXPECT_FALSE(window_->isWindowModified());
    EXPECT_EQ(window_->importPanel()->toothText(),
              "Tooth 21, upper left central incisor, from the file name (fdi21).");
}

// The dialog itself, as the dentist sees it: nothing chosen, OK only once a tooth is.
TEST_F(ToothTest, AScanNamedWithoutAClueAsksThroughTheDialog) {
    window_->setToothQuestion(nullptr);  // the real dialog
    const QString scan = copyOf(kScan21, "scan");
    bool answered = false;
    QString dialogText;
    QTimer poll;
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, [&] {
        auto* question = qobject_cast<ToothQuestion*>(QApplication::activeModalWidget());
        if (!question || answered) return;
        answered = true;
        EXPECT_FALSE(question->fdiTooth());
        EXPECT_FALSE(question->okButton()->isEnabled()) << "no tooth is chosen by default";
        EXPECT_EQ(question->choices()->count(), 33);  // the hint and the 32 permanent teeth
        for (QLabel* label : question->findChildren<QLabel*>()) dialogText += label->text();
        EXPECT_FALSE(question->choose(55)) << "a deciduous tooth is not offered";
        ASSERT_TRUE(question->choose(21));
        EXPECT_TRUE(question->okButton()->isEnabled());
        question->okButton()->click();
    });
    poll.start();
    ASSERT_TRUE(window_->openFile(scan));
    poll.stop();
    ASSERT_TRUE(answered) << "the dialog never showed";
    EXPECT_TRUE(dialogText.contains("scan.stl does not say which tooth"))
        << dialogText.toStdString();
    EXPECT_EQ(tooth(), 21);
    EXPECT_EQ(toothBox()->currentText(), "21");
    EXPECT_EQ(window_->importPanel()->toothText(),
              "Tooth 21, upper left central incisor, as chosen on import.");
    EXPECT_FALSE(window_->isWindowModified()) << "the answer is part of opening";
    ASSERT_TRUE(showAndWaitForFrame(*window_, window_->size()));

    // The report and the project carry the tooth the dentist chose.
    const QString report = QString::fromStdString((dir_ / "report.html").string());
    ASSERT_TRUE(window_->exportReport(report)) << window_->lastError().toStdString();
    EXPECT_NE(fileText(dir_ / "report.html").find("<th>Tooth (FDI)</th><td>21</td>"),
              std::string::npos);
    const QString project = QString::fromStdString((dir_ / "scan.vprep").string());
    ASSERT_TRUE(window_->saveProject(project));
    EXPECT_EQ(nlohmann::json::parse(fileText(dir_ / "scan.vprep"))["tooth"]["fdi"], 21);
    MainWindow reopened;
    reopened.setToothQuestion([&](const QString&, const QString&) {
        ADD_FAILURE() << "a project says which tooth: nothing to ask";
        return std::optional<int>();
    });
    ASSERT_TRUE(reopened.openProject(project)) << reopened.lastError().toStdString();
    EXPECT_EQ(reopened.currentProject()->fdiTooth, 21);
    EXPECT_EQ(reopened.importPanel()->toothText(),
              "Tooth 21, upper left central incisor, from the project.");
}

TEST_F(ToothTest, CancellingTheQuestionOpensNothing) {
    ASSERT_TRUE(window_->openFile(QString::fromStdString(kScan11 + ".stl")));
    const TriangleMesh* before = window_->viewport()->mesh();
    answer_.reset();
    EXPECT_FALSE(window_->openFile(copyOf(kScan21, "scan")));
    ASSERT_EQ(asked_.size(), 1u);
    EXPECT_EQ(asked_[0].first, "scan.stl");
    EXPECT_EQ(asked_[0].second, "") << "no clue at all";
    EXPECT_EQ(window_->viewport()->mesh(), before);
    EXPECT_EQ(tooth(), 11);
    EXPECT_TRUE(window_->lastError().isEmpty()) << "a cancel is no error";
    EXPECT_TRUE(window_->statusBar()->currentMessage().contains("cancelled"))
        << window_->statusBar()->currentMessage().toStdString();
}

TEST_F(ToothTest, TheQuestionSaysWhyTheNameGaveNoTooth) {
    answer_ = 11;
    ASSERT_TRUE(window_->openFile(copyOf(kScan11, "crown_fdi19")));
    ASSERT_EQ(asked_.size(), 1u);
    EXPECT_EQ(asked_[0].second, "fdi19 is no permanent FDI tooth (quadrant 1-4, tooth 1-8)");
    EXPECT_EQ(tooth(), 11);
    // Two clues that disagree are asked about too.
    ASSERT_TRUE(window_->openFile(copyOf(kScan21, "UL1_fdi11")));
    ASSERT_EQ(asked_.size(), 2u);
    EXPECT_EQ(asked_[1].second, "the name gives two teeth: UL1 is 21, fdi11 is 11");
}

TEST_F(ToothTest, OtherFileNameFormsNeedNoQuestion) {
    for (const auto& [name, fdi] : {std::pair("upper_UL1_prep", 21), std::pair("scan_FDI_21", 21),
                                    std::pair("crown-21", 21), std::pair("tooth21", 21)}) {
        ASSERT_TRUE(window_->openFile(copyOf(kScan21, name))) << name;
        EXPECT_EQ(tooth(), fdi) << name;
    }
    EXPECT_TRUE(asked_.empty());
}

TEST_F(ToothTest, AToothGivenBeforehandAnswersAndMustAgreeWithTheName) {
    ASSERT_TRUE(window_->openFile(copyOf(kScan21, "scan"), 21));
    EXPECT_TRUE(asked_.empty()) << "--tooth is the answer";
    EXPECT_EQ(tooth(), 21);
    EXPECT_EQ(window_->importPanel()->toothText(),
              "Tooth 21, upper left central incisor, as given on opening (--tooth).");
    EXPECT_FALSE(window_->isWindowModified());

    // Agreeing with the name: fine; contradicting it: refused, the design stays.
    ASSERT_TRUE(window_->openFile(QString::fromStdString(kScan21 + ".stl"), 21));
    const TriangleMesh* before = window_->viewport()->mesh();
    EXPECT_FALSE(window_->openFile(QString::fromStdString(kScan21 + ".stl"), 11));
    EXPECT_EQ(window_->lastError().toStdString(),
              "Opening incisor_cbct_openfulljaw_p26_fdi21.stl failed.\nThe file name says tooth "
              "21 (fdi21), but tooth 11 was given. Rename the file or give tooth 21.");
    EXPECT_EQ(window_->viewport()->mesh(), before);
    EXPECT_EQ(tooth(), 21);

    // A project: the tooth given must be the project's.
    const QString project = QString::fromStdString((dir_ / "p.vprep").string());
    ASSERT_TRUE(window_->saveProject(project));
    MainWindow other;
    EXPECT_FALSE(other.openProject(project, 12));
    EXPECT_TRUE(other.lastError().contains("The project is for tooth 21, not tooth 12 as given"))
        << other.lastError().toStdString();
    EXPECT_TRUE(other.openProject(project, 21)) << other.lastError().toStdString();
}

TEST_F(ToothTest, AToothThatIsNotAnIncisorIsWarnedAbout) {
    answer_ = 13;
    ASSERT_TRUE(window_->openFile(copyOf(kScan11, "scan")));
    EXPECT_EQ(tooth(), 13);
    EXPECT_EQ(toothBox()->currentText(), "13");
    EXPECT_TRUE(window_->importPanel()->toothText().startsWith(
        "Tooth 13, upper right canine, as chosen on import.\nThis is not an incisor"))
        << window_->importPanel()->toothText().toStdString();
    // Deciduous or made-up numbers are refused, the tooth stays.
    EXPECT_FALSE(window_->setTooth(55));
    EXPECT_TRUE(window_->lastError().contains("Tooth 55 is no permanent FDI tooth"))
        << window_->lastError().toStdString();
    EXPECT_FALSE(window_->setTooth(19));
    EXPECT_EQ(tooth(), 13);
    EXPECT_EQ(toothBox()->currentText(), "13");
}

// veneerprep without a window (--screenshot) has nobody to ask: --tooth must answer.
TEST_F(ToothTest, ScreenshotModeNeedsTheToothWhenTheNameDoesNotGiveIt) {
    const QString scan = copyOf(kScan21, "scan");
    const std::string png = (dir_ / "shot.png").string();
    const std::string base =
        std::string(VP_WINDOW) + " " + scan.toStdString() + " --size 640x480 --screenshot " + png;
    const std::string log = (dir_ / "stderr.txt").string();
    EXPECT_NE(std::system((base + " 2>" + log).c_str()), 0);
    EXPECT_NE(fileText(log).find("veneerprep: the file name scan.stl does not say which tooth the "
                                 "scan shows; give it with --tooth FDI"),
              std::string::npos)
        << fileText(log);
    EXPECT_FALSE(fs::exists(png));
    EXPECT_EQ(std::system((base + " --tooth 21 2>" + log).c_str()), 0) << fileText(log);
    EXPECT_TRUE(fs::exists(png));
    // A contradiction and a tooth that does not exist are refused.
    const std::string named =
        std::string(VP_WINDOW) + " " + kScan21 + ".stl --size 640x480 --screenshot " + png;
    EXPECT_NE(std::system((named + " --tooth 11 2>" + log).c_str()), 0);
    EXPECT_NE(fileText(log).find("The file name says tooth 21 (fdi21), but tooth 11 was given"),
              std::string::npos)
        << fileText(log);
    EXPECT_NE(std::system((named + " --tooth 51 2>" + log).c_str()), 0);
    EXPECT_NE(fileText(log).find("--tooth expects the FDI number of a permanent tooth"),
              std::string::npos)
        << fileText(log);
}

}  // namespace vp::test
