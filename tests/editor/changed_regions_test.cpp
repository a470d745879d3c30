#include "editor/gui/changed_regions.hpp"

#include <gtest/gtest.h>
#include <imgui_internal.h>  // ImDrawListSharedData: a draw list without an ImGui context

namespace gac::editor {
namespace {

/// One draw list of quads (two triangles each), one command clipped to the whole display.
struct Frame {
  ImDrawListSharedData shared;
  ImDrawList list{&shared};
  ImDrawList* lists[1] = {&list};
  ImDrawData data;

  Frame() {
    data.Valid = true;
    data.CmdLists = lists;
    data.CmdListsCount = 1;
    data.DisplayPos = ImVec2(0, 0);
    data.DisplaySize = ImVec2(200, 100);
    data.FramebufferScale = ImVec2(1, 1);
    ImDrawCmd command;
    command.ClipRect = ImVec4(0, 0, 200, 100);
    list.CmdBuffer.push_back(command);
  }
  void quad(float x0, float y0, float x1, float y1) {
    const auto first = static_cast<ImDrawIdx>(list.VtxBuffer.Size);
    for (ImVec2 p : {ImVec2(x0, y0), ImVec2(x1, y0), ImVec2(x1, y1), ImVec2(x0, y1)}) {
      ImDrawVert vertex;
      vertex.pos = p;
      vertex.uv = ImVec2(0, 0);
      vertex.col = 0xffffffff;
      list.VtxBuffer.push_back(vertex);
    }
    for (int corner : {0, 1, 2, 0, 2, 3}) list.IdxBuffer.push_back(static_cast<ImDrawIdx>(first + corner));
    list.CmdBuffer.back().ElemCount += 6;
  }
};

const PixelBox kViewport{100, 0, 200, 100};

TEST(ChangedRegions, TheFirstFrameRepaintsEverythingAnUnchangedOneNothing) {
  Frame frame;
  frame.quad(10, 10, 20, 20);
  ChangedRegions changes;
  EXPECT_EQ(changes.update(frame.data, false, kViewport), (std::vector<PixelBox>{{0, 0, 200, 100}}));
  EXPECT_TRUE(changes.update(frame.data, false, kViewport).empty());
  changes.invalidate();
  EXPECT_EQ(changes.update(frame.data, false, kViewport).size(), 1u);
}

TEST(ChangedRegions, AMovedQuadRepaintsWhereItWasAndIsWithAPixelAround) {
  Frame frame;
  frame.quad(10, 10, 20, 20);
  frame.quad(50, 50, 60, 60);
  ChangedRegions changes;
  changes.update(frame.data, false, kViewport);
  for (int v = 0; v < 4; ++v) frame.list.VtxBuffer[v].pos.x += 5.0f;  // the first quad: 15..25
  EXPECT_EQ(changes.update(frame.data, false, kViewport), (std::vector<PixelBox>{{9, 9, 26, 21}}));
  frame.list.VtxBuffer[4].col = 0xff0000ff;  // the second quad's colour, one corner
  EXPECT_EQ(changes.update(frame.data, false, kViewport), (std::vector<PixelBox>{{49, 49, 61, 61}}));
}

TEST(ChangedRegions, TheSceneOrAChangeOverItRepaintsTheWholeView) {
  Frame frame;
  frame.quad(10, 10, 20, 20);
  frame.quad(150, 40, 160, 50);  // drawn over the 3-D view
  ChangedRegions changes;
  changes.update(frame.data, false, kViewport);
  EXPECT_EQ(changes.update(frame.data, true, kViewport), (std::vector<PixelBox>{kViewport}));
  frame.list.VtxBuffer[4].col = 0xff0000ff;
  EXPECT_EQ(changes.update(frame.data, false, kViewport), (std::vector<PixelBox>{kViewport}));
}

TEST(ChangedRegions, NewShapesRepaintTheirListsClipAndAResizeEverything) {
  Frame frame;
  frame.quad(10, 10, 20, 20);
  ChangedRegions changes;
  changes.update(frame.data, false, kViewport);
  frame.quad(30, 30, 40, 40);
  // Another vertex count: everything the list's command may paint (its clip rectangle), the view included.
  EXPECT_EQ(changes.update(frame.data, false, kViewport), (std::vector<PixelBox>{{0, 0, 200, 100}}));
  frame.data.DisplaySize = ImVec2(300, 100);
  EXPECT_EQ(changes.update(frame.data, false, kViewport), (std::vector<PixelBox>{{0, 0, 300, 100}}));
}

TEST(ChangedRegions, OverlappingRegionsBecomeTheirBoundingBox) {
  const std::vector<PixelBox> regions = disjointRegions({{0, 0, 10, 10}, {20, 0, 30, 10}, {5, 5, 25, 8}, {50, 50, 60, 60}});
  EXPECT_EQ(regions, (std::vector<PixelBox>{{0, 0, 30, 10}, {50, 50, 60, 60}}));
}

}  // namespace
}  // namespace gac::editor
