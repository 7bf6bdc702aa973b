// Numbers as the messages and the report write them (design/number_text.h): printf's digits and
// rounding, and a decimal point under a locale that writes a decimal comma (German, when the
// system has it: the window takes LC_NUMERIC from the desktop).

#include <gtest/gtest.h>

#include <clocale>
#include <string>

#include "design/number_text.h"

namespace vp {

TEST(NumberText, WritesPrintfsDigits) {
    EXPECT_EQ(fixedText(0.15, 3), "0.150");
    EXPECT_EQ(fixedText(-0.0366, 3), "-0.037");
    EXPECT_EQ(fixedText(0.0015, 3), "0.002");
    EXPECT_EQ(fixedText(12.0, 0), "12");
    EXPECT_EQ(fixedText(1e21, 1), "1000000000000000000000.0");
    EXPECT_EQ(significantText(0.15), "0.15");
    EXPECT_EQ(significantText(12.0), "12");
    EXPECT_EQ(significantText(1e-5), "1e-05");
    EXPECT_EQ(significantText(123456789.0), "1.23457e+08");
    EXPECT_EQ(millimetreText(0.3, 2), "0.30 mm");
}

TEST(NumberText, KeepsTheDecimalPointUnderADecimalCommaLocale) {
    const std::string before = std::setlocale(LC_NUMERIC, nullptr);
    if (!std::setlocale(LC_NUMERIC, "de_DE.UTF-8"))
        GTEST_SKIP() << "no de_DE.UTF-8 locale on this system";
    char printed[32];
    std::snprintf(printed, sizeof printed, "%.3f", 0.15);
    const std::string fixed = fixedText(0.15, 3), significant = significantText(0.15);
    std::setlocale(LC_NUMERIC, before.c_str());
    EXPECT_EQ(std::string(printed), "0,150") << "the locale writes a decimal comma";
    EXPECT_EQ(fixed, "0.150");
    EXPECT_EQ(significant, "0.15");
}

}  // namespace vp
