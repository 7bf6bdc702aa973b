// Registration and deviation map of a scan of the cut tooth (docs/method.md §37–38, §43) next to
// Open3D 0.16's FPFH + RANSAC + point-to-plane ICP on the same inputs in the same run. The
// after-scan is made from the bundled fdi11 scan's 0.30 mm layer as the tests make it: the
// crown, a 0.08 mm bump and a 0.05 mm dip, every face split in four (74,520 faces), Gaussian
// noise of 0.01 mm per coordinate, moved by a known rigid motion (150° and 5° by default).
// Both fit it onto the untouched surface of the tooth's scan: ours on its faces, Open3D on its
// vertices with their normals. Printed per start: wall and CPU seconds, the recovered motion's
// error (rotation, degrees; the largest displacement of a scan vertex from where the true
// motion puts it, mm), the RMS over the untouched surface by one rule for both (§37's inliers)
// and each one's own figures, and the map's figures (the bump's height, the dip's depth).
//
//   compare_bench [--voxel MM] [--starts DEG,DEG,...] [--runs N]

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "after_cut_scans.h"
#include "bench_timer.h"
#include "compare_peers.h"
#include "design/vertex_normals.h"
#include "verify/after_cut_deviation.h"
#include "verify/scan_registration.h"
#include "verify/surface_patch.h"

namespace {

using namespace vp;
using namespace vp::test;
using Clock = std::chrono::steady_clock;

using vp::bench::Timer;

struct Seconds {
    double wall = 0.0, cpu = 0.0;
    static Seconds of(const Timer& t) { return {t.wallS(), t.cpuS()}; }
};

std::string text(double value, int digits) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << value;
    return s.str();
}

std::string wallCpu(const Seconds& s) {
    return text(s.wall, 3) + " s (CPU " + text(s.cpu, 3) + " s)";
}

// What one method made of one start.
struct Outcome {
    Seconds registration, map;
    double rotationErrorDeg = 0.0, displacementErrorMm = 0.0, rmsMm = 0.0;
    AfterCutDeviation deviation;
    std::string own;  // the method's own figures
};

// The largest distance between where the recovered and the true motion put the scan's vertices.
double largestDisplacementMm(const TriangleMesh& scan, const RigidTransform& recovered,
                             const RigidTransform& truth) {
    double worst = 0.0;
    for (const Vec3& p : scan.positions)
        worst = std::max(worst, (recovered.apply(p) - truth.apply(p)).norm());
    return worst;
}

// The RMS of §37 for any transform: over the scan's vertices whose closest point on the
// untouched surface is within 0.25 mm, not on its border, normals within about 45°.
double untouchedRmsMm(const TriangleMesh& registered, const SurfacePatch& untouched) {
    const std::vector<Vec3> normals = angleAreaWeightedNormals(registered);
    double sum = 0.0;
    int n = 0;
    for (int v = 0; v < registered.vertexCount(); ++v) {
        const PatchPoint m = untouched.closest(registered.positions[v]);
        if (m.onBorder || m.distanceMm > 0.25 || normals[v].dot(m.normal) < 0.7) continue;
        sum += m.distanceMm * m.distanceMm;
        ++n;
    }
    return n ? std::sqrt(sum / n) : INFINITY;
}

// The map of the scan moved by `T` into the design's frame, timed, and the errors of T.
void measure(const Design& d, const TriangleMesh& scan, const RigidTransform& T,
             const RigidTransform& truth, const SurfacePatch& untouched, Outcome& out) {
    const Timer t;
    const TriangleMesh registered = moved(scan, T);
    out.deviation = measureAfterCut(registered, d.layer, 0.02);
    out.map = Seconds::of(t);
    out.rotationErrorDeg = angleBetween(T.rotation, truth.rotation);
    out.displacementErrorMm = largestDisplacementMm(scan, T, truth);
    out.rmsMm = untouchedRmsMm(registered, untouched);
}

Outcome ours(const Design& d, const TriangleMesh& scan, const RigidTransform& truth,
             const SurfacePatch& untouched) {
    Outcome out;
    const Timer t;
    const ScanRegistration r = registerAfterScan(scan, d.target());
    out.registration = Seconds::of(t);
    measure(d, scan, r.scanToDesign, truth, untouched, out);
    out.own = "RMS " + text(r.rmsMm, 4) + " mm, inliers " + text(r.inlierFraction, 3) +
              ", overlap " + text(r.overlapMm2, 1) + " mm², " + std::to_string(r.candidatesTried) +
              " candidates";
    return out;
}

bench::OrientedPoints verticesOf(const TriangleMesh& mesh) {
    return {mesh.positions, angleAreaWeightedNormals(mesh)};
}

Outcome open3d(const Design& d, const TriangleMesh& scan, const RigidTransform& truth,
               const SurfacePatch& untouched, const bench::Open3dOptions& options) {
    // The same surfaces as ours: the after-scan's vertices, the untouched surface's vertices,
    // each with its mesh's normals (Open3D re-estimates them on the thinned clouds).
    const bench::OrientedPoints source = verticesOf(scan), target = verticesOf(untouched.mesh());
    Outcome out;
    const Timer t;
    const bench::Open3dResult r = bench::open3dRegistration(source, target, options);
    out.registration = Seconds::of(t);
    measure(d, scan, {r.rotation, r.translation}, truth, untouched, out);
    out.own = "inlier RMSE " + text(r.inlierRmseMm, 4) + " mm, fitness " + text(r.fitness, 3) +
              "; global " + text(r.globalSeconds, 3) + " s, ICP " + text(r.icpSeconds, 3) + " s";
    return out;
}

