#pragma once
// Numbers as the messages, the report and its tables write them: a decimal point whatever the
// user's locale; a fixed count of decimals so that the figures of a table line up, or a setting
// with the digits the dentist typed.

#include <cstdio>
#include <string>

namespace vp {

/// `value` with `decimals` digits after the point ("0.150"). \pre 0 ≤ decimals ≤ 17.
inline std::string fixedText(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

/// `value` with up to six significant digits and no trailing zeros, as a setting is typed
/// ("0.15", "12", "1e-05").
inline std::string significantText(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

/// A length in mm with `decimals` digits after the point ("0.150 mm").
inline std::string millimetreText(double mm, int decimals) {
    return fixedText(mm, decimals) + " mm";
}

}  // namespace vp
