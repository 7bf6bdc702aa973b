#pragma once
// The record of every robot run of the design (docs/method.md §42): per Send of layers, what
// ran it (the real arm or the simulated robot) and every event as it happened — a layer
// started, resumed from point N, completed, stopped (how, after which point), failed, the
// emergency stop — with the wall-clock time (UTC) and the arm's own seconds. RobotRun writes it
// as the run goes (robot_run.h), the project keeps it (project_file.h, autosaved at each
// event, so a crash loses none of it) and the report shows it (report_contents.h). Qt-free.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vp {

enum class RunEventKind { Started, Resumed, Completed, Stopped, Failed, EmergencyStop };
/// "started", "resumed", "completed", "stopped", "failed" or "emergency stop".
const char* runEventName(RunEventKind kind);
/// The kind runEventName names; unset for any other text.
std::optional<RunEventKind> runEventKind(const std::string& name);

/// One event of a Send. Points are counted from 1 within their layer.
struct RunEvent {
    RunEventKind kind = RunEventKind::Started;
    std::string timeUtc;  ///< ISO 8601 UTC, e.g. "2026-12-20T02:10:05Z"
    int layer = -1;       ///< 0-based layer of the plan; -1: between layers (an emergency stop)
    double depthMm = 0;   ///< the layer's cumulative depth, mm (0 when layer is -1)
    /// Resumed: the first point sent again; Stopped: the last point executed (0: none);
    /// Completed: the layer's points. Else 0.
    std::size_t point = 0;
    std::size_t pointsExecuted = 0;  ///< Completed, Stopped: by this layer run
    double armSeconds = 0;           ///< Completed, Stopped: the layer run on the link's clock, s
    std::string detail;              ///< Stopped: how (robot::stopReasonName); Failed: why
    bool operator==(const RunEvent& o) const;
};

/// One Send: the layers the dentist chose, what ran them, what happened.
struct RunRecord {
    std::string startedUtc;  ///< ISO 8601 UTC
    bool simulated = false;  ///< the simulated robot ran it: nothing was cut
    /// What ran it: "Dobot Magician" for the real arm, else poseSourceLabel of the simulator.
    std::string robot;
    std::vector<double> layersMm;  ///< the chosen layers' depths, in the order sent
    std::vector<RunEvent> events;

    int count(RunEventKind kind) const;
    std::size_t pointsExecuted() const;
    double armSeconds() const;
    /// The time of the last event, or startedUtc when there is none.
    const std::string& endedUtc() const;
    bool operator==(const RunRecord& o) const;
};

/// The wall clock now as ISO 8601 UTC to the second ("2026-12-20T02:10:05Z").
std::string utcNow();

}  // namespace vp
