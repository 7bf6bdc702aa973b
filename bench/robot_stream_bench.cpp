// Streaming a 5,000-point layer to the simulated Magician: simulated cutting time and
// points/s, host throughput (wall clock), queue depth, stalls, on a clean link and with reply
// faults. Prints one table; the simulated robot runs on simulated time.

#include <chrono>
#include <cmath>
#include <cstdio>

#include "robot/job_runner.h"
#include "robot/safety_gate.h"
#include "robot/simulated_port.h"

using namespace vp::robot;

namespace {

Job layer(int points) {
    Job job;
    job.frame = "robot";
    job.burDiameterMm = 1.2;
    Layer l;
    Pass axial;
    axial.speedMmS = 12;
    const int rows = 20, perRow = points / rows;
    for (int i = 0; i < rows; ++i)
        for (int k = 0; k < perRow; ++k) {
            const int kk = i % 2 ? perRow - 1 - k : k;
            const double x = 226 + 8.0 * kk / (perRow - 1), y = -5 + 10.0 * i / (rows - 1);
            axial.points.push_back({x, y, -40 + 0.02 * std::hypot(x - 230, y)});
        }
    l.passes.push_back(axial);
    job.layers.push_back(l);
    job.envelope.min = {225, -6, -41};
    job.envelope.max = {235, 6, -29};
    return job;
}

void run(const char* name, SimulatorOptions o) {
    SimulatedMagician sim(o);
    SimulatedPort port(sim);
    Magician robot(port);
    const CheckedJob job = checkJob(layer(5000), SafetyLimits{});
    robot.connect();
    robot.home();
    const auto t0 = std::chrono::steady_clock::now();
    JobReport r = runJob(robot, job);
    size_t executed = r.pointsExecuted, stalls = 0;
    int resumes = 0;
    double seconds = r.seconds;
    while (r.reason != StopReason::Completed && r.resume && resumes < 10) {
        robot.connect();
        r = resumeJob(robot, job, *r.resume);
        executed += r.pointsExecuted;
        seconds += r.seconds;
        ++resumes;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double first = 0;
    for (const auto& e : sim.executed())
        if (e.id == 84 && first == 0 && e.finishedAt > 0) first = e.finishedAt;
    for (const auto& s : sim.stallLog()) stalls += s.dry >= first;
    std::printf("%-22s %6zu %9.1f %9.1f %8.3f %10.0f %5zu %6zu %6llu %6llu %4d\n", name, executed,
                seconds, executed / seconds, wall, executed / wall, r.maxInFlight, stalls,
                (unsigned long long)sim.stats().repliesLost,
                (unsigned long long)sim.stats().requestsLost, resumes);
}

}  // namespace

int main() {
    std::printf("%-22s %6s %9s %9s %8s %10s %5s %6s %6s %6s %4s\n", "link", "points", "sim_s",
                "pts/sim_s", "wall_s", "pts/wall_s", "inflt", "stalls", "lostRp", "lostRq", "res");
    run("clean", {});
    SimulatorOptions faults;
    faults.faults.loseRequestEvery = 53;
    faults.faults.dropReplyEvery = 23;
    faults.faults.corruptReplyEvery = 37;
    faults.faults.delayReplyEvery = 41;
    faults.faults.duplicateReplyEvery = 29;
    faults.faults.strayFrameEvery = 31;
    run("reply/request faults", faults);
    SimulatorOptions slow;
    slow.replyLatency = 0.010;
    run("10 ms firmware latency", slow);
    SimulatorOptions drop;
    drop.faults.disconnectAfterFrames = 6000;
    drop.faults.reconnectAfterSeconds = 3;
    run("link lost once", drop);
    return 0;
}
