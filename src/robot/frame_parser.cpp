#include "frame_parser.h"

#include <cassert>

namespace vp::robot {

FrameParser::FrameParser(uint8_t maxLen) : maxLen_(maxLen) {
    assert(maxLen >= 2);
}

void FrameParser::feed(const uint8_t* data, size_t size) {
    // Compact once the consumed prefix dominates, so the buffer never grows without bound.
    if (start_ > 0 && start_ >= buffer_.size() / 2) {
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
        start_ = 0;
    }
    buffer_.insert(buffer_.end(), data, data + size);
}

void FrameParser::skip(size_t count) {
    for (size_t i = 0; i < count; ++i) {
        skippedTail_.push_back(static_cast<char>(buffer_[start_ + i]));
    }
    if (skippedTail_.size() > 64) skippedTail_.erase(0, skippedTail_.size() - 64);
    start_ += count;
    stats_.skippedBytes += count;
}

std::optional<protocol::Frame> FrameParser::next() {
    for (;;) {
        const size_t avail = buffer_.size() - start_;
        const uint8_t* b = buffer_.data() + start_;
        // Find the first sync pair; a lone trailing AA may be the start of one.
        size_t s = 0;
        while (s + 1 < avail && !(b[s] == protocol::kSync && b[s + 1] == protocol::kSync)) ++s;
        if (s + 1 >= avail) {
            const bool keepLast = avail > 0 && b[avail - 1] == protocol::kSync;
            skip(avail - (keepLast ? 1 : 0));
            return std::nullopt;
        }
        if (s > 0) {
            skip(s);
            continue;
        }
        if (avail < 3) return std::nullopt;
        const uint8_t len = b[2];
        if (len < 2 || len > maxLen_) {
            ++stats_.badLengths;
            skip(1);
            continue;
        }
        if (avail < size_t(len) + 4) return std::nullopt;
        uint8_t sum = 0;
        for (size_t i = 0; i <= len; ++i) sum = static_cast<uint8_t>(sum + b[3 + i]);
        if (sum != 0) {
            ++stats_.badChecksums;
            skip(1);
            continue;
        }
        protocol::Frame f;
        f.id = b[3];
        f.ctrl = b[4];
        f.params.assign(b + 5, b + 3 + len);
        start_ += size_t(len) + 4;
        ++stats_.frames;
        return f;
    }
}

void FrameParser::reset() {
    buffer_.clear();
    start_ = 0;
}

}  // namespace vp::robot
