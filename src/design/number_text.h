#pragma once
// Numbers as the messages, the report and its tables write them: a decimal point whatever the
// user's locale (std::to_chars reads no locale; printf would follow LC_NUMERIC, which the window
// takes from the desktop); a fixed count of decimals so that the figures of a table line up, or
// a setting with the digits the dentist typed.

#include <charconv>
#include <string>

namespace vp {

/// `value` with `decimals` digits after the point ("0.150"), rounded as printf's "%.*f".
/// \pre 0 ≤ decimals ≤ 17.
inline std::string fixedText(double value, int decimals) {
    char text[340];  // the largest double has 309 digits before the point
    const auto end =
        std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, decimals);
    return std::string(text, end.ptr);
}

/// `value` with up to six significant digits and no trailing zeros, as a setting is typed
/// ("0.15", "12", "1e-05"), as printf's "%g".
inline std::string significantText(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 6);
    return std::string(text, end.ptr);
}

/// A length in mm with `decimals` digits after the point ("0.150 mm").
inline std::string millimetreText(double mm, int decimals) {
    return fixedText(mm, decimals) + " mm";
}

}  // namespace vp
