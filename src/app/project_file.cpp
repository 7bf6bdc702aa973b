#include "project_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "base64.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormatName = "veneerprep-project";
/// Coordinates beyond ±10 m are no tooth scan: a hostile or corrupt file.
constexpr double kMaxCoordinateMm = 1e4;
/// More than this many margin points or calibration pairs, or layers, is no design.
constexpr size_t kMaxPoints = 100000;
constexpr size_t kMaxLayers = 64;

json point(const Vec3& p) {
    return json::array({p.x(), p.y(), p.z()});
}

// Reads members of the parsed file, throwing IoError(file, "/json/pointer: what").
class Reader {
  public:
    explicit Reader(const std::string& file) : file_(file) {}

    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw IoError(file_, (where.empty() ? std::string("/") : where) + ": " + what);
    }

    const json& member(const json& object, const std::string& where, const char* key) const {
        if (!object.is_object()) fail(where, "expected an object");
        const auto it = object.find(key);
        if (it == object.end()) fail(where, std::string("the member \"") + key + "\" is missing");
        return *it;
    }

    const json* optionalMember(const json& object, const char* key) const {
        const auto it = object.find(key);
        return it == object.end() ? nullptr : &*it;
    }

    const json& array(const json& value, const std::string& where, size_t maxSize) const {
        if (!value.is_array()) fail(where, "expected an array, got " + describe(value));
        if (value.size() > maxSize)
            fail(where, std::to_string(value.size()) + " entries, more than the " +
                            std::to_string(maxSize) + " a design can have");
        return value;
    }

    double number(const json& value, const std::string& where, double low, double high) const {
        if (!value.is_number()) fail(where, "expected a number, got " + describe(value));
        const double v = value.get<double>();
        if (!std::isfinite(v)) fail(where, "the number is not finite");
        if (v < low || v > high)
            fail(where, "the number " + value.dump() + " is outside [" + shortest(low) + ", " +
                            shortest(high) + "]");
        return v;
    }

    Vec3 point(const json& value, const std::string& where) const {
        const json& xyz = array(value, where, 3);
        if (xyz.size() != 3) fail(where, "expected three coordinates [x, y, z] in mm");
        Vec3 p;
        for (int k = 0; k < 3; ++k)
            p[k] = number(xyz[k], where + "/" + std::to_string(k), -kMaxCoordinateMm,
                          kMaxCoordinateMm);
        return p;
    }

    std::string string(const json& value, const std::string& where) const {
        if (!value.is_string()) fail(where, "expected a string, got " + describe(value));
        return value.get<std::string>();
    }

    /// A whole number in [0, high].
    long long count(const json& value, const std::string& where, double high) const {
        if (!value.is_number_unsigned() && !value.is_number_integer())
            fail(where, "expected a whole number, got " + describe(value));
        return (long long)number(value, where, 0, high);
    }

    bool boolean(const json& value, const std::string& where) const {
        if (!value.is_boolean()) fail(where, "expected true or false, got " + describe(value));
        return value.get<bool>();
    }

  private:
    static std::string describe(const json& value) {
        const std::string text = value.dump();
        return std::string(value.type_name()) + " " +
               (text.size() > 40 ? text.substr(0, 40) + "..." : text);
    }
    static std::string shortest(double v) { return json(v).dump(); }

    const std::string& file_;
};

// A file the project names, relative to the project when both lie under one root, so a folder
// moved as a whole (a USB stick, another machine) keeps working.
std::string pathFromProject(const std::string& file, const std::string& projectPath) {
    const fs::path path(file);
    const fs::path directory = fs::absolute(projectPath).parent_path();
    std::error_code ec;
    const fs::path relative = fs::relative(path, directory, ec);
    return (!ec && !relative.empty() && path.root_path() == directory.root_path() ? relative : path)
        .generic_string();
}

// A path the project holds, taken from the project's directory when relative.
std::string pathInProject(const std::string& path, const std::string& projectPath) {
    fs::path file(path);
    if (file.is_relative()) file = fs::absolute(projectPath).parent_path() / file;
    return file.lexically_normal().string();
}

