#pragma once
// A PDF's layout as poppler reads it, for the report's tests: its pages' size and words with
// their boxes (pdftotext -bbox), its images with the size they are placed at (pdfimages
// -list) and its pages rendered as images (pdftoppm), and the checks of a report worth
// filing: A4 pages, headers that break only between words, figures that do not break, views
// at least a third of the page wide.

#include <gtest/gtest.h>
#include <QImage>

#include <string>
#include <vector>

namespace vp::test {

/// A word's box, PDF points from the page's top left corner.
struct PdfWord {
    std::string text;
    double xMin = 0, yMin = 0, xMax = 0, yMax = 0;
};

struct PdfPage {
    double widthPt = 0, heightPt = 0;
    std::vector<PdfWord> words;  ///< in poppler's reading order
};

/// An image as placed on its page.
struct PdfImage {
    int page = 0;  ///< from 1
    int widthPx = 0, heightPx = 0;
    double widthPt = 0;  ///< placed width: widthPx at its x resolution
};

/// The pages and their words (pdftotext -bbox). Empty when pdftotext fails.
std::vector<PdfPage> pdfPages(const std::string& pdfPath);
/// Every image drawn (pdfimages -list). Empty when pdfimages fails.
std::vector<PdfImage> pdfImages(const std::string& pdfPath);
/// The pages rendered at `dpi` (pdftoppm -png), in order. Empty when pdftoppm fails.
std::vector<QImage> renderPdf(const std::string& pdfPath, int dpi);

/// The texts of the HTML's <th> cells (entities &amp; &lt; &gt; &quot; decoded).
std::vector<std::string> tableHeaders(const std::string& html);
/// The texts of the HTML's figure cells (td class="n"), their no-break spaces made spaces.
std::vector<std::string> figureCells(const std::string& html);

/// Every page A4 (595.3 × 841.9 pt, ±1 pt).
::testing::AssertionResult allPagesA4(const std::vector<PdfPage>& pages);
/// Every word of every header appears whole as one word of the PDF: a header broken inside a
/// word leaves its pieces instead.
::testing::AssertionResult headersUnbroken(const std::vector<PdfPage>& pages,
                                           const std::vector<std::string>& headers);
/// Every figure cell appears, its words side by side on one line, and no appearance of it
/// runs over two lines.
::testing::AssertionResult figuresOnOneLine(const std::vector<PdfPage>& pages,
                                            const std::vector<std::string>& figures);

}  // namespace vp::test
