#include "report_pdf.h"

#include <QBuffer>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

void writeDesignReportPdf(const std::string& path, const DesignReport& report) {
    QTextDocument document;
    // The rich-text engine reads no data: URLs; it is handed the views by name.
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
    document.setHtml(QString::fromStdString(designReportHtml(report, ReportImages::Named)));

    QBuffer pdf;
    pdf.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&pdf);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
        writer.setTitle(QString::fromStdString("VeneerPrep design: " + report.title));
        writer.setCreator("VeneerPrep");
        document.print(&writer);
    }
    pdf.close();
    writeFileAtomically(path, std::string_view(pdf.data().constData(), pdf.data().size()));
}

}  // namespace vp