std::string extensionOf(const std::string& name) {
    std::string ext = fs::path(name).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

void parseScan(const Reader& in, const json& scan, const std::string& projectPath,
               DesignProject& project) {
    if (const json* embedded = in.optionalMember(scan, "embedded")) {
        project.scanName =
            in.string(in.member(*embedded, "/scan/embedded", "name"), "/scan/embedded/name");
        const std::string ext = extensionOf(project.scanName);
        if (ext != ".stl" && ext != ".ply" && ext != ".obj")
            in.fail("/scan/embedded/name",
                    "the scan '" + project.scanName + "' is not .stl, .ply or .obj");
        const std::string text =
            in.string(in.member(*embedded, "/scan/embedded", "base64"), "/scan/embedded/base64");
        size_t bad = 0;
        if (!decodeBase64(text, project.embeddedScan, bad))
            in.fail("/scan/embedded/base64", "not base64 at character " + std::to_string(bad) +
                                                 " of " + std::to_string(text.size()));
        if (project.embeddedScan.empty()) in.fail("/scan/embedded/base64", "the scan is empty");
        return;
    }
    const std::string path = in.string(in.member(scan, "/scan", "path"), "/scan/path");
    if (path.empty()) in.fail("/scan/path", "the scan path is empty");
    project.scanPath = pathInProject(path, projectPath);
    const json* name = in.optionalMember(scan, "name");
    project.scanName =
        name ? in.string(*name, "/scan/name") : fs::path(project.scanPath).filename().string();
}

void parseDesign(const Reader& in, const json& root, DesignProject& project) {
    const json& fdi = in.member(in.member(root, "", "tooth"), "/tooth", "fdi");
    if (!fdi.is_number_integer()) in.fail("/tooth/fdi", "expected an FDI number such as 11");
    const auto tooth = fdi.get<long long>();
    const long long quadrant = tooth / 10, number = tooth % 10;
    if (quadrant < 1 || quadrant > 8 || number < 1 || number > (quadrant <= 4 ? 8 : 5))
        in.fail("/tooth/fdi", "FDI tooth number " + fdi.dump() + " does not exist");
    project.fdiTooth = int(tooth);

    const json& margin = in.member(root, "", "margin");
    const json& points =
        in.array(in.member(margin, "/margin", "points"), "/margin/points", kMaxPoints);
    project.marginPoints.clear();
    for (size_t k = 0; k < points.size(); ++k)
        project.marginPoints.push_back(in.point(points[k], "/margin/points/" + std::to_string(k)));
    project.flipped = in.boolean(in.member(margin, "/margin", "flipped"), "/margin/flipped");

    const json& depth = in.member(root, "", "depth");
    project.depthMm = in.number(in.member(depth, "/depth", "shownMm"), "/depth/shownMm",
                                kMinDepthMm, kMaxDepthMm);
    project.zoneWeights.reset();
    if (const json* weights = in.optionalMember(depth, "zoneWeights")) {
        const json& w = in.array(*weights, "/depth/zoneWeights", 3);
        if (w.size() != 3)
            in.fail("/depth/zoneWeights", "expected three weights [cervical, middle, incisal]");
        std::array<double, 3> zones;
        for (int k = 0; k < 3; ++k)
            zones[k] = in.number(w[k], "/depth/zoneWeights/" + std::to_string(k), 1e-3, 1e3);
        project.zoneWeights = zones;
    }
    project.depthByEnamelMm.reset();
    if (const json* reserve = in.optionalMember(depth, "byEnamelReserveMm")) {
        if (project.zoneWeights)
            in.fail("/depth/byEnamelReserveMm",
                    "depth by enamel and the three-zone profile (zoneWeights) exclude each other");
        project.depthByEnamelMm = in.number(*reserve, "/depth/byEnamelReserveMm", 0.0, 1.0);
    }

    const json& layers = in.array(in.member(root, "", "layersMm"), "/layersMm", kMaxLayers);
    if (layers.empty()) in.fail("/layersMm", "a design has at least one layer");
    project.layersMm.clear();
    for (size_t k = 0; k < layers.size(); ++k)
        project.layersMm.push_back(
            in.number(layers[k], "/layersMm/" + std::to_string(k), kMinDepthMm, kMaxDepthMm));
}

ScanIdentity parseCalibrationScan(const Reader& in, const json& scan) {
    const std::string where = "/calibration/scan";
    ScanIdentity identity;
    identity.name = in.string(in.member(scan, where, "name"), where + "/name");
    for (const auto& [key, count] : {std::pair<const char*, int*>{"vertices", &identity.vertices},
                                     {"faces", &identity.faces}}) {
        const json& value = in.member(scan, where, key);
        if (!value.is_number_unsigned())
            in.fail(where + "/" + key, std::string("expected a count of the scan's ") + key);
        *count = int(in.number(value, where + "/" + key, 0, 2147483647.0));
    }
    identity.checksum = in.string(in.member(scan, where, "checksum"), where + "/checksum");
    const std::string problem = scanIdentityProblem(identity);
    if (!problem.empty()) in.fail(where, problem);
    return identity;
}

void parsePlanAndCalibration(const Reader& in, const json& root, DesignProject& project) {
    const json& plan = in.member(root, "", "plan");
    project.plan.plan.bur.diameterMm =
        in.number(in.member(plan, "/plan", "burDiameterMm"), "/plan/burDiameterMm", 0.1, 10.0);
    project.plan.plan.scallopMm =
        in.number(in.member(plan, "/plan", "scallopMm"), "/plan/scallopMm", 1e-4, 1.0);
    project.plan.plan.speedMmS =
        in.number(in.member(plan, "/plan", "speedMmS"), "/plan/speedMmS", 0.1, 200.0);
    const std::string margin = in.string(in.member(plan, "/plan", "margin"), "/plan/margin");
    if (margin != "shoulder" && margin != "chamfer")
        in.fail("/plan/margin", "expected \"shoulder\" or \"chamfer\", got \"" + margin + "\"");
    project.plan.marginProfile =
        margin == "chamfer" ? MarginProfile::Chamfer : MarginProfile::Shoulder;

    const json& pairs =
        in.array(in.member(in.member(root, "", "calibration"), "/calibration", "pairs"),
                 "/calibration/pairs", kMaxPoints);
    project.calibration.clear();
    for (size_t k = 0; k < pairs.size(); ++k) {
        const std::string where = "/calibration/pairs/" + std::to_string(k);
        project.calibration.push_back(
            {in.point(in.member(pairs[k], where, "model"), where + "/model"),
             in.point(in.member(pairs[k], where, "robot"), where + "/robot")});
    }
    if (const json* scan = in.optionalMember(in.member(root, "", "calibration"), "scan"))
        project.calibrationScan = parseCalibrationScan(in, *scan);
    if (const json* savedAs = in.optionalMember(root, "savedAs"))
        project.savedAs = in.string(*savedAs, "/savedAs");
}

void parseCase(const Reader& in, const json& root, DesignProject& project) {
    const json* fields = in.optionalMember(root, "case");
    if (!fields) return;
    if (!fields->is_object()) in.fail("/case", "expected an object");
    CaseFields& c = project.caseFields;
    for (const auto& [key, field] : {std::pair<const char*, std::string*>{"patient", &c.patient},
                                     {"patientId", &c.patientId},
                                     {"dentist", &c.dentist},
                                     {"reference", &c.reference},
                                     {"notes", &c.notes}})
        if (const json* value = in.optionalMember(*fields, key))
            *field = in.string(*value, std::string("/case/") + key);
}

std::vector<NamedPoint> parseNamedPoints(const Reader& in, const json& points,
                                         const std::string& where) {
    std::vector<NamedPoint> named;
    const json& list = in.array(points, where, kMaxPoints);
    for (size_t k = 0; k < list.size(); ++k) {
        const std::string at = where + "/" + std::to_string(k);
        named.push_back({in.string(in.member(list[k], at, "point"), at + "/point"),
                         in.point(in.member(list[k], at, "model"), at + "/model"), 0});
    }
    return named;
}

void parseMeasurements(const Reader& in, const json& root, DesignProject& project) {
    const json* m = in.optionalMember(root, "measurements");
    if (!m) return;
    const std::string where = "/measurements";
    MeasurementRecord& record = project.measurements;
    record.layer = int(in.count(in.member(*m, where, "layer"), where + "/layer", kMaxLayers - 1));
    record.repetitions =
        int(in.count(in.member(*m, where, "repetitions"), where + "/repetitions", 1000));
    record.featurePoints =
        parseNamedPoints(in, in.member(*m, where, "featurePoints"), where + "/featurePoints");
    const json& poses = in.member(*m, where, "poses");
    record.poses = parseNamedPoints(in, poses, where + "/poses");
    for (size_t k = 0; k < poses.size(); ++k) {
        const std::string at = where + "/poses/" + std::to_string(k);
        const bool known =
            std::any_of(record.featurePoints.begin(), record.featurePoints.end(),
                        [&](const NamedPoint& f) { return f.name == record.poses[k].name; });
        if (!known)
            in.fail(at + "/point",
                    "the point \"" + record.poses[k].name + "\" is none of the feature points");
        PoseSource source;
        source.simulated = in.boolean(in.member(poses[k], at, "simulated"), at + "/simulated");
        source.poseNoiseMm =
            in.number(in.member(poses[k], at, "poseNoiseMm"), at + "/poseNoiseMm", 0, 100);
        record.sources.push_back(source);
    }
}

RunEvent parseRunEvent(const Reader& in, const json& e, const std::string& at) {
    RunEvent event;
    const std::string name = in.string(in.member(e, at, "event"), at + "/event");
    const std::optional<RunEventKind> kind = runEventKind(name);
    if (!kind) in.fail(at + "/event", "unknown run event \"" + name + "\"");
    event.kind = *kind;
    event.timeUtc = in.string(in.member(e, at, "time"), at + "/time");
    const json& layer = in.member(e, at, "layer");
    event.layer = layer.is_number_integer() && layer.get<long long>() == -1
                      ? -1
                      : int(in.count(layer, at + "/layer", kMaxLayers - 1));
    event.depthMm = in.number(in.member(e, at, "depthMm"), at + "/depthMm", 0, kMaxDepthMm);
    event.point = size_t(in.count(in.member(e, at, "point"), at + "/point", 1e9));
    event.pointsExecuted =
        size_t(in.count(in.member(e, at, "pointsExecuted"), at + "/pointsExecuted", 1e9));
    event.armSeconds = in.number(in.member(e, at, "armSeconds"), at + "/armSeconds", 0, 1e7);
    event.detail = in.string(in.member(e, at, "detail"), at + "/detail");
    return event;
}

void parseRuns(const Reader& in, const json& root, DesignProject& project) {
    const json* runs = in.optionalMember(root, "runs");
    if (!runs) return;
    const json& list = in.array(*runs, "/runs", kMaxPoints);
    for (size_t r = 0; r < list.size(); ++r) {
        const std::string at = "/runs/" + std::to_string(r);
        RunRecord run;
        run.startedUtc = in.string(in.member(list[r], at, "started"), at + "/started");
        run.simulated = in.boolean(in.member(list[r], at, "simulated"), at + "/simulated");
        run.robot = in.string(in.member(list[r], at, "robot"), at + "/robot");
        const json& layers =
            in.array(in.member(list[r], at, "layersMm"), at + "/layersMm", kMaxLayers);
        for (size_t k = 0; k < layers.size(); ++k)
            run.layersMm.push_back(in.number(layers[k], at + "/layersMm/" + std::to_string(k),
                                             kMinDepthMm, kMaxDepthMm));
        const json& events = in.array(in.member(list[r], at, "events"), at + "/events", kMaxPoints);
        for (size_t k = 0; k < events.size(); ++k)
            run.events.push_back(parseRunEvent(in, events[k], at + "/events/" + std::to_string(k)));
        project.runs.push_back(std::move(run));
    }
}

json namedPoints(const std::vector<NamedPoint>& points) {
    json list = json::array();
    for (const NamedPoint& p : points)
        list.push_back({{"point", p.name}, {"model", point(p.position)}});
    return list;
}

json measurementsJson(const MeasurementRecord& m) {
    json poses = namedPoints(m.poses);
    for (size_t k = 0; k < m.poses.size(); ++k) {
        const PoseSource source = k < m.sources.size() ? m.sources[k] : PoseSource{};
        poses[k]["simulated"] = source.simulated;
        poses[k]["poseNoiseMm"] = source.poseNoiseMm;
    }
    return {{"layer", m.layer},
            {"repetitions", m.repetitions},
            {"featurePoints", namedPoints(m.featurePoints)},
            {"poses", poses}};
}

json runsJson(const std::vector<RunRecord>& runs) {
    json list = json::array();
    for (const RunRecord& run : runs) {
        json events = json::array();
        for (const RunEvent& e : run.events)
            events.push_back({{"event", runEventName(e.kind)},
                              {"time", e.timeUtc},
                              {"layer", e.layer},
                              {"depthMm", e.depthMm},
                              {"point", e.point},
                              {"pointsExecuted", e.pointsExecuted},
                              {"armSeconds", e.armSeconds},
                              {"detail", e.detail}});
        list.push_back({{"started", run.startedUtc},
                        {"simulated", run.simulated},
                        {"robot", run.robot},
                        {"layersMm", run.layersMm},
                        {"events", events}});
    }
    return list;
}

// The insertion axis's tilts (docs/method.md §31), each within ±kMaxInsertionTiltDeg;
// absent (a project of an older VeneerPrep): the feed direction.
void parseInsertion(const Reader& in, const json& root, DesignProject& project) {
    project.insertion = {};
    const json* insertion = in.optionalMember(root, "insertion");
    if (!insertion) return;
    project.insertion.mesialDeg =
        in.number(in.member(*insertion, "/insertion", "mesialDeg"), "/insertion/mesialDeg",
                  -kMaxInsertionTiltDeg, kMaxInsertionTiltDeg);
    project.insertion.incisalDeg =
        in.number(in.member(*insertion, "/insertion", "incisalDeg"), "/insertion/incisalDeg",
                  -kMaxInsertionTiltDeg, kMaxInsertionTiltDeg);
}

// The enamel model (docs/method.md §28) and the scorecard's material (§29); absent (a project
// of an older VeneerPrep): the defaults.
void parseGuidance(const Reader& in, const json& root, DesignProject& project) {
    project.enamel = {};
    if (const json* enamel = in.optionalMember(root, "enamel")) {
        const json& thirds =
            in.array(in.member(*enamel, "/enamel", "thirdsMm"), "/enamel/thirdsMm", 3);
        if (thirds.size() != 3)
            in.fail("/enamel/thirdsMm", "expected three thicknesses [cervical, middle, incisal]");
        for (int k = 0; k < 3; ++k) {
            const std::string where = "/enamel/thirdsMm/" + std::to_string(k);
            project.enamel.thirdsMm[k] = in.number(thirds[k], where, 0.0, 3.0);
            if (project.enamel.thirdsMm[k] <= 0.0)
                in.fail(where, "an enamel thickness must be above 0 mm");
        }
    }
    project.material = materialPresets().front().name;
    if (const json* material = in.optionalMember(root, "material")) {
        project.material = in.string(*material, "/material");
        std::string names;
        for (const MaterialPreset& m : materialPresets()) {
            if (m.name == project.material) return;
            names += (names.empty() ? "" : ", ") + m.name;
        }
        in.fail("/material",
                "no material preset " + material->dump() + " (the presets are " + names + ")");
    }
}

json figuresJson(const DeviationFigures& f) {
    return {{"maxMm", f.maxMm}, {"p95Mm", f.p95Mm}, {"areaMm2", f.areaMm2}};
}

json islandsJson(const std::vector<DeviationIsland>& islands) {
    json list = json::array();
    for (const DeviationIsland& i : islands)
        list.push_back(
            {{"centroid", point(i.centroid)}, {"areaMm2", i.areaMm2}, {"maxMm", i.maxMm}});
    return list;
}

json afterCutJson(const AfterCutRecord& r, const std::string& projectPath) {
    json transform = json::array();
    for (int i = 0; i < 3; ++i)
        transform.push_back({r.scanToDesign.rotation(i, 0), r.scanToDesign.rotation(i, 1),
                             r.scanToDesign.rotation(i, 2), r.scanToDesign.translation[i]});
    transform.push_back({0.0, 0.0, 0.0, 1.0});
    return {{"scan",
             {{"path", pathFromProject(r.afterScanPath, projectPath)},
              {"sha256", r.afterScanSha256},
              {"vertices", r.vertices},
              {"faces", r.faces}}},
            {"planSha256", r.planSha256},
            {"layer", r.layer},
            {"depthMm", r.depthMm},
            {"toleranceMm", r.toleranceMm},
            {"transform", transform},
            {"bandMm", r.bandMm},
            {"fit",
             {{"rmsMm", r.rmsMm},
              {"inlierFraction", r.inlierFraction},
              {"overlapMm2", r.overlapMm2},
              {"preparationCoverage", r.preparationCoverage}}},
            {"residual", figuresJson(r.residual)},
            {"overcut", figuresJson(r.overcut)},
            {"residualRegions", islandsJson(r.residualIslands)},
            {"overcutRegions", islandsJson(r.overcutIslands)}};
}

bool isSha256(const std::string& text) {
    return text.size() == 64 && std::all_of(text.begin(), text.end(), [](char c) {
               return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
           });
}

DeviationFigures parseFigures(const Reader& in, const json& f, const std::string& where) {
    DeviationFigures out;
    out.maxMm = in.number(in.member(f, where, "maxMm"), where + "/maxMm", 0, kMaxCoordinateMm);
    out.p95Mm = in.number(in.member(f, where, "p95Mm"), where + "/p95Mm", 0, kMaxCoordinateMm);
    out.areaMm2 = in.number(in.member(f, where, "areaMm2"), where + "/areaMm2", 0, 1e8);
    return out;
}

std::vector<DeviationIsland> parseIslands(const Reader& in, const json& list,
                                          const std::string& where) {
    std::vector<DeviationIsland> out;
    const json& islands = in.array(list, where, kMaxPoints);
    for (size_t k = 0; k < islands.size(); ++k) {
        const std::string at = where + "/" + std::to_string(k);
        DeviationIsland island;
        island.centroid = in.point(in.member(islands[k], at, "centroid"), at + "/centroid");
        island.areaMm2 = in.number(in.member(islands[k], at, "areaMm2"), at + "/areaMm2", 0, 1e8);
        island.maxMm =
            in.number(in.member(islands[k], at, "maxMm"), at + "/maxMm", 0, kMaxCoordinateMm);
        out.push_back(island);
    }
    return out;
}

// The transform after-scan → design as a 4 × 4 row-major matrix whose upper left 3 × 3 is a
// rotation (orthonormal to 1e-9, determinant +1) and whose last row is 0 0 0 1.
RigidTransform parseTransform(const Reader& in, const json& value, const std::string& where) {
    const json& rows = in.array(value, where, 4);
    if (rows.size() != 4) in.fail(where, "expected a 4 x 4 matrix (four rows of four numbers)");
    Eigen::Matrix4d m;
    for (int i = 0; i < 4; ++i) {
        const std::string row = where + "/" + std::to_string(i);
        const json& numbers = in.array(rows[size_t(i)], row, 4);
        if (numbers.size() != 4) in.fail(row, "expected four numbers");
        for (int j = 0; j < 4; ++j)
            m(i, j) = in.number(numbers[size_t(j)], row + "/" + std::to_string(j),
                                -kMaxCoordinateMm, kMaxCoordinateMm);
    }
    RigidTransform t;
    t.rotation = m.topLeftCorner<3, 3>();
    t.translation = m.topRightCorner<3, 1>();
    if (!(m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).isZero(0.0))
        in.fail(where + "/3", "the last row of a rigid transform is [0, 0, 0, 1]");
    if (!(t.rotation.transpose() * t.rotation - Eigen::Matrix3d::Identity()).isZero(1e-9) ||
        t.rotation.determinant() < 0.0)
        in.fail(where, "the upper left 3 x 3 is not a rotation");
    return t;
}

void parseAfterCut(const Reader& in, const json& root, const std::string& projectPath,
                   DesignProject& project) {
    const json* a = in.optionalMember(root, "afterCut");
    if (!a) return;
    const std::string where = "/afterCut";
    AfterCutRecord r;
    const json& scan = in.member(*a, where, "scan");
    const std::string path =
        in.string(in.member(scan, where + "/scan", "path"), where + "/scan/path");
    if (path.empty())
        in.fail(where + "/scan/path", "the path of the scan of the cut tooth is empty");
    r.afterScanPath = pathInProject(path, projectPath);
    r.afterScanSha256 =
        in.string(in.member(scan, where + "/scan", "sha256"), where + "/scan/sha256");
    if (!isSha256(r.afterScanSha256))
        in.fail(where + "/scan/sha256", "expected 64 lower-case hexadecimal digits");
    r.vertices = int(in.count(in.member(scan, where + "/scan", "vertices"),
                              where + "/scan/vertices", 2147483647.0));
    r.faces = int(
        in.count(in.member(scan, where + "/scan", "faces"), where + "/scan/faces", 2147483647.0));
    r.planSha256 = in.string(in.member(*a, where, "planSha256"), where + "/planSha256");
    if (!isSha256(r.planSha256))
        in.fail(where + "/planSha256", "expected 64 lower-case hexadecimal digits");
    r.layer = int(in.count(in.member(*a, where, "layer"), where + "/layer", kMaxLayers - 1));
    r.depthMm =
        in.number(in.member(*a, where, "depthMm"), where + "/depthMm", kMinDepthMm, kMaxDepthMm);
    r.toleranceMm =
        in.number(in.member(*a, where, "toleranceMm"), where + "/toleranceMm", 1e-6, 1.0);
    r.scanToDesign = parseTransform(in, in.member(*a, where, "transform"), where + "/transform");
    r.bandMm = in.number(in.member(*a, where, "bandMm"), where + "/bandMm", 0.0, 100.0);
    const json& fit = in.member(*a, where, "fit");
    const std::string f = where + "/fit";
    r.rmsMm = in.number(in.member(fit, f, "rmsMm"), f + "/rmsMm", 0.0, 100.0);
    r.inlierFraction =
        in.number(in.member(fit, f, "inlierFraction"), f + "/inlierFraction", 0.0, 1.0);
    r.overlapMm2 = in.number(in.member(fit, f, "overlapMm2"), f + "/overlapMm2", 0.0, 1e8);
    r.preparationCoverage =
        in.number(in.member(fit, f, "preparationCoverage"), f + "/preparationCoverage", 0.0, 1.0);
    r.residual = parseFigures(in, in.member(*a, where, "residual"), where + "/residual");
    r.overcut = parseFigures(in, in.member(*a, where, "overcut"), where + "/overcut");
    r.residualIslands =
        parseIslands(in, in.member(*a, where, "residualRegions"), where + "/residualRegions");
    r.overcutIslands =
        parseIslands(in, in.member(*a, where, "overcutRegions"), where + "/overcutRegions");
    project.afterCut = std::move(r);
}

}  // namespace

