#include "pdf_layout.h"

#include <QDir>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <cmath>
#include <map>

namespace vp::test {

namespace {

// The output of `program arguments`; empty when it does not run or fails.
QString runTool(const QString& program, const QStringList& arguments) {
    QProcess process;
    process.start(program, arguments);
    if (!process.waitForFinished(60000) || process.exitStatus() != QProcess::NormalExit ||
        process.exitCode() != 0)
        return {};
    return QString::fromUtf8(process.readAllStandardOutput());
}

// The typographic ligatures a PDF's fonts draw ("ﬁ" in "profile") as their letters.
std::string withoutLigatures(std::string text) {
    for (const auto& [ligature, letters] :
         std::vector<std::pair<std::string, std::string>>{{"\xEF\xAC\x80", "ff"},
                                                          {"\xEF\xAC\x81", "fi"},
                                                          {"\xEF\xAC\x82", "fl"},
                                                          {"\xEF\xAC\x83", "ffi"},
                                                          {"\xEF\xAC\x84", "ffl"}})
        for (size_t at = 0; (at = text.find(ligature, at)) != std::string::npos;
             at += letters.size())
            text.replace(at, ligature.size(), letters);
    return text;
}

std::string decodeEntities(std::string text) {
    for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{
             {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}})
        for (size_t at = 0; (at = text.find(entity, at)) != std::string::npos; at += c.size())
            text.replace(at, entity.size(), c);
    return text;
}

std::string withoutSpaces(const std::string& text) {
    std::string out;
    for (size_t k = 0; k < text.size(); ++k) {
        if (text[k] == ' ') continue;
        if (text.compare(k, 2, "\xC2\xA0") == 0) {
            ++k;
            continue;
        }
        out += text[k];
    }
    return out;
}

// The texts between `open`'s tags and the next `</close>`.
std::vector<std::string> cellTexts(const std::string& html, const std::string& open,
                                   const std::string& close) {
    std::vector<std::string> texts;
    for (size_t at = 0; (at = html.find(open, at)) != std::string::npos;) {
        // The tag itself, not one whose name starts alike (<thead> for <th).
        const char next = html[at + open.size()];
        if (open.back() != '"' && next != '>' && next != ' ') {
            at += open.size();
            continue;
        }
        const size_t begin = html.find('>', at) + 1;
        const size_t end = html.find(close, begin);
        texts.push_back(decodeEntities(html.substr(begin, end - begin)));
        at = end;
    }
    return texts;
}

}  // namespace

std::vector<PdfPage> pdfPages(const std::string& pdfPath) {
    const QString text = runTool("pdftotext", {"-bbox", QString::fromStdString(pdfPath), "-"});
    std::vector<PdfPage> pages;
    static const QRegularExpression page(R"re(<page width="([0-9.]+)" height="([0-9.]+)">)re");
    static const QRegularExpression word(R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" )re"
                                         R"re(xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>)re");
    for (const QString& line : text.split('\n')) {
        if (const auto p = page.match(line); p.hasMatch()) {
            pages.push_back({p.captured(1).toDouble(), p.captured(2).toDouble(), {}});
        } else if (const auto w = word.match(line); w.hasMatch() && !pages.empty()) {
            pages.back().words.push_back(
                {withoutLigatures(decodeEntities(w.captured(5).toStdString())),
                 w.captured(1).toDouble(), w.captured(2).toDouble(), w.captured(3).toDouble(),
                 w.captured(4).toDouble()});
        }
    }
    return pages;
}

std::vector<PdfImage> pdfImages(const std::string& pdfPath) {
    const QString text = runTool("pdfimages", {"-list", QString::fromStdString(pdfPath)});
    std::vector<PdfImage> images;
    // page num type width height color comp bpc enc interp object ID x-ppi y-ppi size ratio
    for (const QString& line : text.split('\n').mid(2)) {
        const QStringList f = line.simplified().split(' ');
        if (f.size() < 14 || f[2] != "image") continue;
        const double xPpi = f[12].toDouble();
        images.push_back({f[0].toInt(), f[3].toInt(), f[4].toInt(),
                          xPpi > 0 ? f[3].toDouble() / xPpi * 72.0 : 0.0});
    }
    return images;
}

