// veneerprep-cli robot VERB ...: the Dobot Magician from the command line.
//   robot ports [--json]                     serial ports, Magician USB bridges first
//   robot pose --port DEV [--json]           identify the arm, print its pose and alarms
//   robot simulate [options]                 a simulated Magician on a pseudo-terminal
//   robot send TRAJ.json (--port DEV | --simulate) [--layer N] [--json] [options]
//
// `send` sends only the path `plan` checked: the file's "checked" record is verified
// (robot/job.h verifyJob) before the safety gate runs; --allow-unchecked sends another one
// for research use, with a warning.

#include <unistd.h>

#include <sys/stat.h>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "args.h"
#include "commands.h"
#include "mesh/checksum.h"
#include "robot/errors.h"
#include "robot/job.h"
#include "robot/job_runner.h"
#include "robot/magician.h"
#include "robot/paced_simulated_port.h"
#include "robot/point_move.h"
#include "robot/safety_gate.h"
#include "robot/serial_port.h"
#include "robot/simulated_port.h"
#include "robot/simulator_pty.h"

namespace vp::cli {

namespace {

using namespace vp::robot;
using nlohmann::json;

const std::set<std::string> kFaultOptions = {
    "--lose-every",      "--drop-every",   "--corrupt-every",    "--delay-every",     "--delay",
    "--duplicate-every", "--stray-every",  "--disconnect-after", "--reconnect-after", "--queue",
    "--latency",         "--homing-extra", "--pose-noise",       "--noise-seed"};

// The largest simulated repeatability: five times the Magician's 0.2 mm is no Magician.
constexpr double kMaxPoseNoiseMm = 1.0;

std::set<std::string> with(std::set<std::string> a, const std::set<std::string>& b) {
    a.insert(b.begin(), b.end());
    return a;
}

uint64_t count(const Args& args, const std::string& name) {
    const int v = args.integer(name, 0);
    if (v < 0) throw UsageError(name + " must not be negative");
    return uint64_t(v);
}

SimulatorOptions simulatorOptions(const Args& args) {
    SimulatorOptions o;
    SimulatorFaults& f = o.faults;
    f.loseRequestEvery = count(args, "--lose-every");
    f.dropReplyEvery = count(args, "--drop-every");
    f.corruptReplyEvery = count(args, "--corrupt-every");
    f.delayReplyEvery = count(args, "--delay-every");
    f.delaySeconds = args.number("--delay", f.delaySeconds);
    f.duplicateReplyEvery = count(args, "--duplicate-every");
    f.strayFrameEvery = count(args, "--stray-every");
    f.disconnectAfterFrames = count(args, "--disconnect-after");
    f.reconnectAfterSeconds = args.number("--reconnect-after", f.reconnectAfterSeconds);
    f.textFirmware = args.flag("--text-firmware");
    f.silent = args.flag("--silent");
    f.extraHomingSeconds = args.number("--homing-extra", 0);
    o.queueCapacity = size_t(args.integer("--queue", int(o.queueCapacity)));
    o.replyLatency = args.number("--latency", o.replyLatency * 1000) / 1000;
    if (o.queueCapacity < 4) throw UsageError("--queue must be at least 4");
    o.poseNoiseMm = args.number("--pose-noise", 0);
    if (!(o.poseNoiseMm >= 0 && o.poseNoiseMm <= kMaxPoseNoiseMm))
        throw UsageError(
            "--pose-noise must be between 0 and 1 mm (the Magician's repeatability "
            "is 0.2 mm)");
    const int seed = args.integer("--noise-seed", int(o.noiseSeed));
    if (seed < 0) throw UsageError("--noise-seed must not be negative");
    o.noiseSeed = uint64_t(seed);
    return o;
}

json poseJson(const RobotState& s) {
    return {{"x", s.pose.x},     {"y", s.pose.y},     {"z", s.pose.z},     {"r", s.pose.r},
            {"j1", s.joints.j1}, {"j2", s.joints.j2}, {"j3", s.joints.j3}, {"j4", s.joints.j4}};
}

std::vector<std::string> alarmNames(const std::vector<uint8_t>& codes) {
    std::vector<std::string> out;
    for (uint8_t c : codes) out.push_back(protocol::alarm::name(c));
    return out;
}

int runPorts(const std::vector<std::string>& argv) {
    const Args args(argv, {}, {"--json"});
    const std::vector<PortInfo> ports = listSerialPorts();
    if (args.flag("--json")) {
        json j = json::array();
        for (const PortInfo& p : ports) {
            char id[16] = "";
            if (p.usbVid >= 0) std::snprintf(id, sizeof id, "%04X:%04X", p.usbVid, p.usbPid);
            j.push_back({{"port", p.name},
                         {"description", p.description},
                         {"usb_id", id},
                         {"dobot", p.knownDobotId}});
        }
        std::cout << j.dump() << "\n";
        return 0;
    }
    if (ports.empty()) std::cout << "no serial ports\n";
    for (const PortInfo& p : ports) {
        std::cout << p.name << "  " << p.description;
        if (p.usbVid >= 0)
            std::cout << "  [" << std::hex << std::uppercase << std::setfill('0') << std::setw(4)
                      << p.usbVid << ":" << std::setw(4) << p.usbPid << std::dec
                      << std::setfill(' ') << "]";
        if (p.knownDobotId) std::cout << "  (Dobot Magician USB bridge)";
        std::cout << "\n";
    }
    return 0;
}

int runPose(const std::vector<std::string>& argv) {
    const Args args(argv, {"--port"}, {"--json"});
    SerialPort port(args.required("--port"));
    Magician robot(port);
    const DeviceInfo info = robot.identify();
    const RobotState s = robot.state();
    const protocol::AlarmSet a = robot.alarms();
    std::vector<std::string> alarms;
    for (uint8_t c : a.codes()) alarms.push_back(protocol::alarm::name(c));
    if (args.flag("--json")) {
        json j = poseJson(s);
        j["device"] = info.name;
        j["version"] = std::to_string(info.version.major) + "." +
                       std::to_string(info.version.minor) + "." +
                       std::to_string(info.version.revision);
        j["alarms"] = alarms;
        std::cout << j.dump() << "\n";
        return 0;
    }
    std::cout << std::fixed << std::setprecision(3) << info.name << " " << int(info.version.major)
              << "." << int(info.version.minor) << "." << int(info.version.revision) << " on "
              << port.name() << "\n"
              << "  pose   x " << s.pose.x << "  y " << s.pose.y << "  z " << s.pose.z << " mm  r "
              << s.pose.r << "°\n"
              << "  joints " << s.joints.j1 << "  " << s.joints.j2 << "  " << s.joints.j3 << "  "
              << s.joints.j4 << " °\n";
    for (const std::string& n : alarms) std::cout << "  alarm  " << n << "\n";
    return 0;
}

int runSimulate(const std::vector<std::string>& argv) {
    const Args args(argv, with({"--time-scale", "--seconds"}, kFaultOptions),
                    {"--text-firmware", "--silent"});
    const double scale = args.number("--time-scale", 1.0);
    if (!(scale > 0)) throw UsageError("--time-scale must be positive");
    const double seconds = args.number("--seconds", 0);
    const SimulatorOptions options = simulatorOptions(args);
    PseudoTerminalSimulator sim(options, scale);
    std::cout << sim.devicePath() << std::endl;
    if (options.poseNoiseMm > 0)
        std::cerr << "simulated robot, simulated noise ±" << std::fixed << std::setprecision(2)
                  << options.poseNoiseMm << " mm (seed " << options.noiseSeed << ")" << std::endl;
    // Serve until killed, the --seconds limit, or stdin closing when stdin is a pipe or a
    // terminal (so `robot simulate < /dev/null &` keeps serving).
    struct stat st {};
    const bool watchStdin = fstat(STDIN_FILENO, &st) == 0 &&
                            (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode) || isatty(STDIN_FILENO));
    const auto start = std::chrono::steady_clock::now();
    sim.serve(
        [&] {
            return seconds > 0 &&
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                           .count() >= seconds;
        },
        watchStdin ? STDIN_FILENO : -1);
    return 0;
}

// The label of everything the simulated arm executed or measured.
std::string simulatedText(const SimulatedMagician& sim) {
    std::ostringstream s;
    s << " (simulated robot";
    if (sim.options().poseNoiseMm > 0)
        s << ", simulated noise ±" << std::fixed << std::setprecision(2)
          << sim.options().poseNoiseMm << " mm";
    return s.str() + ")";
}

double simulatedPoseError(const SimulatedMagician& sim, const CheckedJob& job,
                          const std::vector<SentMove>& sent) {
    std::map<uint64_t, const SentMove*> byIndex;
    for (const SentMove& m : sent) byIndex[m.index] = &m;
    std::map<int, const CheckedLayer*> layers;
    for (const CheckedLayer& l : job.layers) layers[l.layer] = &l;
    double worst = 0;
    for (const SimulatedMagician::Executed& e : sim.executed()) {
        const auto it = byIndex.find(e.index);
        if (it == byIndex.end() || e.aborted) continue;
        const Pose& p = layers.at(it->second->layer)->moves[it->second->move].target;
        worst = std::max(worst, std::sqrt((e.reached.x - p.x) * (e.reached.x - p.x) +
                                          (e.reached.y - p.y) * (e.reached.y - p.y) +
                                          (e.reached.z - p.z) * (e.reached.z - p.z)));
    }
    return worst;
}

// Times the simulated queue ran dry between the first and the last planned point: waits the
// driver makes on purpose (homing) are not stalls.
size_t cuttingStalls(const SimulatedMagician& sim, const std::vector<SentMove>& sent) {
    if (sent.empty()) return 0;
    double first = 1e300, last = -1e300;
    for (const SimulatedMagician::Executed& e : sim.executed()) {
        if (e.index < sent.front().index || e.index > sent.back().index) continue;
        first = std::min(first, e.finishedAt);
        last = std::max(last, e.finishedAt);
    }
    size_t n = 0;
    for (const SimulatedMagician::Stall& s : sim.stallLog())
        n += s.dry >= first && s.refill <= last;
    return n;
}

void merge(JobReport& total, const JobReport& part) {
    total.pointsSent += part.pointsSent;
    total.pointsExecuted += part.pointsExecuted;
    total.alarms.insert(total.alarms.end(), part.alarms.begin(), part.alarms.end());
    total.seconds += part.seconds;
    total.sent.insert(total.sent.end(), part.sent.begin(), part.sent.end());
    total.maxInFlight = std::max(total.maxInFlight, part.maxInFlight);
    total.hostStalls += part.hostStalls;
    total.endPoseErrorMm = std::max(total.endPoseErrorMm, part.endPoseErrorMm);
    total.reason = part.reason;
    total.message = part.message;
    total.robotStopped = part.robotStopped;
    total.resume = part.resume;
    if (part.lastExecutedMove >= 0) {
        total.lastLayer = part.lastLayer;
        total.lastExecutedMove = part.lastExecutedMove;
    }
}

int runSend(const std::vector<std::string>& argv) {
    const Args args(argv,
                    with({"--port", "--layer", "--max-speed", "--tool-offset", "--spindle-eio",
                          "--acceleration", "--resume-attempts", "--time-scale"},
                         kFaultOptions),
                    {"--simulate", "--json", "--allow-model-frame", "--allow-unchecked",
                     "--no-home", "--text-firmware", "--silent"});
    const std::string path = args.positional(0, "TRAJ.json");
    const bool simulate = args.flag("--simulate");
    if (simulate == bool(args.value("--port")))
        throw UsageError("give exactly one of --port DEV and --simulate");
    const Job job = readJob(path);
    SafetyLimits limits;
    limits.maxSpeedMmS = args.number("--max-speed", limits.maxSpeedMmS);
    limits.allowModelFrame = args.flag("--allow-model-frame");
    DriverOptions options;
    if (auto t = args.value("--tool-offset")) {
        const std::vector<double> v = parseNumberList(*t, "--tool-offset");
        if (v.size() != 3) throw UsageError("--tool-offset needs X,Y,Z");
        options.tool = ToolOffset{v[0], v[1], v[2]};
    }
    limits.arm.tool = options.tool;
    options.spindleEio = args.integer("--spindle-eio", options.spindleEio);
    if (options.spindleEio < 1 || options.spindleEio > 20)
        throw UsageError("--spindle-eio must be an EIO address 1..20");
    options.accelerationMmS2 = args.number("--acceleration", options.accelerationMmS2);
    if (!(options.accelerationMmS2 > 0)) throw UsageError("--acceleration must be positive");
    std::optional<int> layer;
    if (args.value("--layer")) {
        layer = args.integer("--layer", 1) - 1;
        if (*layer < 0) throw UsageError("--layer counts from 1");
    }
    const int resumeAttempts = args.integer("--resume-attempts", 0);
    if (!simulate && (args.value("--pose-noise") || args.value("--noise-seed")))
        throw UsageError("--pose-noise and --noise-seed are the simulated arm's: use --simulate");
    // Without a scale the simulated arm runs as fast as it can be computed.
    std::optional<double> timeScale;
    if (args.value("--time-scale")) {
        if (!simulate) throw UsageError("--time-scale is the simulated arm's: use --simulate");
        timeScale = args.number("--time-scale", 1.0);
        if (!(*timeScale > 0)) throw UsageError("--time-scale must be positive");
    }

    // Only the path plan checked goes to the arm; the verification and the gate run on the
    // whole job before any port is opened.
    bool unchecked = false;
    try {
        verifyJob(job, options.tool, sha256Hex, path);
    } catch (const RobotError& e) {
        if (!args.flag("--allow-unchecked")) throw;
        unchecked = true;
        std::cerr << "veneerprep-cli robot send: WARNING: sending a path that is not the one plan "
                     "checked (--allow-unchecked, research use only): "
                  << e.what() << "\n";
    }
    const CheckedJob checked = checkJob(job, limits, layer);

    std::unique_ptr<SimulatedMagician> sim;
    std::unique_ptr<Transport> link;
    if (simulate) {
        sim = std::make_unique<SimulatedMagician>(simulatorOptions(args));
        if (timeScale)
            link = std::make_unique<PacedSimulatedPort>(*sim, *timeScale);
        else
            link = std::make_unique<SimulatedPort>(*sim);
        // The runner's reached checks allow the arm's simulated repeatability.
        options.poseToleranceMm = sim->options().poseNoiseMm;
    } else {
        link = std::make_unique<SerialPort>(*args.value("--port"));
    }
    Magician robot(*link, options);
    const bool json = args.flag("--json");
    const auto wallStart = std::chrono::steady_clock::now();
    const DeviceInfo info = robot.connect();
    if (!json)
        std::cerr << "connected: " << info.name << " " << int(info.version.major) << "."
                  << int(info.version.minor) << "." << int(info.version.revision) << " on "
                  << link->name() << (sim ? simulatedText(*sim) : "") << ", " << checked.points()
                  << " points in " << checked.layers.size() << " layer(s)"
                  << (unchecked ? ", UNCHECKED" : "") << "\n";
    if (!args.flag("--no-home")) {
        // An arm left in a cut (an earlier run stopped there) comes out straight up before
        // HOME's joint move (docs/method.md §47).
        liftOutOfCut(robot, checked.envelope.max[2], moveLimits(checked, false));
        robot.home();
    }
    int lastShown = -1;
    // On a terminal the progress line redraws in place; in a log, one line per 10 %.
    const bool terminal = isatty(STDERR_FILENO);
    const int stepPercent = terminal ? 1 : 10;
    const ProgressCallback progress = [&](const Progress& p) {
        const int percent = int(100 * p.pointsDone / std::max<size_t>(1, p.pointsTotal));
        if (!json && percent / stepPercent != lastShown / stepPercent) {
            std::cerr << (terminal ? "\r" : "") << "layer " << p.layer << "/" << p.layerCount
                      << ": " << p.pointsDone << "/" << p.pointsTotal << " points (" << percent
                      << " %)" << (terminal ? "" : "\n") << std::flush;
            lastShown = percent;
        }
        return true;
    };
    JobReport total = runJob(robot, checked, progress);
    int resumes = 0;
    for (; resumes < resumeAttempts && total.reason == StopReason::LinkLost && total.robotStopped &&
           total.resume;
         ++resumes) {
        if (!json) std::cerr << "\n" << total.message << "\nresuming after re-homing\n";
        robot.connect();
        merge(total, resumeJob(robot, checked, *total.resume, progress));
    }
    if (!json) std::cerr << "\n";

    const double poseError =
        sim ? simulatedPoseError(*sim, checked, total.sent) : total.endPoseErrorMm;
    const bool completed = total.reason == StopReason::Completed;
    if (json) {
        nlohmann::json j;
        // What the figures are of: a simulated arm's are no accuracy of the real one.
        j["simulated"] = bool(sim);
        if (sim) {
            j["pose_noise_mm"] = sim->options().poseNoiseMm;
            // On the simulator's own clock, whatever the --time-scale: the link's clock is it.
            j["simulated_seconds"] = total.seconds;
        }
        j["points_sent"] = total.pointsSent;
        j["points_executed"] = total.pointsExecuted;
        j["alarms"] = alarmNames(total.alarms);
        j["seconds"] = total.seconds;
        j["max_pose_error_mm"] = poseError;
        j["completed"] = completed;
        j["unchecked"] = unchecked;
        j["stop_reason"] = stopReasonName(total.reason);
        if (!completed) j["message"] = total.message;
        if (total.lastExecutedMove >= 0)
            j["last_executed_point"] = {{"layer", total.lastLayer + 1},
                                        {"point", total.lastExecutedMove + 1}};
        j["max_in_flight"] = total.maxInFlight;
        j["resumes"] = resumes;
        j["stalls"] = sim ? cuttingStalls(*sim, total.sent) : total.hostStalls;
        if (sim) j["queue_overflows"] = sim->stats().overflows;
        std::cout << j.dump() << "\n";
    } else {
        std::cout << std::fixed << std::setprecision(4) << stopReasonName(total.reason) << ": "
                  << total.pointsExecuted << " of " << total.pointsSent
                  << " points sent executed in " << std::setprecision(1) << total.seconds
                  << " s, max pose error " << std::setprecision(4) << poseError << " mm"
                  << (sim ? simulatedText(*sim) : "") << "\n";
        // A simulated arm without --time-scale runs as fast as it computes: say so, so its
        // seconds are not read as the wall time the send took.
        if (sim && !timeScale)
            std::cout << std::setprecision(2) << "  the simulated arm's " << total.seconds
                      << " s ran in "
                      << std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart)
                             .count()
                      << " s (faster than real time; --time-scale 1 runs it at the arm's pace)\n";
        if (!completed) std::cout << total.message << "\n";
    }
    if (!completed) {
        if (!json) std::cerr << "veneerprep-cli robot send: the job did not complete\n";
        return 1;
    }
    return 0;
}

}  // namespace

int runRobot(const CommandArgs& args) {
    if (args.empty()) throw UsageError("missing verb: ports, pose, simulate or send");
    const std::string verb = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (verb == "ports") return runPorts(rest);
    if (verb == "pose") return runPose(rest);
    if (verb == "simulate") return runSimulate(rest);
    if (verb == "send") return runSend(rest);
    throw UsageError("unknown verb '" + verb + "': ports, pose, simulate or send");
}

}  // namespace vp::cli
