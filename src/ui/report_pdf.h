#pragma once
// The design report as a PDF for the patient's file and for printing: A4 pages of the same
// content as the HTML report (app/design_report.h), laid out by Qt's rich-text engine, each
// page under a header line (the case, the tooth, the date: reportPageHeader) and over a footer
// "page N of M". Words break only between words; the views are drawn two to a row, each half
// the text width. Needs a QGuiApplication.

#include <string>

#include "app/design_report.h"

namespace vp {

/// Writes the report as PDF atomically (temporary file, then rename): a failure leaves no
/// half-written file. \throw IoError when the file cannot be written or a view is no PNG.
void writeDesignReportPdf(const std::string& path, const DesignReport& report);

}  // namespace vp
