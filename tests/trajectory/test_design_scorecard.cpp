// The design scorecard (docs/method.md §29) on the bundled fdi11 scan and its shipped margin:
// each line changes with what it checks.

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "design/margin_points.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "trajectory/design_scorecard.h"
#include "trajectory/preparation_path.h"

namespace vp {
namespace {

const std::string kStem = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11";

struct Design {
    ToothSurface surface{readMesh(kStem + ".stl")};
    std::vector<Vec3> points = readMarginPoints(kStem + ".margin.csv");
    SegmentedTooth tooth = segmentTooth(surface, points);
    std::vector<PreparationLayer> layers;
    ToolPath plan;

    explicit Design(const std::vector<double>& depths)
        : layers(prepareLayers(tooth, depths)), plan(planPreparationPath(layers, {})) {}

    ScorecardInputs inputs(const std::string& material = "feldspathic") const {
        ScorecardInputs in;
        in.scan = &surface;
        in.marginPoints = points;
        in.tooth = &tooth;
        in.layers = &layers;
        in.plan = &plan;
        in.insertion = preparationFeedAxis(layers.back().mesh, layers.back().regions);
        in.material = materialPreset(material);
        return in;
    }
};

std::map<std::string, ScorecardLine> byCheck(const Scorecard& card) {
    std::map<std::string, ScorecardLine> lines;
    for (const ScorecardLine& l : card.lines) lines[l.check] = l;
    return lines;
}

TEST(DesignScorecard, StudyLayersOnTheShippedMargin) {
    const Design design({0.15, 0.30, 0.45});
    const Scorecard card = designScorecard(design.inputs());
    const std::vector<std::string> order{"margin_smooth",
                                         "incisal_edge_distance",
                                         "cervical_line_distance",
                                         "depth_cervical",
                                         "depth_middle",
                                         "depth_incisal",
                                         "undercuts",
                                         "enamel",
                                         "plan_gouge",
                                         "plan_overcut",
                                         "plan_fit",
                                         "plan_coverage"};
    ASSERT_EQ(card.lines.size(), order.size());
    for (size_t i = 0; i < order.size(); ++i) EXPECT_EQ(card.lines[i].check, order[i]);
    auto lines = byCheck(card);
    EXPECT_EQ(lines["margin_smooth"].status, CheckStatus::Pass);
    EXPECT_LT(lines["margin_smooth"].value, lines["margin_smooth"].limit);
    EXPECT_GT(lines["incisal_edge_distance"].value, 0.0);
    EXPECT_GT(lines["cervical_line_distance"].value, 0.5);
    for (const char* zone : {"depth_cervical", "depth_middle", "depth_incisal"}) {
        EXPECT_EQ(lines[zone].status, CheckStatus::Pass) << zone;
        EXPECT_NEAR(lines[zone].value, 0.45, 1e-9) << zone;
        EXPECT_EQ(lines[zone].limit, 0.3);
    }
    EXPECT_EQ(lines["undercuts"].status, CheckStatus::Pass);
    // The study's 0.45 mm reaches dentin cervically (docs/method.md §28).
    EXPECT_EQ(lines["enamel"].status, CheckStatus::Fail);
    EXPECT_NEAR(lines["enamel"].value, -0.10, 0.005);
    for (const char* plan : {"plan_gouge", "plan_overcut", "plan_fit", "plan_coverage"})
        EXPECT_EQ(lines[plan].status, CheckStatus::Pass) << plan;
    EXPECT_EQ(card.overall(), CheckStatus::Fail);

    // Lithium disilicate needs 0.5 mm: every zone fails.
    lines = byCheck(designScorecard(design.inputs("lithium-disilicate")));
    for (const char* zone : {"depth_cervical", "depth_middle", "depth_incisal"})
        EXPECT_EQ(lines[zone].status, CheckStatus::Fail) << zone;

    // The insertion axis tilted 45° toward the incisal edge: undercuts.
    ScorecardInputs tilted = design.inputs();
    tilted.insertion = (tilted.insertion + Vec3(0.074, -0.448, -0.891)).normalized();
    lines = byCheck(designScorecard(tilted));
    EXPECT_EQ(lines["undercuts"].status, CheckStatus::Fail);
    EXPECT_GT(lines["undercuts"].value, 0.0);

    // No plan: the plan fails, saying why.
    ScorecardInputs unplanned = design.inputs();
    unplanned.plan = nullptr;
    unplanned.planError = "layer 1: the surface fit missed 0.01 mm";
    lines = byCheck(designScorecard(unplanned));
    EXPECT_EQ(lines["plan"].status, CheckStatus::Fail);
    EXPECT_NE(lines["plan"].note.find("surface fit"), std::string::npos);

    EXPECT_THROW(materialPreset("gold"), InvalidInputError);
}

TEST(DesignScorecard, ShallowLayersKeepTheEnamel) {
    const Design design({0.15, 0.25});
    const auto lines = byCheck(designScorecard(design.inputs()));
    EXPECT_EQ(lines.at("enamel").status, CheckStatus::Pass);
    EXPECT_NEAR(lines.at("enamel").value, 0.10, 0.005);
    // 0.25 mm is under the feldspathic 0.3 mm.
    EXPECT_EQ(lines.at("depth_middle").status, CheckStatus::Fail);
    EXPECT_NEAR(lines.at("depth_middle").value, 0.25, 1e-9);
    EXPECT_EQ(lines.count("simulated_cut"), 0u);  // no simulation: no line
}

TEST(DesignScorecard, TheSimulatedCutIsTheLastLine) {
    const Design design({0.15, 0.30});
    ScorecardInputs in = design.inputs();
    in.simulatedCut = SimulatedCutFigures{true, 0.24, 0.4, "cut past the margin at layer 0.30 mm"};
    Scorecard card = designScorecard(in);
    const ScorecardLine& line = card.lines.back();
    EXPECT_EQ(line.check, "simulated_cut");
    EXPECT_EQ(line.status, CheckStatus::Pass);
    EXPECT_DOUBLE_EQ(line.value, 0.24);
    EXPECT_DOUBLE_EQ(line.limit, 0.4);
    EXPECT_EQ(line.unit, "mm");
    EXPECT_EQ(line.note, "cut past the margin at layer 0.30 mm");
    EXPECT_NE(card.overall(), CheckStatus::Fail);  // the incisal distance warns (§29)
    in.simulatedCut = SimulatedCutFigures{false, 0.52, 0.4, "cut past the margin at layer 0.30 mm"};
    card = designScorecard(in);
    EXPECT_EQ(card.lines.back().status, CheckStatus::Fail);
    EXPECT_EQ(card.overall(), CheckStatus::Fail);
}

}  // namespace
}  // namespace vp