std::vector<QImage> renderPdf(const std::string& pdfPath, int dpi) {
    QTemporaryDir dir;
    if (!dir.isValid()) return {};
    const QString prefix = dir.filePath("page");
    QProcess process;
    process.start("pdftoppm",
                  {"-png", "-r", QString::number(dpi), QString::fromStdString(pdfPath), prefix});
    if (!process.waitForFinished(60000) || process.exitCode() != 0) return {};
    std::vector<QImage> pages;
    // pdftoppm numbers page-1.png or page-01.png by the page count: in name order.
    for (const QString& name : QDir(dir.path()).entryList({"page*.png"}, QDir::Files, QDir::Name))
        pages.push_back(QImage(dir.filePath(name)));
    return pages;
}

std::vector<std::string> tableHeaders(const std::string& html) {
    return cellTexts(html, "<th", "</th>");
}

std::vector<std::string> figureCells(const std::string& html) {
    std::vector<std::string> cells;
    for (std::string text : cellTexts(html, "<td class=\"n\"", "</td>")) {
        for (size_t at = 0; (at = text.find("\xC2\xA0", at)) != std::string::npos;)
            text.replace(at, 2, " ");
        cells.push_back(text);
    }
    return cells;
}

::testing::AssertionResult allPagesA4(const std::vector<PdfPage>& pages) {
    if (pages.empty()) return ::testing::AssertionFailure() << "no page";
    for (size_t k = 0; k < pages.size(); ++k)
        if (std::abs(pages[k].widthPt - 595.28) > 1 || std::abs(pages[k].heightPt - 841.89) > 1)
            return ::testing::AssertionFailure() << "page " << k + 1 << " is " << pages[k].widthPt
                                                 << " × " << pages[k].heightPt << " pt, not A4";
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult headersUnbroken(const std::vector<PdfPage>& pages,
                                           const std::vector<std::string>& headers) {
    std::map<std::string, int> words;
    for (const PdfPage& page : pages)
        for (const PdfWord& w : page.words) ++words[w.text];
    for (const std::string& header : headers)
        for (const QString& word : QString::fromStdString(header).split(' ', Qt::SkipEmptyParts))
            if (!words.count(word.toStdString()))
                return ::testing::AssertionFailure()
                       << "the header \"" << header << "\" has no whole word \""
                       << word.toStdString() << "\" in the PDF: broken inside it";
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult figuresOnOneLine(const std::vector<PdfPage>& pages,
                                            const std::vector<std::string>& figures) {
    for (const std::string& figure : figures) {
        const std::string target = withoutSpaces(figure);
        if (target.empty()) continue;
        // An appearance starts with the figure's first word whole (not a word that ends in
        // its first digits).
        const std::string first = withoutSpaces(figure.substr(0, figure.find(' ')));
        int found = 0;
        for (const PdfPage& page : pages)
            for (size_t i = 0; i < page.words.size(); ++i) {
                if (withoutSpaces(page.words[i].text).rfind(first, 0) != 0) continue;
                std::string joined;
                double top = page.words[i].yMin, bottom = page.words[i].yMin;
                for (size_t j = i; j < page.words.size() && joined.size() < target.size(); ++j) {
                    joined += withoutSpaces(page.words[j].text);
                    top = std::min(top, page.words[j].yMin);
                    bottom = std::max(bottom, page.words[j].yMin);
                }
                if (joined != target) continue;
                if (bottom - top > 1.0)
                    return ::testing::AssertionFailure()
                           << "the figure \"" << figure << "\" runs over two lines";
                ++found;
            }
        if (found == 0)
            return ::testing::AssertionFailure()
                   << "the figure \"" << figure << "\" is not in the PDF in one piece";
    }
    return ::testing::AssertionSuccess();
}

}  // namespace vp::test