void print(const std::string& name, const Outcome& o, const BumpAndDip& b) {
    const Seconds total{o.registration.wall + o.map.wall, o.registration.cpu + o.map.cpu};
    std::cout << "  " << std::left << std::setw(8) << name << std::right << "registration "
              << wallCpu(o.registration) << ", map " << wallCpu(o.map) << ", total "
              << wallCpu(total) << "\n"
              << "          motion error " << text(o.rotationErrorDeg, 4) << "° / "
              << text(o.displacementErrorMm, 4) << " mm (largest at a vertex), RMS "
              << text(o.rmsMm, 4) << " mm over the untouched surface; " << o.own << "\n"
              << "          map: residual max " << text(o.deviation.residual.maxMm, 4)
              << " mm (bump " << b.bumpMm << "), overcut max " << text(o.deviation.overcut.maxMm, 4)
              << " mm (dip " << b.dipMm << ")\n";
}

std::vector<double> parseList(const char* s) {
    std::vector<double> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) out.push_back(std::atof(item.c_str()));
    return out;
}

// The medians of a few runs of one method from one start.
struct Summary {
    std::vector<double> wall, cpu, rotation, displacement, rms;
    void add(const Outcome& o) {
        wall.push_back(o.registration.wall + o.map.wall);
        cpu.push_back(o.registration.cpu + o.map.cpu);
        rotation.push_back(o.rotationErrorDeg);
        displacement.push_back(o.displacementErrorMm);
        rms.push_back(o.rmsMm);
    }
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double largest(const std::vector<double>& v) {
    return *std::max_element(v.begin(), v.end());
}

void printSummary(const std::string& name, const Summary& s) {
    std::cout << "  " << std::left << std::setw(8) << name << std::right << "median total "
              << text(median(s.wall), 3) << " s (CPU " << text(median(s.cpu), 3)
              << " s); motion error median " << text(median(s.rotation), 4) << "° / "
              << text(median(s.displacement), 4) << " mm, largest " << text(largest(s.rotation), 4)
              << "° / " << text(largest(s.displacement), 4) << " mm; RMS median "
              << text(median(s.rms), 4) << " mm\n";
}

}  // namespace

int main(int argc, char** argv) {
    bench::Open3dOptions options;
    std::vector<double> starts{150.0, 5.0};
    int runs = 3;
    for (int i = 1; i < argc; ++i) {
        const bool more = i + 1 < argc;
        if (!std::strcmp(argv[i], "--voxel") && more)
            options.voxelMm = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--starts") && more)
            starts = parseList(argv[++i]);
        else if (!std::strcmp(argv[i], "--runs") && more)
            runs = std::max(1, std::atoi(argv[++i]));
        else {
            std::cerr << "usage: compare_bench [--voxel MM] [--starts DEG,DEG,...] [--runs N]\n";
            return 2;
        }
    }
    const Design& d = fdi11Design(0.3);
    const BumpAndDip b = bumpAndDip(d.layer);
    const TriangleMesh crown = crownWithBumpAndDip(d.layer, b);
    const SurfacePatch untouched(d.tooth.mesh, d.untouched);
    std::cout << "compare_bench: after-scan " << crown.faceCount() << " faces, "
              << crown.vertexCount() << " vertices; untouched surface "
              << untouched.mesh().faceCount() << " faces, " << untouched.mesh().vertexCount()
              << " vertices; Open3D voxel " << options.voxelMm << " mm; " << runs
              << " runs per start, each with its own noise and motion axis\n";
    for (const double angleDeg : starts) {
        Summary oursRuns, open3dRuns;
        for (int k = 0; k < runs; ++k) {
            const unsigned seed = 7 + static_cast<unsigned>(k);
            TriangleMesh atDesign = crown;
            addNoise(atDesign, 0.01, seed);
            const RigidTransform motion = randomMotion(angleDeg, seed);
            const TriangleMesh scan = moved(atDesign, motion);
            std::cout << "start " << angleDeg << "°, run " << k + 1 << " (translation "
                      << text(motion.translation.norm(), 1) << " mm):\n";
            const Outcome a = ours(d, scan, motion.inverse(), untouched);
            print("ours", a, b);
            const Outcome o = open3d(d, scan, motion.inverse(), untouched, options);
            print("Open3D", o, b);
            oursRuns.add(a);
            open3dRuns.add(o);
        }
        std::cout << "start " << angleDeg << "°, " << runs << " runs:\n";
        printSummary("ours", oursRuns);
        printSummary("Open3D", open3dRuns);
        std::cout << "  ours / Open3D (medians): total wall "
                  << text(median(oursRuns.wall) / median(open3dRuns.wall), 2) << "×, CPU "
                  << text(median(oursRuns.cpu) / median(open3dRuns.cpu), 2) << "×; rotation error "
                  << text(median(oursRuns.rotation) / median(open3dRuns.rotation), 2)
                  << "×, displacement error "
                  << text(median(oursRuns.displacement) / median(open3dRuns.displacement), 2)
                  << "×\n";
    }
    return 0;
}
