// veneerprep-cli: the VeneerPrep core on the command line, no GUI.
// This is the one place where the CLI turns errors into user messages.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "mesh/errors.h"

namespace {

struct Command {
    const char* name;
    const char* usage;
    int (*run)(const vp::cli::CommandArgs&);
};

const Command kCommands[] = {
    {"info", "info MESH [--json]", vp::cli::runInfo},
    {"simplify", "simplify IN -o OUT (--faces N | --max-error MM) [--json]", vp::cli::runSimplify},
    {"accuracy",
     "accuracy --theoretical FEATURES.csv --measured MEAS.csv [--confidence 0.95] [--json]",
     vp::cli::runAccuracy},
    {"features", "features PREP_LAYER.ply -o FEATURES.csv [--cervical X,Y,Z] [--json]",
     vp::cli::runFeatures},
    {"plan",
     "plan MESH --margin POINTS.csv [--layers D1,D2,...] [--margin-type shoulder|chamfer] "
     "[--bur-diameter MM] [--scallop MM] [--calibration CAL.json] [--neighbour MESH2] "
     "[--tool-offset X,Y,Z] [--insertion X,Y,Z] -o TRAJ.json [--json]",
     vp::cli::runPlan},
    {"robot",
     "robot ports [--json] | pose --port DEV [--json] | simulate [--time-scale S] [--seconds N]"
     " [faults] | send TRAJ.json (--port DEV | --simulate) [--layer N] [--json]",
     vp::cli::runRobot},
    {"segment",
     "segment MESH --margin POINTS.csv [--samples N] [--seed X,Y,Z] [-o REGIONS.ply] "
     "[--margin-out LINE.csv] [--json]",
     vp::cli::runSegment},
    {"prepare",
     "prepare MESH (--margin POINTS.csv | --regions REGIONS.ply) [--depth MM | --layers D1,D2,...] "
     "[--profile C,M,I] [--margin-type shoulder|chamfer] [--bur-diameter MM] [--enamel C,M,I] "
     "[--depth-by-enamel RESERVE_MM] [-o PREFIX] [--json]",
     vp::cli::runPrepare},
    {"render",
     "render MESH -o OUT.png [--width W --height H] [--view labial|incisal|mesial|distal]\n"
     "      [--points CSV] [--polyline CSV] [--transparency T] [--feed-axis] [--tooth FDI]",
     vp::cli::runRender},
    {"simulate",
     "simulate MESH --margin POINTS.csv [--layers D1,D2,...] [--profile C,M,I] "
     "[--margin-type shoulder|chamfer] [--bur-diameter MM] [--scallop MM] [--speed MM_S] "
     "[--insertion X,Y,Z] [--trajectory TRAJ.json [--calibration CAL.json]] [--resolution MM] "
     "[--tolerance MM] "
     "-o PREFIX [--json]",
     vp::cli::runSimulateCut},
    {"compare",
     "compare AFTER_SCAN --scan MESH --margin POINTS.csv [--layers D1,D2,... --layer K | "
     "--depth MM] [--profile C,M,I] [--margin-type shoulder|chamfer] [--bur-diameter MM] "
     "[--scallop MM] [--speed MM_S] [--pairs PAIRS.json] [--tolerance MM] [--predicted CUT.stl] "
     "[-o DEVIATION.ply] [--touch-up TRAJ.json [--calibration CAL.json] [--tool-offset X,Y,Z]] "
     "[--neighbour MESH2] [--json]",
     vp::cli::runCompare},
    {"pick", "pick MESH --pixel X,Y [--width W --height H] [--view VIEW] [--tooth FDI] [--json]",
     vp::cli::runPick},
    {"propose-margin",
     "propose-margin MESH [--tooth FDI] [--click X,Y,Z] [--cervical-offset MM] "
     "[--incisal-offset MM] [--proximal-turn DEG] -o POINTS.csv [--json]",
     vp::cli::runProposeMargin},
    {"undercuts",
     "undercuts MESH --margin POINTS.csv [--depth MM | --layers D1,D2,...] [--profile C,M,I] "
     "[--margin-type shoulder|chamfer] [--bur-diameter MM] [--insertion X,Y,Z] [--band MM] "
     "-o MAP.ply [--json]",
     vp::cli::runUndercuts},
    {"check",
     "check MESH --margin POINTS.csv [--depth MM | --layers D1,D2,...] [--profile C,M,I] "
     "[--margin-type shoulder|chamfer] [--bur-diameter MM] [--scallop MM] [--neighbour MESH2] "
     "[--insertion X,Y,Z] [--material feldspathic|lithium-disilicate] [--enamel C,M,I] "
     "[--enamel-reserve MM] [--json]",
     vp::cli::runCheck},
};

void printUsage(std::ostream& out) {
    out << "usage: veneerprep-cli COMMAND ...\n";
    for (const Command& c : kCommands) out << "  veneerprep-cli " << c.usage << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
        printUsage(argc < 2 ? std::cerr : std::cout);
        return argc < 2 ? 2 : 0;
    }
    const std::string name = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    for (const Command& c : kCommands) {
        if (name != c.name) continue;
        try {
            return c.run(args);
        } catch (const vp::cli::UsageError& e) {
            std::cerr << "veneerprep-cli " << name << ": " << e.what() << "\nusage: veneerprep-cli "
                      << c.usage << "\n";
            return 2;
        } catch (const vp::CancelledError& e) {
            std::cerr << "veneerprep-cli " << name << ": " << e.what() << "\n";
            return 130;
        } catch (const std::bad_alloc&) {
            std::cerr << "veneerprep-cli " << name << ": error: out of memory\n";
            return 1;
        } catch (const std::exception& e) {
            std::cerr << "veneerprep-cli " << name << ": error: " << e.what() << "\n";
            return 1;
        }
    }
    std::cerr << "veneerprep-cli: unknown command '" << name << "'\n";
    printUsage(std::cerr);
    return 2;
}