bool CaseFields::empty() const {
    return patient.empty() && patientId.empty() && dentist.empty() && reference.empty() &&
           notes.empty();
}

bool CaseFields::operator==(const CaseFields& o) const {
    return patient == o.patient && patientId == o.patientId && dentist == o.dentist &&
           reference == o.reference && notes == o.notes;
}

std::string projectToJson(const DesignProject& project, const std::string& projectPath,
                          bool embedScan) {
    json root;
    root["format"] = kFormatName;
    root["version"] = DesignProject::kFormatVersion;
    std::string embedded;
    if (embedScan || project.scanPath.empty()) {
        const std::string bytes =
            project.embeddedScan.empty() ? readFileBytes(project.scanPath) : project.embeddedScan;
        // Spliced in after dump(): the JSON writer would escape-check tens of MB byte by byte,
        // and base64 needs no escaping.
        root["scan"]["embedded"] = {{"name", project.scanName}, {"base64", ""}};
        embedded = encodeBase64(bytes);
    } else {
        root["scan"]["path"] = pathFromProject(project.scanPath, projectPath);
        root["scan"]["name"] = project.scanName;
    }
    root["tooth"]["fdi"] = project.fdiTooth;
    json points = json::array();
    for (const Vec3& p : project.marginPoints) points.push_back(point(p));
    root["margin"] = {{"points", points}, {"flipped", project.flipped}};
    root["depth"]["shownMm"] = project.depthMm;
    if (project.zoneWeights) root["depth"]["zoneWeights"] = *project.zoneWeights;
    if (project.depthByEnamelMm) root["depth"]["byEnamelReserveMm"] = *project.depthByEnamelMm;
    root["enamel"]["thirdsMm"] = project.enamel.thirdsMm;
    root["material"] = project.material;
    if (!project.insertion.isFeed())
        root["insertion"] = {{"mesialDeg", project.insertion.mesialDeg},
                             {"incisalDeg", project.insertion.incisalDeg}};
    root["layersMm"] = project.layersMm;
    root["plan"] = {
        {"burDiameterMm", project.plan.plan.bur.diameterMm},
        {"scallopMm", project.plan.plan.scallopMm},
        {"speedMmS", project.plan.plan.speedMmS},
        {"margin", project.plan.marginProfile == MarginProfile::Chamfer ? "chamfer" : "shoulder"}};
    json pairs = json::array();
    for (const PointPair& pair : project.calibration)
        pairs.push_back({{"model", point(pair.model)}, {"robot", point(pair.robot)}});
    root["calibration"]["pairs"] = pairs;
    if (const std::optional<ScanIdentity>& scan = project.calibrationScan)
        root["calibration"]["scan"] = {{"name", scan->name},
                                       {"vertices", scan->vertices},
                                       {"faces", scan->faces},
                                       {"checksum", scan->checksum}};
    if (!project.caseFields.empty()) {
        const CaseFields& c = project.caseFields;
        root["case"] = {{"patient", c.patient},
                        {"patientId", c.patientId},
                        {"dentist", c.dentist},
                        {"reference", c.reference},
                        {"notes", c.notes}};
    }
    if (!project.planSha256.empty()) root["planSha256"] = project.planSha256;
    if (!project.measurements.empty())
        root["measurements"] = measurementsJson(project.measurements);
    if (!project.runs.empty()) root["runs"] = runsJson(project.runs);
    if (project.afterCut) root["afterCut"] = afterCutJson(*project.afterCut, projectPath);
    if (!project.savedAs.empty()) root["savedAs"] = project.savedAs;
    std::string text = root.dump(1) + "\n";
    if (embedded.empty()) return text;
    // The only unescaped `"base64": ""` is the member itself (quotes in strings are \").
    const std::string member = "\"base64\": \"";
    const size_t at = text.find(member + "\"") + member.size();
    std::string out;
    out.reserve(text.size() + embedded.size());
    out.append(text, 0, at).append(embedded).append(text, at, std::string::npos);
    return out;
}

