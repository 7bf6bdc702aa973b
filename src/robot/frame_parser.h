#pragma once
// Resynchronising stream parser for Dobot frames (docs/robot-protocol.md §2.3).
//
// Bytes go in as they arrive, in chunks of any size; whole, checksum-valid frames come out in
// order. It looks for AA AA, takes LEN (2 <= LEN <= maxLen, else the first sync byte is
// dropped), waits for LEN + 1 more bytes and checks the 8-bit sum of the payload plus the
// checksum is 0; on a bad checksum only the first byte is dropped and the search starts again,
// so a real frame hidden inside a broken one is still found. Never reads past what it was fed;
// memory stays bounded by one maximal frame plus the unparsed tail.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "protocol.h"

namespace vp::robot {

class FrameParser {
  public:
    struct Stats {
        uint64_t frames = 0;        ///< valid frames returned
        uint64_t badChecksums = 0;  ///< candidate frames dropped for their checksum
        uint64_t badLengths = 0;    ///< candidates dropped for LEN out of range
        uint64_t skippedBytes = 0;  ///< bytes thrown away while resynchronising
    };

    /// \pre 2 <= maxLen <= 255. The host uses protocol::kMaxSendLen (the DLL rule LEN < 0xAA,
    /// so a run of sync bytes resynchronises at once), the simulated firmware 250 as VL does.
    explicit FrameParser(uint8_t maxLen = protocol::kMaxSendLen);

    void feed(const uint8_t* data, size_t size);
    /// The next complete valid frame, or nothing until more bytes are fed.
    std::optional<protocol::Frame> next();
    /// Drops everything buffered (before a new request, so stale replies cannot match).
    void reset();

    const Stats& stats() const { return stats_; }
    /// The last (up to 64) skipped bytes: lets the driver tell a text banner (GRBL, Marlin)
    /// from silence.
    const std::string& skippedTail() const { return skippedTail_; }

  private:
    void skip(size_t count);

    uint8_t maxLen_;
    std::vector<uint8_t> buffer_;
    size_t start_ = 0;
    Stats stats_;
    std::string skippedTail_;
};

}  // namespace vp::robot
