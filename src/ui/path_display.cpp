#include "path_display.h"

namespace vp {

bool passCuts(PassKind kind) {
    return kind == PassKind::Margin || kind == PassKind::Axial;
}

std::size_t layerPointCount(const LayerPath& layer) {
    std::size_t n = 0;
    for (const PathPass& pass : layer.passes) n += pass.points.size();
    return n;
}

std::optional<Vec3> layerPoint(const LayerPath& layer, std::size_t index) {
    for (const PathPass& pass : layer.passes) {
        if (index < pass.points.size()) return pass.points[index];
        index -= pass.points.size();
    }
    return std::nullopt;
}

std::vector<StyledPath> styledLayerPath(const LayerPath& layer, std::size_t pointsDone,
                                        const PathPlacement& place) {
    std::vector<StyledPath> out;
    auto addSegment = [&](const Vec3& from, const Vec3& to, PathStyle style) {
        if (out.empty() || out.back().style != style || out.back().points.back() != from)
            out.push_back({style, {from}});
        out.back().points.push_back(to);
    };
    std::size_t index = 0;
    bool previousCuts = false;
    Vec3 previous = Vec3::Zero();
    for (const PathPass& pass : layer.passes) {
        const bool cuts = passCuts(pass.kind);
        for (std::size_t k = 0; k < pass.points.size(); ++k, ++index) {
            const Vec3 at = cuts && place ? place(pass.points[k]) : pass.points[k];
            if (index > 0) {
                PathStyle style = cuts ? PathStyle::Cutting : PathStyle::AirMove;
                if (k == 0)
                    style = cuts && previousCuts ? PathStyle::FloorLink : PathStyle::AirMove;
                if (index < pointsDone) style = PathStyle::Done;
                if (at != previous) addSegment(previous, at, style);
            }
            previous = at;
        }
        if (!pass.points.empty()) previousCuts = cuts;
    }
    return out;
}

}  // namespace vp
