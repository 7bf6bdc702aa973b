#include "report_pdf.h"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>
#include <QTextOption>
#include <QUrl>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

constexpr int kResolutionDpi = 300;
constexpr double kMarginMm = 15;
constexpr double kHeaderMm = 8;  // the running header's band, above the text
constexpr double kFooterMm = 8;  // the page number's band, below it

double pixels(double mm) {
    return mm / 25.4 * kResolutionDpi;
}

// The views by name: the rich-text engine reads no data: URLs.
void addViews(QTextDocument& document, const DesignReport& report, const std::string& path) {
    for (std::size_t k = 0; k < report.images.size(); ++k) {
        const std::string& png = report.images[k].png;
        const QImage image = QImage::fromData(reinterpret_cast<const uchar*>(png.data()),
                                              static_cast<int>(png.size()), "PNG");
        if (image.isNull())
            throw IoError(
                path, "the view \"" + report.images[k].caption + "\" is not a readable PNG image");
        document.addResource(QTextDocument::ImageResource,
                             QUrl(QString::fromStdString(reportImageName(k))), image);
    }
}

void drawBands(QPainter& painter, const QRectF& body, const QString& header, int pageNumber,
               int pages) {
    QFont font = painter.font();
    font.setPointSizeF(8);
    painter.setFont(font);
    painter.setPen(QColor(80, 80, 80));
    const QRectF top(body.left(), body.top() - pixels(kHeaderMm), body.width(),
                     pixels(kHeaderMm) * 0.8);
    painter.drawText(top, Qt::AlignLeft | Qt::AlignBottom,
                     painter.fontMetrics().elidedText(header, Qt::ElideRight, int(top.width())));
    painter.drawLine(QPointF(top.left(), top.bottom() + 4), QPointF(top.right(), top.bottom() + 4));
    const QRectF bottom(body.left(), body.bottom() + pixels(kFooterMm) * 0.2, body.width(),
                        pixels(kFooterMm) * 0.8);
    painter.drawText(bottom, Qt::AlignLeft | Qt::AlignTop,
                     QStringLiteral("VeneerPrep design report"));
    painter.drawText(bottom, Qt::AlignRight | Qt::AlignTop,
                     QStringLiteral("page %1 of %2").arg(pageNumber).arg(pages));
}

}  // namespace

void writeDesignReportPdf(const std::string& path, const DesignReport& report) {
    QBuffer pdf;
    pdf.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&pdf);
        writer.setResolution(kResolutionDpi);
        writer.setPageSize(QPageSize(QPageSize::A4));
        // The whole page is painted on: the header and the footer lie in the margins.
        writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
        writer.setTitle(QString::fromStdString("VeneerPrep design: " + report.title));
        writer.setCreator("VeneerPrep");
        // The device's size in pixels at kResolutionDpi: the whole A4 page.
        const QRectF body(pixels(kMarginMm), pixels(kMarginMm + kHeaderMm),
                          writer.width() - 2 * pixels(kMarginMm),
                          writer.height() - 2 * pixels(kMarginMm) - pixels(kHeaderMm + kFooterMm));

        QTextDocument document;
        document.documentLayout()->setPaintDevice(&writer);
        // A word that does not fit its column widens the column: never broken inside.
        QTextOption option = document.defaultTextOption();
        option.setWrapMode(QTextOption::WordWrap);
        document.setDefaultTextOption(option);
        QFont font("DejaVu Sans");
        font.setPointSizeF(9);
        document.setDefaultFont(font);
        addViews(document, report, path);
        // Two views to a row, each half the text width less the cells' padding; the rich-text
        // engine takes an image's width in pixels of 1/96 inch and scales them to the device.
        const double viewWidth = (body.width() / 2 - pixels(3)) * 96.0 / kResolutionDpi;
        document.setHtml(
            QString::fromStdString(designReportHtml(report, ReportImages::Named, viewWidth)));
        document.setPageSize(QSizeF(body.width(), body.height()));

        const QString header = QString::fromStdString(reportPageHeader(report));
        QPainter painter(&writer);
        const int pages = document.pageCount();
        for (int page = 0; page < pages; ++page) {
            if (page > 0) writer.newPage();
            drawBands(painter, body, header, page + 1, pages);
            painter.save();
            painter.translate(body.left(), body.top() - page * body.height());
            document.drawContents(&painter,
                                  QRectF(0, page * body.height(), body.width(), body.height()));
            painter.restore();
        }
        painter.end();
    }
    pdf.close();
    writeFileAtomically(path, std::string_view(pdf.data().constData(), pdf.data().size()));
}

}  // namespace vp
