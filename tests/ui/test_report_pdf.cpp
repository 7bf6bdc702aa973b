// The PDF report (ui/report_pdf.h) as a dentist would file it, checked from the PDF itself
// and from its pages rendered as images (poppler: pdftotext -bbox, pdfimages, pdftoppm): A4
// pages, each headed by the case and numbered; headers broken only between words; figures
// never broken; the views at least a third of the page wide; nothing outside the margins.
// Headless (Qt's offscreen platform), on a report with every section full.

#include <gtest/gtest.h>
#include <QBuffer>
#include <QGuiApplication>
#include <QPainter>

#include <algorithm>
#include <filesystem>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "pdf_layout.h"
#include "ui/report_pdf.h"

namespace vp::test {

namespace {

namespace fs = std::filesystem;

constexpr double kPageWidthPt = 595.28;
constexpr double kMarginPt = 15 / 25.4 * 72;

QGuiApplication& application() {
    static int argc = 3;
    static char name[] = "test_report_pdf", platform[] = "-platform", offscreen[] = "offscreen";
    static char* argv[] = {name, platform, offscreen, nullptr};
    static QGuiApplication app(argc, argv);
    return app;
}

// A view of the viewport's size: a blue tooth on grey, so the page's image shows where it is.
std::string viewPng() {
    QImage image(900, 760, QImage::Format_RGB32);
    image.fill(QColor(70, 70, 80));
    QPainter painter(&image);
    painter.setBrush(QColor(20, 90, 255));
    painter.drawEllipse(QRect(150, 60, 600, 640));
    painter.end();
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return std::string(png.constData(), size_t(png.size()));
}

RunRecord sampleRun(bool simulated, const std::string& started) {
    RunRecord run;
    run.startedUtc = started;
    run.simulated = simulated;
    run.robot = simulated ? "simulated robot (simulated noise ±0.20 mm)" : "Dobot Magician";
    run.layersMm = {0.15, 0.30, 0.45};
    run.events = {
        {RunEventKind::Started, "2026-12-20T02:00:01Z", 0, 0.15, 0, 0, 0, ""},
        {RunEventKind::EmergencyStop, "2026-12-20T02:00:41Z", 0, 0.15, 0, 0, 0, ""},
        {RunEventKind::Stopped, "2026-12-20T02:00:41Z", 0, 0.15, 1207, 1207, 39.75, "stopped"},
        {RunEventKind::Resumed, "2026-12-20T02:01:12Z", 0, 0.15, 1208, 0, 0, ""},
        {RunEventKind::Completed, "2026-12-20T02:02:40Z", 0, 0.15, 3456, 2249, 88.5, ""},
        {RunEventKind::EmergencyStop, "2026-12-20T02:03:00Z", -1, 0, 0, 0, 0, ""}};
    return run;
}

// Every section full, as after planning, sending with a stop and a resume, and measuring the
// fifteen feature points.
DesignReport fullReport() {
    DesignReport report;
    report.title = "incisor_cbct_openfulljaw_p26_fdi11.stl";
    report.createdAt = "2026-12-20T02:10:00";
    report.header = {{"Patient", "Maximiliane Oberhuber-Wittgenstein"},
                     {"Patient ID", "P-2026-004217"},
                     {"Dentist", "Dr. med. dent. K. Lee"},
                     {"Case reference", "Lab 7 / veneer 11"},
                     {"Tooth (FDI)", "11"},
                     {"Date", "2026-12-20 02:10"},
                     {"Notes", "Thin enamel cervically; keep the margin supragingival."}};
    report.images = {{"Labial view", viewPng(), 5}, {"Incisal view", viewPng(), 5}};
    for (const char* name :
         {"Scan", "Tooth (FDI)", "Margin points", "Preparation side", "Depth shown", "Layers",
          "Bur diameter", "Scallop height", "Speed", "Margin profile", "Calibration"})
        report.parameters.push_back({name,
                                     "incisor_cbct_openfulljaw_p26_fdi11.stl (28672 "
                                     "triangles)"});
    for (double depth : {0.15, 0.30, 0.45}) {
        LayerReport layer;
        layer.depthMm = depth;
        layer.faces = 31234;
        layer.closed = layer.consistentlyOriented = true;
        layer.selfIntersectingPairs = 0;
        layer.removedVolumeMm3 = 123.456 * depth;
        layer.depthErrorP50Mm = 0.0012;
        layer.depthErrorP99Mm = 0.0164;
        layer.depthErrorMaxMm = 0.0317;
        layer.depthSamples = 14567;
        layer.wallHeightMinMm = 0.15;
        layer.wallHeightMaxMm = depth;
        report.layers.push_back(layer);
        ReportPlanLayer plan{depth, 14, 3456, 1234.5, 95.3, 0.004, 0.36, {}};
        plan.checks = {{"gouge", "0.004 mm", "≤ 0.010 mm", true},
                       {"overcut", "0.360 mm", "≤ 0.400 mm", true},
                       {"neighbour clearance", "not measured", "≥ 0.000 mm", true},
                       {"surface fit", "0.012 mm", "≤ 0.020 mm", true}};
        report.plan.push_back(plan);
    }
    report.guidance = ReportGuidance{
        {{"Tilt from the feed direction (toward mesial / toward incisal)", "-10.0° / 22.5°"},
         {"Undercuts of the 0.45 mm layer: area", "1.23 mm²"}},
        {{"Enamel model (cervical / middle / incisal third)", "0.35 / 0.90 / 1.20 mm"},
         {"Dentin exposed by the 0.45 mm layer", "3.21 mm²"}},
        "feldspathic, at least 0.30 mm thick (clinical convention)",
        "Overall warning, for the 0.45 mm layer (the deepest).",
        "warning",
        {{"Margin smooth", "pass", "12.3 °", "30.0 °", "largest turn between samples"},
         {"Depth, cervical third", "warning", "0.288 mm", "0.300 mm", "thinnest part"},
         {"Undercuts along the insertion axis", "fail", "1.23 mm²", "0.00 mm²", "block-out"}}};
    report.calibration = ReportCalibration{
        6,
        0.0523,
        0.0871,
        "",
        "incisor_cbct_openfulljaw_p26_fdi11.stl (14338 vertices, 28672 faces, checksum "
        "3f2a9c1b7d4e…)",
        "the scan of this design"};
    report.runs = {sampleRun(true, "2026-12-20T02:00:00Z"),
                   sampleRun(false, "2026-12-20T03:00:00Z")};
    AccuracyReport accuracy;
    for (const char* name :
         {"A", "B", "C", "D", "E", "F", "I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX"}) {
        PointStatistics p;
        p.point = name;
        p.n = 5;
        for (AxisStatistics& a : p.axes) {
            a.mean = -123.4567;
            a.s = 0.0876;
            a.epsilon = 0.1234;
            a.rsdPercent = 12.34;
            a.ciLow = -123.6543;
            a.ciHigh = -123.2591;
        }
        accuracy.points.push_back(p);
    }
    report.accuracy = accuracy;
    report.accuracySources =
        std::vector<std::string>(15, "simulated robot (simulated noise ±0.20 mm)");
    return report;
}

class ReportPdf : public ::testing::Test {
  protected:
    void SetUp() override {
        application();
        path_ = (fs::path(testing::TempDir()) /
                 (std::string("vp_report_") +
                  testing::UnitTest::GetInstance()->current_test_info()->name() + ".pdf"))
                    .string();
    }
    void TearDown() override { fs::remove(path_); }
    std::string path_;
};

TEST_F(ReportPdf, PagesAreA4HeadedByTheCaseAndNumbered) {
    const DesignReport report = fullReport();
    writeDesignReportPdf(path_, report);
    EXPECT_FALSE(fs::exists(path_ + ".partial"));
    const std::vector<PdfPage> pages = pdfPages(path_);
    ASSERT_GE(pages.size(), 2u) << "every section full runs over pages";
    EXPECT_TRUE(allPagesA4(pages));
    for (size_t k = 0; k < pages.size(); ++k) {
        std::string top, text;
        for (const PdfWord& w : pages[k].words) {
            text += w.text + " ";
            if (w.yMax < kMarginPt + 8 / 25.4 * 72) top += w.text + " ";
            // Nothing outside the margins (a table too wide would run off the page).
            EXPECT_GE(w.xMin, kMarginPt - 1) << "page " << k + 1 << ": " << w.text;
            EXPECT_LE(w.xMax, kPageWidthPt - kMarginPt + 1) << "page " << k + 1 << ": " << w.text;
        }
        EXPECT_NE(top.find("Maximiliane Oberhuber-Wittgenstein · P-2026-004217 ·"),
                  std::string::npos)
            << "page " << k + 1 << " header: " << top;
        EXPECT_NE(
            text.find("page " + std::to_string(k + 1) + " of " + std::to_string(pages.size())),
            std::string::npos)
            << "page " << k + 1;
    }
    // Rendered, the pages are A4 too: 210 × 297 mm at 50 dpi.
    const std::vector<QImage> images = renderPdf(path_, 50);
    ASSERT_EQ(images.size(), pages.size());
    for (const QImage& image : images) {
        EXPECT_NEAR(image.width(), 210 / 25.4 * 50, 1.5);
        EXPECT_NEAR(image.height(), 297 / 25.4 * 50, 1.5);
    }
}

// The guidance is in the PDF as it is in the HTML: the insertion axis, the enamel, the material
// and each scorecard line with its status, figure and limit on one line.
TEST_F(ReportPdf, HoldsTheGuidanceWithEachScorecardLineAndItsFigures) {
    writeDesignReportPdf(path_, fullReport());
    // The words as lines across the page: a table's row is one line, its cells left to right.
    std::string text;
    for (PdfPage page : pdfPages(path_)) {
        std::sort(page.words.begin(), page.words.end(),
                  [](const PdfWord& a, const PdfWord& b) { return a.yMin < b.yMin; });
        for (size_t begin = 0, end; begin < page.words.size(); begin = end) {
            for (end = begin + 1;
                 end < page.words.size() && page.words[end].yMin - page.words[begin].yMin < 2;
                 ++end) {
            }
            std::sort(page.words.begin() + long(begin), page.words.begin() + long(end),
                      [](const PdfWord& a, const PdfWord& b) { return a.xMin < b.xMin; });
            for (size_t k = begin; k < end; ++k)
                text += (k > begin ? " " : "") + page.words[k].text;
            text += "\n";
        }
    }
    // The figures' spaces do not break (U+00A0): read as spaces.
    for (size_t at; (at = text.find("\xC2\xA0")) != std::string::npos;) text.replace(at, 2, " ");
    for (const char* expected :
         {"Clinical guidance", "Insertion axis", "-10.0° / 22.5°", "Enamel",
          "0.35 / 0.90 / 1.20 mm", "Material: feldspathic, at least 0.30 mm thick",
          "Overall warning, for the 0.45 mm layer", "Margin smooth pass 12.3 ° 30.0 °",
          "Depth, cervical third warning 0.288 mm 0.300 mm",
          "Undercuts along the insertion axis FAILS 1.23 mm² 0.00 mm²"})
        EXPECT_NE(text.find(expected), std::string::npos) << expected << " in\n" << text;
}

TEST_F(ReportPdf, HeadersBreakBetweenWordsAndFiguresNever) {
    const DesignReport report = fullReport();
    writeDesignReportPdf(path_, report);
    const std::vector<PdfPage> pages = pdfPages(path_);
    const std::string html = designReportHtml(report, ReportImages::Named);
    const std::vector<std::string> headers = tableHeaders(html);
    const std::vector<std::string> figures = figureCells(html);
    ASSERT_GT(headers.size(), 40u);
    ASSERT_GT(figures.size(), 200u);
    EXPECT_TRUE(headersUnbroken(pages, headers));
    EXPECT_TRUE(figuresOnOneLine(pages, figures));
    // The checker finds a broken word: "Emergency" split as a narrow column would split it.
    std::vector<PdfPage> broken = pages;
    for (PdfPage& page : broken)
        for (PdfWord& w : page.words)
            if (w.text == "Emergency") w.text = "Emer";
    EXPECT_FALSE(headersUnbroken(broken, headers));
    std::vector<PdfPage> wrapped = pages;
    for (PdfPage& page : wrapped)
        for (size_t k = 0; k + 1 < page.words.size(); ++k)
            if (page.words[k].text.rfind("[-123.654,", 0) == 0) page.words[k + 1].yMin += 12;
    EXPECT_FALSE(figuresOnOneLine(wrapped, figures));
}

TEST_F(ReportPdf, ViewsAreAtLeastAThirdOfThePageWide) {
    writeDesignReportPdf(path_, fullReport());
    const std::vector<PdfImage> placed = pdfImages(path_);
    ASSERT_EQ(placed.size(), 2u);
    for (const PdfImage& image : placed) {
        EXPECT_EQ(image.page, 1);
        EXPECT_EQ(image.widthPx, 900) << "the view at its own resolution";
        EXPECT_GE(image.widthPt, kPageWidthPt / 3) << image.widthPt << " pt";
    }
    // On the rendered page: two runs of the tooth's blue side by side, each over a third of
    // the page's width at its widest.
    const std::vector<QImage> pages = renderPdf(path_, 60);
    ASSERT_FALSE(pages.empty());
    const QImage& page = pages.front();
    int widest = 0, runs = 0;
    for (int y = 0; y < page.height(); ++y) {
        int run = 0, rowRuns = 0, rowWidest = 0;
        for (int x = 0; x <= page.width(); ++x) {
            const QColor c = x < page.width() ? page.pixelColor(x, y) : QColor(Qt::white);
            const bool view = c.blue() > 150 && c.red() < 90;  // the tooth
            const bool ground = std::abs(c.red() - 70) < 12 && std::abs(c.blue() - 80) < 12;
            if (view || ground) {
                ++run;
                continue;
            }
            if (run > 0) {
                rowWidest = std::max(rowWidest, run);
                rowRuns += run >= page.width() / 3;
            }
            run = 0;
        }
        widest = std::max(widest, rowWidest);
        runs = std::max(runs, rowRuns);
    }
    EXPECT_GE(widest, page.width() / 3) << widest << " of " << page.width() << " pixels";
    EXPECT_EQ(runs, 2) << "the two views side by side";
}

TEST_F(ReportPdf, ABadViewOrFolderLeavesNoFile) {
    DesignReport report = fullReport();
    report.images[1].png = "not a png";
    try {
        writeDesignReportPdf(path_, report);
        FAIL() << "a view that is no PNG must throw";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("the view \"Incisal view\" is not a readable PNG"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(fs::exists(path_));
    EXPECT_FALSE(fs::exists(path_ + ".partial"));
}

}  // namespace

}  // namespace vp::test
