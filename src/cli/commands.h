#pragma once
// One function per veneerprep-cli sub-command; each returns the process exit status and
// throws on error (main turns exceptions into the one-line message on stderr).

#include <string>
#include <vector>

namespace vp::cli {

using CommandArgs = std::vector<std::string>;

int runInfo(const CommandArgs& args);
int runAccuracy(const CommandArgs& args);
int runFeatures(const CommandArgs& args);
int runPlan(const CommandArgs& args);
int runRobot(const CommandArgs& args);
int runSegment(const CommandArgs& args);
int runPrepare(const CommandArgs& args);
int runRender(const CommandArgs& args);
int runPick(const CommandArgs& args);
int runSimplify(const CommandArgs& args);
int runProposeMargin(const CommandArgs& args);
int runUndercuts(const CommandArgs& args);
int runCheck(const CommandArgs& args);
int runSimulateCut(const CommandArgs& args);
int runCompare(const CommandArgs& args);

}  // namespace vp::cli
