#include "material_model.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "mesh/errors.h"
#include "parallel_for.h"
#include "trajectory/surface_distance.h"

namespace vp {

namespace {

using Node = std::array<std::int32_t, 3>;
constexpr int kBlock = 8;  // nodes per block edge
constexpr int kTopCell = 64;
constexpr int kChunk = 8;  // mesh cells per chunk edge
constexpr int kChunkNodes = (kChunk + 1) * (kChunk + 1) * (kChunk + 1);
const double kSqrt3 = std::sqrt(3.0);

int floorDiv(int a, int b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

std::uint64_t pack(const Node& b) {
    constexpr std::int64_t kOffset = 1 << 20;
    const auto field = [&](int a) {
        return static_cast<std::uint64_t>((b[a] + kOffset) & ((1 << 21) - 1));
    };
    return field(0) | field(1) << 21 | field(2) << 42;
}

Node blockOf(const Node& n) {
    return {floorDiv(n[0], kBlock), floorDiv(n[1], kBlock), floorDiv(n[2], kBlock)};
}

Node unpack(std::uint64_t key) {
    Node b;
    for (int a = 0; a < 3; ++a)
        b[a] = static_cast<int>((key >> (21 * a)) & ((1 << 21) - 1)) - (1 << 20);
    return b;
}

int localIndex(const Node& n, const Node& b) {
    return (n[0] - kBlock * b[0]) + kBlock * (n[1] - kBlock * b[1]) +
           kBlock * kBlock * (n[2] - kBlock * b[2]);
}

// The block every node of which lies deep inside the swept volume: shared by all such blocks.
std::shared_ptr<const CutState::Block> sweptThroughBlock(float band) {
    auto block = std::make_shared<CutState::Block>();
    block->fill(-band);
    return block;
}

}  // namespace

struct MaterialModel::ToothBlock {
    enum class Kind { Outside, Inside, Surface } kind = Kind::Surface;
    double centreDistance = 0.0;  ///< the scan's signed distance at the block's centre, mm
    /// Surface: NaN until computed. Filled lazily from the deviation's two threads: a node two
    /// threads compute at once gets the same value from both.
    using Nodes = std::array<std::atomic<float>, 512>;
    std::atomic<Nodes*> nodes{nullptr};
    ~ToothBlock() { delete nodes.load(); }
};

/// The scan's distance at the (kChunk + 1)³ mesh nodes of a chunk, x fastest, clamped to
/// ±limit; or, where the whole chunk lies farther than that, one value for all.
struct MaterialModel::ChunkTooth {
    std::unique_ptr<float[]> nodes;
    float everywhere = 0.0f;
    float at(int i) const { return nodes ? nodes[i] : everywhere; }
};

MaterialModel::MaterialModel(const TriangleMesh& tooth, const MaterialOptions& options)
    : h_(options.resolutionMm), meshStep_(options.meshStep), tooth_(tooth) {
    if (!(h_ > 0.0) || !std::isfinite(h_))
        throw InvalidInputError("the resolution must be a positive number of mm");
    if (meshStep_ < 1 || meshStep_ > 8) throw InvalidInputError("the mesh step must be 1 to 8");
    // Every lattice cube the surface crosses has its corners within √3 spacings of it: the
    // band holds them exactly, so the mesh interpolates exact distances (docs/method.md §24.4).
    band_ = std::max(4.0 * h_, 1.8 * meshStep_ * h_);
    validateMesh(tooth_);
    distance_ = std::make_unique<SurfaceDistance>(tooth_);
    threads_ = simulationThreads();
    // Every cube the scan crosses has a point of the scan on an edge: its chunk overlaps that
    // face's box, grown by a cell for the cubes whose lowest corner lies just outside.
    std::unordered_set<std::uint64_t> chunks;
    const double cellMm = meshStep_ * h_, chunkMm = kChunk * cellMm;
    for (int f = 0; f < tooth_.faceCount(); ++f) {
        Vec3 lo = tooth_.corner(f, 0), hi = lo;
        for (int k = 1; k < 3; ++k) {
            lo = lo.cwiseMin(tooth_.corner(f, k));
            hi = hi.cwiseMax(tooth_.corner(f, k));
        }
        Node a, b;
        for (int i = 0; i < 3; ++i) {
            a[i] = static_cast<int>(std::floor((lo[i] - cellMm) / chunkMm));
            b[i] = static_cast<int>(std::floor((hi[i] + cellMm) / chunkMm));
        }
        for (int z = a[2]; z <= b[2]; ++z)
            for (int y = a[1]; y <= b[1]; ++y)
                for (int x = a[0]; x <= b[0]; ++x) chunks.insert(pack({x, y, z}));
    }
    scanChunks_.assign(chunks.begin(), chunks.end());
    std::sort(scanChunks_.begin(), scanChunks_.end());
}

MaterialModel::~MaterialModel() = default;

std::shared_ptr<const CutState> MaterialModel::uncut() {
    return std::make_shared<CutState>();
}

double MaterialModel::toothDistance(const Vec3& p) const {
    return distance_->closest(p).signedDistance;
}

MaterialModel::ToothBlock& MaterialModel::toothBlock(std::uint64_t key, const Node& block) {
    {
        const std::lock_guard<std::mutex> lock(toothBlocksMutex_);
        auto found = toothBlocks_.find(key);
        if (found != toothBlocks_.end()) return *found->second;
    }
    // Classified outside the lock: the distance query is the slow part.
    auto made = std::make_unique<ToothBlock>();
    const Vec3 centre =
        h_ * (Vec3(block[0], block[1], block[2]) * kBlock + Vec3::Constant(0.5 * (kBlock - 1)));
    const double reach = 0.5 * (kBlock - 1) * h_ * kSqrt3 + band_;
    const double d = toothDistance(centre);
    made->centreDistance = d;
    if (d > reach)
        made->kind = ToothBlock::Kind::Outside;
    else if (d < -reach)
        made->kind = ToothBlock::Kind::Inside;
    const std::lock_guard<std::mutex> lock(toothBlocksMutex_);
    return *toothBlocks_.emplace(key, std::move(made)).first->second;
}

double MaterialModel::cellToothDistance(const Node& low, int size) {
    const int level = size == kTopCell ? 0 : (size == kTopCell / 2 ? 1 : 2);
    const std::uint64_t key =
        pack({floorDiv(low[0], size), floorDiv(low[1], size), floorDiv(low[2], size)});
    {
        const std::lock_guard<std::mutex> lock(toothBlocksMutex_);
        const auto found = cellTooth_[level].find(key);
        if (found != cellTooth_[level].end()) return found->second;
    }
    const double d =
        toothDistance(h_ * (Vec3(low[0], low[1], low[2]) + Vec3::Constant(0.5 * (size - 1))));
    const std::lock_guard<std::mutex> lock(toothBlocksMutex_);
    cellTooth_[level].emplace(key, d);
    return d;
}

float MaterialModel::toothNode(const Node& node) {
    const Node b = blockOf(node);
    ToothBlock& block = toothBlock(pack(b), b);
    if (block.kind == ToothBlock::Kind::Outside) return static_cast<float>(band_);
    if (block.kind == ToothBlock::Kind::Inside) return static_cast<float>(-band_);
    ToothBlock::Nodes* nodes = block.nodes.load(std::memory_order_acquire);
    if (!nodes) {
        auto made = std::make_unique<ToothBlock::Nodes>();
        for (auto& v : *made) v.store(std::numeric_limits<float>::quiet_NaN());
        if (block.nodes.compare_exchange_strong(nodes, made.get(), std::memory_order_acq_rel))
            nodes = made.release();
    }
    std::atomic<float>& v = (*nodes)[localIndex(node, b)];
    float known = v.load(std::memory_order_relaxed);
    if (std::isnan(known)) {
        known = static_cast<float>(toothDistance(h_ * Vec3(node[0], node[1], node[2])));
        v.store(known, std::memory_order_relaxed);
    }
    return known;
}

float MaterialModel::nodeValue(const CutState& state, const Node& node) {
    const float tooth = toothNode(node);
    const Node b = blockOf(node);
    const CutState::Block* found = state.blocks.find(pack(b));
    const float swept = found ? (*found)[localIndex(node, b)] : static_cast<float>(band_);
    return std::max(tooth, -swept);
}

std::shared_ptr<const CutState> MaterialModel::cut(const std::shared_ptr<const CutState>& before,
                                                   std::shared_ptr<const SweptBur> sweep) {
    auto after = std::make_shared<CutState>(*before);
    after->changed.clear();
    after->sweeps.push_back(sweep);
    const SweptBur& bur = *sweep;
    const double R = bur.radiusMm();
    const float band = static_cast<float>(band_);
    const auto full = sweptThroughBlock(band);
    BoundingBox box = bur.bounds();
    const BoundingBox toothBox = boundingBox(tooth_);
    box.min = box.min.cwiseMax(toothBox.min - Vec3::Constant(band_));
    box.max = box.max.cwiseMin(toothBox.max + Vec3::Constant(band_));
    if ((box.max.array() < box.min.array()).any()) return after;

    // Cells are culled from the top down (docs/method.md §24.2): a cell of half-diagonal r
    // around centre c matters only where the tooth is within r + band of c and some move's
    // swept surface too; a move stays a candidate in it only while its lower bound d(c) − r
    // is below both the band and the nearest move's upper bound. The top cells are shared out
    // to two threads; each block lies in one top cell, so each is written once
    // (docs/method.md §35.4).
    using Written = std::vector<std::pair<std::uint64_t, std::shared_ptr<const CutState::Block>>>;
    std::vector<Written> written(threads_);
    std::vector<int> all(bur.moves().size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    const auto centreOf = [&](const Node& low, int size) {
        return Vec3(h_ * (Vec3(low[0], low[1], low[2]) + Vec3::Constant(0.5 * (size - 1))));
    };
    const auto markSwept = [&](const Node& low, int size, Written& out, auto&& self) -> void {
        if (size == kBlock) {
            const Node b = blockOf(low);
            const std::uint64_t key = pack(b);
            if (toothBlock(key, b).kind == ToothBlock::Kind::Outside) return;
            if (before->blocks.find(key) != full.get()) out.emplace_back(key, full);
            return;
        }
        const double r = 0.5 * (size - 1) * h_ * kSqrt3;
        if (cellToothDistance(low, size) > r + band_) return;
        const int half = size / 2;
        for (int c = 0; c < 8; ++c)
            self(Node{low[0] + (c & 1) * half, low[1] + (c >> 1 & 1) * half,
                      low[2] + (c >> 2 & 1) * half},
                 half, out, self);
    };
    const auto visit = [&](const Node& low, int size, const std::vector<int>& candidates,
                           Written& out, auto&& self) -> void {
        const Vec3 c = centreOf(low, size);
        const double r = 0.5 * (size - 1) * h_ * kSqrt3;
        if (size > kBlock && cellToothDistance(low, size) > r + band_) return;
        // The scan's distance at a node of the block is at least toothLow − |p − c|: the cut
        // changes f = max(t, −D) only where its distance d < −t (docs/method.md §35.4).
        double toothLow = -band_;
        if (size == kBlock) {
            const Node b = blockOf(low);
            const ToothBlock& tooth = toothBlock(pack(b), b);
            if (tooth.kind == ToothBlock::Kind::Outside) return;
            if (tooth.kind == ToothBlock::Kind::Surface) toothLow = tooth.centreDistance;
        }
        std::vector<double> d(candidates.size());
        double nearest = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < candidates.size(); ++i) {
            d[i] = bur.axisDistance(candidates[i], c) - R;
            nearest = std::min(nearest, d[i]);
        }
        if (nearest - r > band_ || nearest - r >= r - toothLow) return;
        if (nearest + r < -band_) {
            markSwept(low, size, out, markSwept);
            return;
        }
        if (size > kBlock) {
            std::vector<int> kept;
            for (size_t i = 0; i < candidates.size(); ++i)
                if (d[i] - r <= band_ && d[i] - r <= nearest + r) kept.push_back(candidates[i]);
            const int half = size / 2;
            for (int k = 0; k < 8; ++k)
                self(Node{low[0] + (k & 1) * half, low[1] + (k >> 1 & 1) * half,
                          low[2] + (k >> 2 & 1) * half},
                     half, kept, out, self);
            return;
        }
        const Node b = blockOf(low);
        const std::uint64_t key = pack(b);
        const CutState::Block* old = before->blocks.find(key);
        if (old == full.get()) return;
        std::vector<int> near;
        for (size_t i = 0; i < candidates.size(); ++i)
            if (d[i] - r <= band_ && d[i] - r <= nearest + r) near.push_back(candidates[i]);
        auto block = std::make_shared<CutState::Block>();
        bool changed = false;
        const double clampAbove = R + band_, clampBelow = R - band_;
        // The block's nodes by octants of 4³: per octant the moves nearest its centre c first,
        // so that the search at a node p stops at the first move whose bound d(c) − |p − c|
        // is no better than the best; the octant's bounds are tighter than the block's
        // (docs/method.md §48).
        constexpr int kOctant = kBlock / 2;
        const double octantReach = 0.5 * (kOctant - 1) * h_ * kSqrt3;
        std::vector<std::pair<double, int>> kept;
        for (int o = 0; o < 8; ++o) {
            const Node octant{low[0] + (o & 1) * kOctant, low[1] + (o >> 1 & 1) * kOctant,
                              low[2] + (o >> 2 & 1) * kOctant};
            const Vec3 oc = centreOf(octant, kOctant);
            kept.clear();
            for (const int m : near) {
                const double at = bur.axisDistance(m, oc);
                if (at - octantReach < clampAbove) kept.emplace_back(at, m);
            }
            std::sort(kept.begin(), kept.end());
            for (int z = octant[2]; z < octant[2] + kOctant; ++z)
                for (int y = octant[1]; y < octant[1] + kOctant; ++y)
                    for (int x = octant[0]; x < octant[0] + kOctant; ++x) {
                        const Vec3 p = h_ * Vec3(x, y, z);
                        const double offCentre = (p - oc).norm();
                        const double offBlock = (p - c).norm();
                        const int i =
                            (x - low[0]) + kBlock * ((y - low[1]) + kBlock * (z - low[2]));
                        // Kept only where the sweep comes nearer than before: a block it
                        // passes without change stays shared, and no chunk of it is meshed
                        // again.
                        const float was = old ? (*old)[i] : band;
                        // Only moves nearer than R − t matter here, and than the earlier
                        // sweeps (material already cut away needs no search).
                        const double limit =
                            std::min({clampAbove, R - (toothLow - offBlock), R + double(was)});
                        double best = limit;
                        if (best > clampBelow)
                            for (const auto& [bound, m] : kept) {
                                if (bound - offCentre >= best) break;
                                best = std::min(best, bur.axisDistance(m, p));
                                if (best <= clampBelow) break;
                            }
                        const float v = best < limit ? std::min(was, static_cast<float>(std::clamp(
                                                                         best - R, -band_, band_)))
                                                     : was;
                        changed = changed || v < was;
                        (*block)[i] = v;
                    }
        }
        if (changed) out.emplace_back(key, std::move(block));
    };
    const auto lowCell = [&](double mm) {
        return floorDiv(static_cast<int>(std::floor(mm / h_)), kTopCell);
    };
    std::vector<Node> tops;
    for (int z = lowCell(box.min.z()); z <= lowCell(box.max.z()); ++z)
        for (int y = lowCell(box.min.y()); y <= lowCell(box.max.y()); ++y)
            for (int x = lowCell(box.min.x()); x <= lowCell(box.max.x()); ++x)
                tops.push_back(Node{x * kTopCell, y * kTopCell, z * kTopCell});
    parallelFor(static_cast<int>(tops.size()), threads_, 1,
                [&](int i, int thread) { visit(tops[i], kTopCell, all, written[thread], visit); });
    for (Written& w : written)
        for (auto& [key, block] : w) {
            after->blocks.set(key, std::move(block));
            after->changed.push_back(key);
        }
    std::sort(after->changed.begin(), after->changed.end());
    return after;
}

double MaterialModel::value(const CutState& state, const Vec3& p) {
    const Vec3 q = p / h_;
    const Node base{static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
                    static_cast<int>(std::floor(q.z()))};
    const Vec3 t = q - Vec3(base[0], base[1], base[2]);
    // Where no cut came within the band of the eight nodes, the sweeps lie farther than the
    // band less a node diagonal: f is the scan's distance itself wherever that is nearer
    // (docs/method.md §35.3).
    bool cutNear = false;
    for (int c = 0; c < 8 && !cutNear; ++c)
        cutNear = state.blocks.find(pack(blockOf({base[0] + (c & 1), base[1] + (c >> 1 & 1),
                                                  base[2] + (c >> 2 & 1)}))) != nullptr;
    if (!cutNear) {
        const double tooth = toothDistance(p);
        if (tooth >= -(band_ - kSqrt3 * h_)) return tooth;
    }
    double sum = 0.0;
    bool inBand = true;
    for (int c = 0; c < 8 && inBand; ++c) {
        const int dx = c & 1, dy = c >> 1 & 1, dz = c >> 2 & 1;
        const double v = nodeValue(state, {base[0] + dx, base[1] + dy, base[2] + dz});
        inBand = std::abs(v) < 0.999 * band_;
        sum += v * (dx ? t.x() : 1 - t.x()) * (dy ? t.y() : 1 - t.y()) * (dz ? t.z() : 1 - t.z());
    }
    if (inBand) return sum;
    // Only a sweep nearer than −t changes f = max(t, −D): each search stops at that bound, and
    // at the nearest sweep found so far, the latest layer first (docs/method.md §35.3).
    const double tooth = toothDistance(p);
    double swept = -tooth;
    for (auto sweep = state.sweeps.rbegin(); sweep != state.sweeps.rend(); ++sweep)
        swept = (*sweep)->signedDistance(p, swept);
    return std::max(tooth, -swept);
}

double MaterialModel::removedVolume(const CutState& before, const CutState& after) {
    const auto theta = [&](double f) { return std::clamp(0.5 - f / h_, 0.0, 1.0); };
    const double band = band_, half = 0.5 * h_;
    const double blockReach = 0.5 * (kBlock - 1) * h_ * kSqrt3;
    struct Changed {
        std::uint64_t key;
        const CutState::Block* block;
        const CutState::Block* old;
    };
    std::vector<Changed> changed;
    after.blocks.forEachChangedFrom(
        before.blocks,
        [&](std::uint64_t key, const CutState::Block* block, const CutState::Block* old) {
            changed.push_back({key, block, old});
        });
    // The scan's distances at the mesh nodes of every chunk the blocks reach, computed first
    // (the predicted tooth's mesh needs the same chunks): the blocks are then summed on two
    // threads that only read them.
    std::vector<std::uint64_t> keys(changed.size());
    for (size_t i = 0; i < changed.size(); ++i) keys[i] = changed[i].key;
    chunkTeeth(chunksOf(keys));
    std::vector<double> sums(changed.size(), 0.0);  // per block, added in order after
    parallelFor(static_cast<int>(changed.size()), threads_, 64, [&](int c, int) {
        const auto [key, block, old] = changed[c];
        const Node b = unpack(key);
        const ToothBlock& tooth = toothBlock(key, b);
        // The scan's distance at every node of the block lies within reach of the centre's.
        const double toothLow = tooth.kind == ToothBlock::Kind::Surface
                                    ? tooth.centreDistance - blockReach
                                    : (tooth.kind == ToothBlock::Kind::Inside ? -band : band);
        const double toothHigh =
            tooth.kind == ToothBlock::Kind::Surface ? tooth.centreDistance + blockReach : toothLow;
        double nodes = 0.0;
        for (int i = 0; i < 512; ++i) {
            const double sweptAfter = (*block)[i];
            const double sweptBefore = old ? (*old)[i] : band;
            if (sweptAfter == sweptBefore) continue;
            if (-sweptBefore >= half) continue;  // already air before: nothing to remove
            // θ(max(t, −D)) without t where its bounds decide it (docs/method.md §35.3),
            // else t from the mesh nodes' exact distances, interpolated.
            const double fb = -sweptBefore, fa = -sweptAfter;
            double t = toothLow;
            if (toothHigh > std::min(fa, fb) && std::max(toothLow, std::min(fa, fb)) < half) {
                const Node n{kBlock * b[0] + i % kBlock, kBlock * b[1] + i / kBlock % kBlock,
                             kBlock * b[2] + i / (kBlock * kBlock)};
                t = interpolatedTooth(n);
            }
            nodes += theta(std::max(t, fb)) - theta(std::max(t, fa));
        }
        sums[c] = nodes;
    });
    double nodes = 0.0;
    for (const double s : sums) nodes += s;
    return nodes * h_ * h_ * h_;
}

double MaterialModel::interpolatedTooth(const Node& node) const {
    const int m = meshStep_;
    Node cell, chunk;
    double w[3];
    for (int a = 0; a < 3; ++a) {
        cell[a] = floorDiv(node[a], m);
        w[a] = double(node[a] - m * cell[a]) / m;
        chunk[a] = floorDiv(cell[a], kChunk);
    }
    const ChunkTooth& tooth = *chunkTooth_.find(pack(chunk))->second;
    const int row = kChunk + 1;
    const int base = (cell[0] - kChunk * chunk[0]) + row * (cell[1] - kChunk * chunk[1]) +
                     row * row * (cell[2] - kChunk * chunk[2]);
    double sum = 0.0;
    for (int c = 0; c < 8; ++c) {
        const int dx = c & 1, dy = c >> 1 & 1, dz = c >> 2 & 1;
        sum += tooth.at(base + dx + row * dy + row * row * dz) * (dx ? w[0] : 1 - w[0]) *
               (dy ? w[1] : 1 - w[1]) * (dz ? w[2] : 1 - w[2]);
    }
    return sum;
}

void MaterialModel::fillChunkTooth(const Node& chunk, ChunkTooth& out) const {
    // Exact within the lattice's band plus one node: the mesh needs the band, and a lattice
    // node within the removal's ramp (h/2) has its mesh cell's corners within h/2 + √3 · cell,
    // which the band plus h exceeds (docs/method.md §35.2). Sub-cubes farther from the scan
    // than that are filled with ±limit from their centre.
    const double cellMm = meshStep_ * h_;
    const double limit = band_ + h_;
    const int row = kChunk + 1;
    const Node low{kChunk * chunk[0], kChunk * chunk[1], kChunk * chunk[2]};
    const auto at = [&](int x, int y, int z) -> Vec3 {
        return cellMm * Vec3(low[0] + x, low[1] + y, low[2] + z);
    };
    const double whole = toothDistance(at(kChunk / 2, kChunk / 2, kChunk / 2));
    if (std::abs(whole) > 0.5 * kChunk * cellMm * kSqrt3 + limit) {
        out.everywhere = static_cast<float>(whole > 0.0 ? limit : -limit);
        return;
    }
    out.nodes = std::make_unique<float[]>(kChunkNodes);
    float* v = out.nodes.get();
    std::fill(v, v + kChunkNodes, std::numeric_limits<float>::quiet_NaN());
    const auto fill = [&](int x0, int y0, int z0, int size, auto&& self) -> void {
        if (size > 1) {
            const int h = size / 2;
            const double d = toothDistance(at(x0 + h, y0 + h, z0 + h));
            if (std::abs(d) > 0.5 * size * cellMm * kSqrt3 + limit) {
                const float clamp = static_cast<float>(d > 0.0 ? limit : -limit);
                for (int z = z0; z <= z0 + size; ++z)
                    for (int y = y0; y <= y0 + size; ++y)
                        for (int x = x0; x <= x0 + size; ++x) {
                            float& n = v[x + row * (y + row * z)];
                            if (std::isnan(n)) n = clamp;
                        }
                return;
            }
            for (int c = 0; c < 8; ++c)
                self(x0 + (c & 1) * h, y0 + (c >> 1 & 1) * h, z0 + (c >> 2 & 1) * h, h, self);
            return;
        }
        for (int c = 0; c < 8; ++c) {
            const int x = x0 + (c & 1), y = y0 + (c >> 1 & 1), z = z0 + (c >> 2 & 1);
            float& n = v[x + row * (y + row * z)];
            if (std::isnan(n))
                n = static_cast<float>(std::clamp(toothDistance(at(x, y, z)), -limit, limit));
        }
    };
    fill(0, 0, 0, kChunk, fill);
}

std::vector<MaterialModel::ChunkTooth*> MaterialModel::chunkTeeth(
    const std::vector<std::uint64_t>& chunks) {
    std::vector<ChunkTooth*> out(chunks.size());
    std::vector<int> missing;
    for (size_t i = 0; i < chunks.size(); ++i) {
        auto [found, fresh] = chunkTooth_.emplace(chunks[i], nullptr);
        if (fresh) {
            found->second = std::make_unique<ChunkTooth>();
            missing.push_back(static_cast<int>(i));
        }
        out[i] = found->second.get();
    }
    // The map is not touched while the threads fill the new entries.
    parallelFor(static_cast<int>(missing.size()), threads_, 4,
                [&](int i, int) { fillChunkTooth(unpack(chunks[missing[i]]), *out[missing[i]]); });
    return out;
}

std::vector<std::uint64_t> MaterialModel::chunksOf(const std::vector<std::uint64_t>& blocks) const {
    const int m = meshStep_;
    std::vector<std::uint64_t> out;
    for (const std::uint64_t key : blocks) {
        const Node b = unpack(key);
        // The mesh nodes in the block, and the cubes that have one of them as a corner.
        Node lo, hi;
        for (int a = 0; a < 3; ++a) {
            lo[a] = floorDiv(floorDiv(kBlock * b[a] + m - 1, m) - 1, kChunk);
            hi[a] = floorDiv(floorDiv(kBlock * b[a] + kBlock - 1, m), kChunk);
        }
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int x = lo[0]; x <= hi[0]; ++x) out.push_back(pack({x, y, z}));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<std::shared_ptr<const ChunkSurface>> MaterialModel::meshChunks(
    const CutState& state, const std::vector<std::uint64_t>& chunks) {
    const std::vector<ChunkTooth*> teeth = chunkTeeth(chunks);
    std::vector<std::shared_ptr<const ChunkSurface>> out(chunks.size());
    const int m = meshStep_, row = kChunk + 1;
    struct Scratch {
        std::vector<float> values = std::vector<float>(kChunkNodes);
        std::vector<int> edgeVertex = std::vector<int>(7 * kChunkNodes, -1);
        std::vector<const CutState::Block*> blocks;
    };
    std::vector<Scratch> scratch(threads_);
    const float band = static_cast<float>(band_);
    parallelFor(static_cast<int>(chunks.size()), threads_, 8, [&](int i, int thread) {
        Scratch& s = scratch[thread];
        const Node chunk = unpack(chunks[i]);
        const Node low{kChunk * chunk[0], kChunk * chunk[1], kChunk * chunk[2]};
        // The lattice blocks under the chunk's nodes, looked up once (f = max(t, −D)).
        Node b0, b1;
        for (int a = 0; a < 3; ++a) {
            b0[a] = floorDiv(m * low[a], kBlock);
            b1[a] = floorDiv(m * (low[a] + kChunk), kBlock);
        }
        const int nx = b1[0] - b0[0] + 1, ny = b1[1] - b0[1] + 1;
        s.blocks.assign(static_cast<size_t>(nx) * ny * (b1[2] - b0[2] + 1), nullptr);
        if (!state.blocks.empty())
            for (int z = b0[2]; z <= b1[2]; ++z)
                for (int y = b0[1]; y <= b1[1]; ++y)
                    for (int x = b0[0]; x <= b1[0]; ++x) {
                        s.blocks[(x - b0[0]) + nx * ((y - b0[1]) + ny * (z - b0[2]))] =
                            state.blocks.find(pack({x, y, z}));
                    }
        for (int z = 0; z < row; ++z)
            for (int y = 0; y < row; ++y)
                for (int x = 0; x < row; ++x) {
                    const int i3 = x + row * (y + row * z);
                    const Node n{m * (low[0] + x), m * (low[1] + y), m * (low[2] + z)};
                    const Node b = blockOf(n);
                    const CutState::Block* block =
                        s.blocks[(b[0] - b0[0]) + nx * ((b[1] - b0[1]) + ny * (b[2] - b0[2]))];
                    const float swept = block ? (*block)[localIndex(n, b)] : band;
                    s.values[i3] = std::max(teeth[i]->at(i3), -swept);
                }
        auto patch = std::make_shared<ChunkSurface>();
        marchChunk(low, kChunk, s.values.data(), m * h_, s.edgeVertex, *patch);
        out[i] = std::move(patch);
    });
    return out;
}

const JoinedPatches& MaterialModel::uncutChunks() {
    if (!uncut_)
        uncut_ = std::make_shared<const JoinedPatches>(
            rejoinPatches({}, scanChunks_, meshChunks(CutState{}, scanChunks_)));
    return *uncut_;
}

std::shared_ptr<const TriangleMesh> MaterialModel::predictedToothMesh(const CutState& state) {
    // The blocks that differ from the last mesh (all of them when there is none).
    const CutState::Meshed* last = state.meshed.get();
    std::vector<std::uint64_t> blocks;
    if (last)
        state.blocks.forEachChangedFrom(last->blocks, [&](std::uint64_t key, const auto&,
                                                          const auto&) { blocks.push_back(key); });
    else
        state.blocks.forEach([&](std::uint64_t key, const auto&) { blocks.push_back(key); });
    if (last && blocks.empty()) return last->joined->mesh;
    auto meshed = std::make_shared<CutState::Meshed>();
    meshed->blocks = state.blocks;
    if (blocks.empty()) {  // the uncut tooth
        uncutChunks();
        meshed->joined = uncut_;
        state.meshed = std::move(meshed);
        return uncut_->mesh;
    }
    const std::vector<std::uint64_t> dirty = chunksOf(blocks);
    const std::vector<std::shared_ptr<const ChunkSurface>> fresh = meshChunks(state, dirty);

    // The chunks of the last mesh (the uncut tooth's when there is none), the dirty ones
    // meshed again, joined into it (docs/method.md §48).
    if (!last) uncutChunks();
    const std::shared_ptr<const JoinedPatches>& before = last ? last->joined : uncut_;
    std::vector<std::uint64_t> keys;
    std::vector<std::shared_ptr<const ChunkSurface>> patches;
    keys.reserve(before->keys.size() + dirty.size());
    patches.reserve(keys.capacity());
    size_t i = 0, j = 0;
    while (i < before->keys.size() || j < dirty.size()) {
        if (j == dirty.size() || (i < before->keys.size() && before->keys[i] < dirty[j])) {
            keys.push_back(before->keys[i]);
            patches.push_back(before->patches[i++]);
        } else {
            if (i < before->keys.size() && before->keys[i] == dirty[j]) ++i;
            keys.push_back(dirty[j]);
            patches.push_back(fresh[j++]);
        }
    }
    meshed->joined = std::make_shared<const JoinedPatches>(
        rejoinPatches(*before, std::move(keys), std::move(patches)));
    std::shared_ptr<const TriangleMesh> mesh = meshed->joined->mesh;
    state.meshed = std::move(meshed);
    return mesh;
}

}  // namespace vp