void writeProject(const std::string& path, const DesignProject& project, bool embedScan) {
    writeFileAtomically(path, projectToJson(project, path, embedScan));
}

DesignProject parseProject(std::string_view text, const std::string& projectPath) {
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        throw IoError(projectPath,
                      "not a project file: malformed JSON at byte " + std::to_string(e.byte));
    } catch (const json::exception&) {
        // A number beyond the range of a double (out_of_range 406): the lexer gives no offset,
        // and its own message is no sentence for the dentist.
        throw IoError(projectPath, "not a project file: a number is too large for a double");
    }
    const Reader in(projectPath);
    const json* format = root.is_object() ? in.optionalMember(root, "format") : nullptr;
    if (!format || *format != kFormatName)
        in.fail("/format", std::string("not a VeneerPrep project (expected \"format\": \"") +
                               kFormatName + "\")");
    const json& version = in.member(root, "", "version");
    if (!version.is_number_integer() ||
        version.get<long long>() < DesignProject::kOldestFormatVersion ||
        version.get<long long>() > DesignProject::kFormatVersion)
        in.fail("/version", "format version " + version.dump() +
                                " is not supported (this VeneerPrep reads versions " +
                                std::to_string(DesignProject::kOldestFormatVersion) + " to " +
                                std::to_string(DesignProject::kFormatVersion) + ")");
    DesignProject project;
    parseScan(in, in.member(root, "", "scan"), projectPath, project);
    parseDesign(in, root, project);
    parsePlanAndCalibration(in, root, project);
    parseCase(in, root, project);
    if (const json* digest = in.optionalMember(root, "planSha256"))
        project.planSha256 = in.string(*digest, "/planSha256");
    parseMeasurements(in, root, project);
    parseRuns(in, root, project);
    parseInsertion(in, root, project);
    parseGuidance(in, root, project);
    parseAfterCut(in, root, projectPath, project);
    return project;
}

DesignProject readProject(const std::string& path) {
    return parseProject(readFileBytes(path), path);
}

TriangleMesh loadProjectScan(const DesignProject& project, const std::string& projectPath) {
    if (!project.embeddedScan.empty()) {
        const std::string name = projectPath + " (embedded scan " + project.scanName + ")";
        const std::string ext = extensionOf(project.scanName);
        if (ext == ".stl") return parseStl(project.embeddedScan, name);
        if (ext == ".ply") return parsePly(project.embeddedScan, name);
        return parseObj(project.embeddedScan, name);
    }
    try {
        return readMesh(project.scanPath);
    } catch (const IoError& e) {
        throw IoError(projectPath,
                      "/scan/path: the scan cannot be opened: " + std::string(e.what()));
    }
}

}  // namespace vp
