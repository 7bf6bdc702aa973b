#pragma once
// One headless OpenGL context and renderer shared by the tests of a binary (creating them
// takes a few tens of milliseconds; the tests only change the mesh, overlays and settings).

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "mesh/mesh_io.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"

namespace vp::test {

class GlTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        context_ = std::make_unique<OffscreenContext>();
        renderer_ = std::make_unique<Renderer>(OffscreenContext::procAddress());
    }
    static void TearDownTestSuite() {
        renderer_.reset();
        context_.reset();
    }
    void SetUp() override {
        context_->makeCurrent();
        renderer_->setSettings(RenderSettings{});
        renderer_->setMoving(false);
        renderer_->setPickedPoints({});
        renderer_->setMarginLine({}, false);
        renderer_->setBurPath({});
        renderer_->setFeedAxis(std::nullopt);
        renderer_->setFrameAxes({});
    }
    static Renderer& renderer() { return *renderer_; }

    static std::string dataPath(const std::string& name) {
        return std::string(VP_DATA_DIR) + "/" + name;
    }

  private:
    static inline std::unique_ptr<OffscreenContext> context_;
    static inline std::unique_ptr<Renderer> renderer_;
};

}  // namespace vp::test
