#include "run_record.h"

#include <ctime>

namespace vp {

namespace {

constexpr const char* kNames[] = {"started", "resumed", "completed",
                                  "stopped", "failed",  "emergency stop"};

}  // namespace

const char* runEventName(RunEventKind kind) {
    return kNames[int(kind)];
}

std::optional<RunEventKind> runEventKind(const std::string& name) {
    for (int k = 0; k <= int(RunEventKind::EmergencyStop); ++k)
        if (name == kNames[k]) return RunEventKind(k);
    return std::nullopt;
}

bool RunEvent::operator==(const RunEvent& o) const {
    return kind == o.kind && timeUtc == o.timeUtc && layer == o.layer && depthMm == o.depthMm &&
           point == o.point && pointsExecuted == o.pointsExecuted && armSeconds == o.armSeconds &&
           detail == o.detail;
}

int RunRecord::count(RunEventKind kind) const {
    int n = 0;
    for (const RunEvent& e : events) n += e.kind == kind;
    return n;
}

std::size_t RunRecord::pointsExecuted() const {
    std::size_t n = 0;
    for (const RunEvent& e : events) n += e.pointsExecuted;
    return n;
}

double RunRecord::armSeconds() const {
    double s = 0;
    for (const RunEvent& e : events) s += e.armSeconds;
    return s;
}

const std::string& RunRecord::endedUtc() const {
    return events.empty() ? startedUtc : events.back().timeUtc;
}

bool RunRecord::operator==(const RunRecord& o) const {
    return startedUtc == o.startedUtc && simulated == o.simulated && robot == o.robot &&
           layersMm == o.layersMm && events == o.events;
}

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

}  // namespace vp
