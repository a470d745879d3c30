#include "editor/gui/changed_regions.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace gac::editor {

namespace {

constexpr std::size_t kMaxRegions = 48;  // more (a page of changed text): their bounding box

PixelBox unite(const PixelBox& a, const PixelBox& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

/// Adds `box` to the disjoint set `regions`, merging it with every region it overlaps.
void insertRegion(std::vector<PixelBox>& regions, PixelBox box) {
  if (box.empty()) return;
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < regions.size(); ++i) {
      if (!regions[i].overlaps(box)) continue;
      box = unite(box, regions[i]);
      regions.erase(regions.begin() + static_cast<std::ptrdiff_t>(i));
      merged = true;
      break;
    }
  }
  regions.push_back(box);
}

/// The whole pixels touched by [x0, x1) x [y0, y1) in display coordinates, one pixel wider on
/// every side (anti-aliased edges), cut to `limit`.
PixelBox pixelsAround(float x0, float y0, float x1, float y1, const PixelBox& limit) {
  PixelBox box{static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
               static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1};
  return {std::max(box.x0, limit.x0), std::max(box.y0, limit.y0), std::min(box.x1, limit.x1), std::min(box.y1, limit.y1)};
}

bool sameCommand(const ImDrawCmd& a, const ImDrawCmd& b) {
  return a.ClipRect.x == b.ClipRect.x && a.ClipRect.y == b.ClipRect.y && a.ClipRect.z == b.ClipRect.z &&
         a.ClipRect.w == b.ClipRect.w && a.TextureId == b.TextureId && a.VtxOffset == b.VtxOffset &&
         a.IdxOffset == b.IdxOffset && a.ElemCount == b.ElemCount && a.UserCallback == b.UserCallback &&
         a.UserCallbackData == b.UserCallbackData;
}

bool sameVertex(const ImDrawVert& a, const ImDrawVert& b) {
  return a.pos.x == b.pos.x && a.pos.y == b.pos.y && a.uv.x == b.uv.x && a.uv.y == b.uv.y && a.col == b.col;
}

template <typename T>
bool sameBuffer(const std::vector<T>& kept, const ImVector<T>& now) {
  return kept.size() == static_cast<std::size_t>(now.Size) &&
         (kept.empty() || std::memcmp(kept.data(), now.Data, kept.size() * sizeof(T)) == 0);
}

/// Everything a list's commands may paint: the union of their clip rectangles.
template <typename Commands>
PixelBox listArea(const Commands& commands, ImVec2 origin, const PixelBox& limit) {
  PixelBox area;
  for (const ImDrawCmd& command : commands) {
    PixelBox box = pixelsAround(command.ClipRect.x - origin.x, command.ClipRect.y - origin.y,
                                command.ClipRect.z - origin.x, command.ClipRect.w - origin.y, limit);
    if (!box.empty()) area = area.empty() ? box : unite(area, box);
  }
  return area;
}

}  // namespace

std::vector<PixelBox> disjointRegions(const std::vector<PixelBox>& regions) {
  std::vector<PixelBox> disjoint;
  for (const PixelBox& box : regions) insertRegion(disjoint, box);
  return disjoint;
}

std::vector<PixelBox> ChangedRegions::update(const ImDrawData& draw_data, bool scene_changed, const PixelBox& viewport) {
  const PixelBox screen{0, 0, static_cast<int>(std::ceil(draw_data.DisplaySize.x)),
                        static_cast<int>(std::ceil(draw_data.DisplaySize.y))};
  const bool unit_scale = draw_data.FramebufferScale.x == 1.0f && draw_data.FramebufferScale.y == 1.0f;
  const bool everything = !valid_ || !unit_scale || draw_data.DisplaySize.x != display_size_.x ||
                          draw_data.DisplaySize.y != display_size_.y;
  std::vector<PixelBox> regions;
  const ImVec2 origin = draw_data.DisplayPos;
  const std::size_t lists = static_cast<std::size_t>(draw_data.CmdListsCount);
  for (std::size_t i = 0; !everything && i < std::max(lists, previous_.size()); ++i) {
    if (i >= lists) {  // a window drawn last frame is gone: its old commands say where it was
      insertRegion(regions, listArea(previous_[i].commands, origin, screen));
      continue;
    }
    const ImDrawList& list = *draw_data.CmdLists[i];
    if (i >= previous_.size()) {
      insertRegion(regions, listArea(list.CmdBuffer, origin, screen));
      continue;
    }
    const ListCopy& kept = previous_[i];
    const bool same_commands = kept.commands.size() == static_cast<std::size_t>(list.CmdBuffer.Size) &&
                               std::equal(kept.commands.begin(), kept.commands.end(), list.CmdBuffer.begin(), sameCommand);
    if (!same_commands || !sameBuffer(kept.indices, list.IdxBuffer) ||
        kept.vertices.size() != static_cast<std::size_t>(list.VtxBuffer.Size)) {
      insertRegion(regions, listArea(kept.commands, origin, screen));
      insertRegion(regions, listArea(list.CmdBuffer, origin, screen));
      continue;
    }
    if (sameBuffer(kept.vertices, list.VtxBuffer)) continue;
    // Same shapes, some vertices moved or recoloured: the triangles using them, before and after.
    for (const ImDrawCmd& command : list.CmdBuffer) {
      const PixelBox clip = pixelsAround(command.ClipRect.x - origin.x, command.ClipRect.y - origin.y,
                                         command.ClipRect.z - origin.x, command.ClipRect.w - origin.y, screen);
      for (unsigned e = command.IdxOffset; e + 2 < command.IdxOffset + command.ElemCount; e += 3) {
        const unsigned v[3] = {list.IdxBuffer[e] + command.VtxOffset, list.IdxBuffer[e + 1] + command.VtxOffset,
                               list.IdxBuffer[e + 2] + command.VtxOffset};
        if (sameVertex(kept.vertices[v[0]], list.VtxBuffer[v[0]]) && sameVertex(kept.vertices[v[1]], list.VtxBuffer[v[1]]) &&
            sameVertex(kept.vertices[v[2]], list.VtxBuffer[v[2]]))
          continue;
        float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
        for (unsigned index : v)
          for (const ImVec2& p : {kept.vertices[index].pos, list.VtxBuffer[index].pos}) {
            x0 = std::min(x0, p.x - origin.x), y0 = std::min(y0, p.y - origin.y);
            x1 = std::max(x1, p.x - origin.x), y1 = std::max(y1, p.y - origin.y);
          }
        insertRegion(regions, pixelsAround(x0, y0, x1, y1, clip));
      }
    }
  }

  if (everything) {
    regions = {screen};
  } else {
    if (regions.size() > kMaxRegions) {
      PixelBox all = regions.front();
      for (const PixelBox& box : regions) all = unite(all, box);
      regions = {all};
    }
    const bool touches_view = std::any_of(regions.begin(), regions.end(), [&](const PixelBox& box) { return box.overlaps(viewport); });
    if (scene_changed || touches_view) insertRegion(regions, viewport);
  }

  previous_.resize(lists);
  for (std::size_t i = 0; i < lists; ++i) {
    const ImDrawList& list = *draw_data.CmdLists[i];
    previous_[i].vertices.assign(list.VtxBuffer.begin(), list.VtxBuffer.end());
    previous_[i].indices.assign(list.IdxBuffer.begin(), list.IdxBuffer.end());
    previous_[i].commands.assign(list.CmdBuffer.begin(), list.CmdBuffer.end());
  }
  display_size_ = draw_data.DisplaySize;
  valid_ = true;
  return regions;
}

}  // namespace gac::editor
