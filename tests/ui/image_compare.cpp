#include "image_compare.h"

#include <algorithm>
#include <cstdlib>

namespace vp::test {

ImageDifference compareImages(const RgbaImage& a, const RgbaImage& b) {
    ImageDifference d;
    if (a.width != b.width || a.height != b.height) {
        d.differingShare = 1.0;
        d.maxChannelDifference = 255;
        return d;
    }
    long differing = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4) {
        int worst = 0;
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(a.pixels[i + c] - b.pixels[i + c]));
        d.maxChannelDifference = std::max(d.maxChannelDifference, worst);
        if (worst > kChannelTolerance) ++differing;
    }
    d.differingShare = double(differing) / (a.pixels.size() / 4);
    return d;
}

::testing::AssertionResult matchesReference(const RgbaImage& image, const std::string& name) {
    const std::string reference = std::string(VP_TEST_DIR) + "/ui/reference/" + name + ".png";
    if (std::getenv("VP_UPDATE_REFERENCES")) {
        writePng(reference, image);
        return ::testing::AssertionSuccess() << "updated " << reference;
    }
    const RgbaImage expected = readPng(reference);
    const ImageDifference d = compareImages(image, expected);
    std::printf("[screenshot] %-28s differing %.3f %% (limit %.2f %%), max channel difference %d\n",
                name.c_str(), 100.0 * d.differingShare, 100.0 * kDifferingShare,
                d.maxChannelDifference);
    if (d.differingShare <= kDifferingShare) return ::testing::AssertionSuccess();
    const std::string actual = ::testing::TempDir() + "/" + name + ".actual.png";
    writePng(actual, image);
    RgbaImage diff = image;
    if (image.width == expected.width && image.height == expected.height)
        for (size_t i = 0; i < diff.pixels.size(); i += 4)
            for (int c = 0; c < 3; ++c)
                diff.pixels[i + c] = std::uint8_t(
                    std::min(255, 4 * std::abs(image.pixels[i + c] - expected.pixels[i + c])));
    const std::string diffPath = ::testing::TempDir() + "/" + name + ".diff.png";
    writePng(diffPath, diff);
    return ::testing::AssertionFailure()
           << name << ": " << 100.0 * d.differingShare << " % of the pixels differ by more than "
           << kChannelTolerance << "/255 from " << reference << " (limit "
           << 100.0 * kDifferingShare << " %); rendered image " << actual << ", difference "
           << diffPath;
}

}  // namespace vp::test
